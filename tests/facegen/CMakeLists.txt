fdp_add_test_suite(facegen_tests fdp_facegen fdp_fdp fdp_vrml fdp_image ZLIB::ZLIB)
# The committed guide face is checked against what the generator now writes.
target_compile_definitions(facegen_tests PRIVATE FDP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
