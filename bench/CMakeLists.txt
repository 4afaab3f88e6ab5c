file(GLOB FIXDEC_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(fixdec_bench ${FIXDEC_BENCH_SOURCES})
target_link_libraries(fixdec_bench PRIVATE fixdec::core fixdec::oracle benchmark::benchmark fixdec::warnings)
# case_frame_bench.cpp reads the cases/ of this checkout.
target_compile_definitions(fixdec_bench PRIVATE FIXDEC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
