file(GLOB FIXDEC_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(fixdec_bench ${FIXDEC_BENCH_SOURCES})
target_link_libraries(fixdec_bench PRIVATE fixdec::core fixdec::oracle benchmark::benchmark fixdec::warnings)
# case_frame_bench.cpp reads the cases/ of this checkout.
target_compile_definitions(fixdec_bench PRIVATE FIXDEC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# primitive_broadphase_bench.cpp (and oracle_bench.cpp, certify_bench.cpp) compile CGAL code:
# CGAL::CGAL carries the -frounding-math CGAL requires wherever it is compiled.
target_link_libraries(fixdec_bench PRIVATE CGAL::CGAL fcl)
