fdp_add_test_suite(cli_tests fdp_vrml fdp_image fdp_fdp fdp_motion)
add_dependencies(cli_tests fdptool)
target_compile_definitions(cli_tests PRIVATE FDPTOOL_PATH="$<TARGET_FILE:fdptool>" FDP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
