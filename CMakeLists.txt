cmake_minimum_required(VERSION 3.25)
project(fixdec VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FIXDEC_BUILD_TESTS "Build the GoogleTest suite" ON)
option(FIXDEC_BUILD_BENCH "Build fixdec_bench (Google Benchmark)" ON)
option(FIXDEC_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FIXDEC_NATIVE "Tune for the build machine (-march=native); never fast-math" OFF)
option(FIXDEC_WERROR "Treat warnings as errors (CI builds with it)" OFF)

# Every dependency is a Debian package (setup.sh installs them); nothing is fetched.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(TBB REQUIRED)
find_package(nanoflann REQUIRED)
find_package(fcl REQUIRED)
find_package(ccd REQUIRED)
find_package(CGAL REQUIRED)
find_package(Threads REQUIRED)

add_library(fixdec_warnings INTERFACE)
add_library(fixdec::warnings ALIAS fixdec_warnings)
# -Werror=switch: a switch over an enum without a default must name every enumerator, so a new
# effect type, response or mode does not compile until each switch handles it (core/enum_names.hpp).
target_compile_options(fixdec_warnings INTERFACE -Wall -Wextra -Wpedantic -Wno-sign-compare -Werror=switch)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12 reports -Wrestrict on std::string concatenation inside libstdc++ (GCC bug 105329).
  target_compile_options(fixdec_warnings INTERFACE -Wno-restrict)
endif()
if(FIXDEC_WERROR)
  target_compile_options(fixdec_warnings INTERFACE -Werror)
endif()

add_library(fixdec_options INTERFACE)
add_library(fixdec::options ALIAS fixdec_options)
# Exact predicates and fast-math do not mix: -fno-fast-math is explicit so no toolchain default
# or user flag can turn it on silently.
target_compile_options(fixdec_options INTERFACE -fno-fast-math -ffp-contract=off)
if(FIXDEC_NATIVE)
  target_compile_options(fixdec_options INTERFACE -march=native)
endif()
if(FIXDEC_SANITIZE)
  target_compile_options(fixdec_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(fixdec_options INTERFACE -fsanitize=address,undefined)
endif()
target_compile_definitions(fixdec_options INTERFACE FIXDEC_VERSION="${PROJECT_VERSION}")

# The layering (core/ includes neither oracle/ nor app/, oracle/ not app/) is checked by
# cmake/check_layering.cmake before fixdec_core compiles and again whenever a source under core/
# or oracle/ changes, so a forbidden include fails the build; ctest runs it too (Layering.*).
file(GLOB_RECURSE FIXDEC_LAYERED_SOURCES CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/core/*.hpp ${PROJECT_SOURCE_DIR}/core/*.cpp ${PROJECT_SOURCE_DIR}/core/*.h
     ${PROJECT_SOURCE_DIR}/oracle/*.hpp ${PROJECT_SOURCE_DIR}/oracle/*.cpp ${PROJECT_SOURCE_DIR}/oracle/*.h)
add_custom_command(OUTPUT ${PROJECT_BINARY_DIR}/layering.stamp
  COMMAND ${CMAKE_COMMAND} -DFIXDEC_ROOT=${PROJECT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/check_layering.cmake
  COMMAND ${CMAKE_COMMAND} -E touch ${PROJECT_BINARY_DIR}/layering.stamp
  DEPENDS ${FIXDEC_LAYERED_SOURCES} ${PROJECT_SOURCE_DIR}/cmake/check_layering.cmake
  COMMENT "Checking that core/ and oracle/ include no higher layer"
  VERBATIM)
add_custom_target(fixdec_layering DEPENDS ${PROJECT_BINARY_DIR}/layering.stamp)

add_subdirectory(core)
add_subdirectory(oracle)
add_subdirectory(app)

if(FIXDEC_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

if(FIXDEC_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
