# The layering the build enforces (design/style.md "Layout shows the architecture"): core/ is the
# simulator and knows nothing of the oracles or the command line; oracle/ reads core/ data and
# knows nothing of app/. Every #include of a source under core/ or oracle/ is checked:
#   core/**    must not include oracle/... or app/...
#   oracle/**  must not include app/...
# and neither may climb out of its folder with "../". Run by the build (target fixdec_layering,
# a dependency of fixdec_core) and by ctest (Layering.*).
# Usage: cmake -DFIXDEC_ROOT=<source dir> -P check_layering.cmake
# Exit status 0 when clean; otherwise one "FILE:LINE: ..." line per forbidden include and a
# fatal error.
cmake_minimum_required(VERSION 3.25)

if(NOT FIXDEC_ROOT OR NOT IS_DIRECTORY "${FIXDEC_ROOT}")
  message(FATAL_ERROR "check_layering: -DFIXDEC_ROOT=<source dir> is required (got '${FIXDEC_ROOT}')")
endif()

set(layers core oracle)
set(forbidden_core oracle app)
set(forbidden_oracle app)

set(violations 0)
set(checked 0)
foreach(layer IN LISTS layers)
  file(GLOB_RECURSE files LIST_DIRECTORIES false RELATIVE "${FIXDEC_ROOT}"
       "${FIXDEC_ROOT}/${layer}/*.hpp" "${FIXDEC_ROOT}/${layer}/*.cpp" "${FIXDEC_ROOT}/${layer}/*.h")
  list(SORT files)
  foreach(rel IN LISTS files)
    math(EXPR checked "${checked} + 1")
    file(READ "${FIXDEC_ROOT}/${rel}" text)
    # Every include directive, with the text before it (to count its line).
    string(REGEX MATCHALL "(^|\n)[ \t]*#[ \t]*include[ \t]*[<\"][^>\"\n]*[>\"]" directives "${text}")
    set(search_from 0)
    foreach(directive IN LISTS directives)
      string(REGEX REPLACE "^\n" "" directive "${directive}")
      string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*[<\"]([^>\"]*)[>\"]$" "\\1" target "${directive}")
      set(bad "")
      foreach(other IN LISTS forbidden_${layer})
        if(target MATCHES "^${other}/")
          set(bad "${layer}/ must not include ${other}/")
        endif()
      endforeach()
      if(target MATCHES "(^|/)\\.\\./")
        set(bad "${layer}/ includes by the project root, never by \"../\"")
      endif()
      if(bad)
        string(FIND "${text}" "${directive}" at)
        string(SUBSTRING "${text}" 0 ${at} before)
        string(REGEX MATCHALL "\n" newlines "${before}")
        list(LENGTH newlines line)
        math(EXPR line "${line} + 1")
        message("${rel}:${line}: forbidden #include \"${target}\": ${bad}")
        math(EXPR violations "${violations} + 1")
      endif()
    endforeach()
  endforeach()
endforeach()

if(checked EQUAL 0)
  message(FATAL_ERROR "check_layering: no sources under ${FIXDEC_ROOT}/core or ${FIXDEC_ROOT}/oracle")
endif()
if(violations GREATER 0)
  message(FATAL_ERROR "check_layering: ${violations} forbidden include(s) in ${checked} files")
endif()
message(STATUS "check_layering: ${checked} files under core/ and oracle/, no forbidden include")
