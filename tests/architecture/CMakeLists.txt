# The layers of src/ (README.md, "Layers") checked against the sources as they are on disk.
fdp_add_test_suite(architecture_tests)
target_compile_definitions(architecture_tests PRIVATE FDP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
