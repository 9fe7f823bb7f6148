fdp_add_test_suite(fdp_tests fdp_fdp fdp_facegen fdp_vrml)
target_compile_definitions(fdp_tests PRIVATE FDP_PROFILES_DIR="${PROJECT_SOURCE_DIR}/resources/profiles")
