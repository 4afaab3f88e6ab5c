file(GLOB FIXDEC_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(fixdec_bench ${FIXDEC_BENCH_SOURCES})
target_link_libraries(fixdec_bench PRIVATE fixdec::core fixdec::oracle benchmark::benchmark fixdec::warnings)
# case_frame_bench.cpp reads the cases/ of this checkout.
target_compile_definitions(fixdec_bench PRIVATE FIXDEC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# primitive_broadphase_bench.cpp, proximity_broadphase_bench.cpp and oracle_bench.cpp run CGAL's box
# intersection (the first two also FCL's broad phase). CGAL requires -frounding-math wherever it is compiled: given to the files that
# include CGAL alone (CGAL::CGAL would give it to every bench file, tuned_grid.cpp's timed
# reference code among them).
target_link_libraries(fixdec_bench PRIVATE fcl)
set_source_files_properties(primitive_broadphase_bench.cpp proximity_broadphase_bench.cpp oracle_bench.cpp PROPERTIES COMPILE_OPTIONS -frounding-math)
