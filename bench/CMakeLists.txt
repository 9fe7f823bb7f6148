# Google Benchmark programs, one executable each. Run them from a Release build.
find_package(benchmark REQUIRED)

# Loading big models against a read-and-convert floor. The generated models (about 25 MB and 245 MB) are kept in
# bench-data/ of the build folder and reused while their generator stamp is current.
add_executable(vrml_load_bench vrml_load_bench.cpp)
target_link_libraries(vrml_load_bench PRIVATE fdp_vrml fdp_facegen fdp_sys benchmark::benchmark)
target_compile_definitions(vrml_load_bench PRIVATE FDP_BENCH_DATA_DIR="${CMAKE_BINARY_DIR}/bench-data")

# Vertex picking against one transform pass.
if(TARGET fdp_render)
  add_executable(pick_bench pick_bench.cpp)
  target_link_libraries(pick_bench PRIVATE fdp_render benchmark::benchmark)
endif()

# Assisted placement: the update after an accepted point on a 100k-vertex target against one nearest-vertex pass.
add_executable(suggest_bench suggest_bench.cpp)
target_link_libraries(suggest_bench PRIVATE fdp_assist fdp_facegen benchmark::benchmark)

# Re-matching a .fdp after vertices were added, against one pass over the model's vertices.
add_executable(rematch_bench rematch_bench.cpp)
target_link_libraries(rematch_bench PRIVATE fdp_fdp benchmark::benchmark)

# Export VRML97 against the face generator's writer; numbering a corner-split mesh against copying it.
add_executable(model_export_bench model_export_bench.cpp)
target_link_libraries(model_export_bench PRIVATE fdp_import fdp_vrml fdp_facegen benchmark::benchmark)
