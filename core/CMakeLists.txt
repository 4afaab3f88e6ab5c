# The simulator and the FixDeC engine. It knows nothing of CGAL or libccd (oracle/ reads core/
# data, never the reverse); FCL appears only as one off-the-shelf broad-phase backend.
file(GLOB_RECURSE FIXDEC_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(fixdec_core STATIC ${FIXDEC_CORE_SOURCES})
add_library(fixdec::core ALIAS fixdec_core)
add_dependencies(fixdec_core fixdec_layering)  # a forbidden include fails the build
target_include_directories(fixdec_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fixdec_core
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json fixdec::options
  PRIVATE fixdec::warnings tomlplusplus::tomlplusplus TBB::tbb nanoflann::nanoflann fcl Threads::Threads)
