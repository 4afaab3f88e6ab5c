# tests/ mirrors the source tree. One executable per source folder keeps link times short.
include(GoogleTest)
set(FIXDEC_SHARED_DATA "${PROJECT_SOURCE_DIR}/tests/data" CACHE PATH "Public test data (shipped in tests/data)")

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
      PROPERTIES LABELS ${name})
  endif()
endfunction()

fixdec_test_folder(fixdec_core_tests core fixdec::core TBB::tbb)
fixdec_test_folder(fixdec_oracle_tests oracle fixdec::oracle fixdec::core CGAL::CGAL fcl ccd)
# The oracle tests build CGAL's kernels themselves (Epeck, exact predicates; `grep -rl CGAL tests/`
# lists them): CGAL requires -frounding-math wherever its interval arithmetic is compiled, and the
# oracle library's own flag does not reach these files.
target_compile_options(fixdec_oracle_tests PRIVATE -frounding-math)
fixdec_test_folder(fixdec_app_tests app fixdec_app)

# The layering check (cmake/check_layering.cmake) on the tree, and on a fixture it must reject.
add_test(NAME Layering.CoreAndOracleIncludeNoHigherLayer
  COMMAND ${CMAKE_COMMAND} -DFIXDEC_ROOT=${PROJECT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/check_layering.cmake)
add_test(NAME Layering.RejectsForbiddenIncludes
  COMMAND ${CMAKE_COMMAND} -DFIXDEC_ROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/layering/expect_rejected.cmake)

# The allocation test interposes malloc, which the sanitizers do too: only in plain builds.
if(NOT FIXDEC_SANITIZE)
  fixdec_test_folder(fixdec_alloc_tests alloc fixdec::core)
endif()

# libFuzzer targets (clang, ASan + UBSan) for the scene parser and the mesh readers, each run for
# a bounded time on a seed corpus (the cases and the shared meshes). clang-14 comes from setup.sh.
find_program(FIXDEC_CLANGXX NAMES clang++-14 clang++)
set(FIXDEC_LIBFUZZER_SECONDS 120 CACHE STRING "Time bound of each libFuzzer target in the test suite")
if(FIXDEC_CLANGXX AND NOT FIXDEC_SANITIZE)
  foreach(target scene mesh)
    add_test(NAME libfuzzer_${target}
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run_libfuzzer.sh ${PROJECT_SOURCE_DIR}
              ${CMAKE_CURRENT_BINARY_DIR}/libfuzzer ${target} ${FIXDEC_LIBFUZZER_SECONDS})
    set_tests_properties(libfuzzer_${target} PROPERTIES TIMEOUT 900 ENVIRONMENT "FIXDEC_DATA_DIR=${FIXDEC_SHARED_DATA}")
  endforeach()
elseif(NOT FIXDEC_SANITIZE)
  # Without clang the fuzz targets cannot be built: the tests are registered anyway and fail,
  # saying why, instead of vanishing from the suite.
  foreach(target scene mesh)
    add_test(NAME libfuzzer_${target}
      COMMAND sh -c "echo 'libfuzzer_${target}: clang++ (clang++-14 from setup.sh) was not found when CMake ran; install it and re-run cmake' >&2; exit 1")
  endforeach()
endif()
