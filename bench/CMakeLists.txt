# Google Benchmark programs, one executable each. Run them from a Release build (scripts/bench builds one in
# build-release/ and prints their results as one table).
find_package(benchmark REQUIRED)

# The generated models (10k to 3M vertices, up to about 750 MB of text) are kept in bench-data/ of the build folder
# and reused while their generator stamp is current.
add_library(fdp_bench_support STATIC bench_support.cpp)
target_link_libraries(fdp_bench_support PUBLIC fdp_facegen)
target_include_directories(fdp_bench_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(fdp_bench_support PRIVATE FDP_BENCH_DATA_DIR="${CMAKE_BINARY_DIR}/bench-data")

# Loading stage by stage (parse, flatten, load) against a read-and-convert floor.
add_executable(vrml_load_bench vrml_load_bench.cpp)
target_link_libraries(vrml_load_bench PRIVATE fdp_vrml fdp_bench_support fdp_sys benchmark::benchmark)

# The peer: Coin3D reading the same files and collecting their triangles.
find_package(Coin QUIET)
if(Coin_FOUND)
  add_executable(coin_load_bench coin_load_bench.cpp)
  target_link_libraries(coin_load_bench PRIVATE fdp_bench_support fdp_sys Coin::Coin benchmark::benchmark)
endif()

if(TARGET fdp_render)
  # Vertex picking against one transform pass.
  add_executable(pick_bench pick_bench.cpp)
  target_link_libraries(pick_bench PRIVATE fdp_render benchmark::benchmark)

  # Upload, first frame, frame and resident memory on OSMesa at 1280x800.
  add_executable(render_bench render_bench.cpp)
  target_link_libraries(render_bench PRIVATE fdp_render_headless fdp_vrml fdp_bench_support fdp_sys
                                             benchmark::benchmark)
endif()

# Assisted placement: the update after an accepted point against one nearest-vertex pass, 10k to 3M vertices.
add_executable(suggest_bench suggest_bench.cpp)
target_link_libraries(suggest_bench PRIVATE fdp_assist fdp_facegen benchmark::benchmark)

# Re-matching a .fdp after vertices were added, against one pass over the model's vertices.
add_executable(rematch_bench rematch_bench.cpp)
target_link_libraries(rematch_bench PRIVATE fdp_fdp benchmark::benchmark)

# The editor's start to its first frame with the demo face, against fdptool info on the same model.
if(TARGET fdpedit AND TARGET fdptool)
  add_executable(startup_bench startup_bench.cpp)
  target_link_libraries(startup_bench PRIVATE benchmark::benchmark)
  target_compile_definitions(startup_bench PRIVATE FDP_EDITOR="$<TARGET_FILE:fdpedit>"
                             FDP_TOOL="$<TARGET_FILE:fdptool>"
                             FDP_DEMO_FACE="${PROJECT_SOURCE_DIR}/resources/demo/demo-face.wrl.gz")
  add_dependencies(startup_bench fdpedit fdptool)
endif()

# Export VRML97 against the face generator's writer; numbering a corner-split mesh against copying it.
add_executable(model_export_bench model_export_bench.cpp)
target_link_libraries(model_export_bench PRIVATE fdp_import fdp_vrml fdp_facegen benchmark::benchmark)

# Automatic detection: accuracy table (--accuracy) and time against the model's load.
if(TARGET fdp_detect)
  add_executable(detect_bench detect_bench.cpp)
  target_link_libraries(detect_bench PRIVATE fdp_detect fdp_import fdp_facegen benchmark::benchmark)
  target_compile_definitions(detect_bench PRIVATE FDP_GUIDE_FACES="${PROJECT_SOURCE_DIR}/guide_faces"
                             FDP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             FDP_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data")
endif()

# Motion (issue 18): cloning the guide's motion onto a 100k face and posing it, against loading that face.
add_executable(motion_bench motion_bench.cpp)
target_link_libraries(motion_bench PRIVATE fdp_motion fdp_facegen fdp_vrml benchmark::benchmark)
