# Layering.RejectsForbiddenIncludes: the check (cmake/check_layering.cmake) run on a fixture tree
# (tests/layering/broken) must fail and name exactly its four forbidden includes, FILE:LINE, and
# none of the allowed ones. Usage: cmake -DFIXDEC_ROOT=<source dir> -P expect_rejected.cmake
cmake_minimum_required(VERSION 3.25)
execute_process(
  COMMAND ${CMAKE_COMMAND} -DFIXDEC_ROOT=${FIXDEC_ROOT}/tests/layering/broken -P ${FIXDEC_ROOT}/cmake/check_layering.cmake
  RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
set(all "${out}${err}")
if(result EQUAL 0)
  message(FATAL_ERROR "the layering check accepted the broken fixture:\n${all}")
endif()
set(expected
    "core/scene/bad_scene.hpp:5: forbidden #include \"oracle/oracle.hpp\": core/ must not include oracle/"
    "core/scene/bad_scene.hpp:6: forbidden #include \"app/run_job.hpp\": core/ must not include app/"
    "core/bad_engine.cpp:5: forbidden #include \"../oracle/certify.hpp\""
    "oracle/bad_oracle.cpp:6: forbidden #include \"app/commands.hpp\": oracle/ must not include app/"
    "4 forbidden include(s) in 3 files")
foreach(line IN LISTS expected)
  string(FIND "${all}" "${line}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "expected \"${line}\" in the check's output:\n${all}")
  endif()
endforeach()
message(STATUS "the layering check rejects the fixture's 4 forbidden includes and only those")
