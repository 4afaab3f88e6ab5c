# tests/ mirrors the source tree. One executable per source folder keeps link times short.
include(GoogleTest)
set(FIXDEC_SHARED_DATA "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH "External test data (../shared/data)")

function(fixdec_test_folder name folder)
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  if(srcs)
    add_executable(${name} ${srcs} ${CMAKE_CURRENT_SOURCE_DIR}/support/test_main.cpp)
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest fixdec::warnings)
    target_compile_definitions(${name} PRIVATE
      FIXDEC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      FIXDEC_DEFAULT_DATA_DIR="${FIXDEC_SHARED_DATA}"
      FIXDEC_BINARY="$<TARGET_FILE:fixdec>")
    add_dependencies(${name} fixdec)
    gtest_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} DISCOVERY_TIMEOUT 60
      PROPERTIES ENVIRONMENT "FIXDEC_DATA_DIR_DEFAULT=${FIXDEC_SHARED_DATA}")
  endif()
endfunction()

fixdec_test_folder(fixdec_core_tests core fixdec::core TBB::tbb)
fixdec_test_folder(fixdec_oracle_tests oracle fixdec::oracle fixdec::core)
fixdec_test_folder(fixdec_app_tests app fixdec_app)
