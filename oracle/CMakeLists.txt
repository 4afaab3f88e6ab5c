# Exact oracles (CGAL exact predicates, exact contact ground truth, continuous checks) and the
# inexact cross-checks (FCL, libccd). Never built with fast-math (fixdec::options forbids it).
file(GLOB_RECURSE FIXDEC_ORACLE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(fixdec_oracle STATIC ${FIXDEC_ORACLE_SOURCES})
add_library(fixdec::oracle ALIAS fixdec_oracle)
target_include_directories(fixdec_oracle PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fixdec_oracle
  PUBLIC fixdec::core
  PRIVATE fixdec::warnings CGAL::CGAL fcl ccd TBB::tbb)
