find_package(Qt6 REQUIRED COMPONENTS Test)
fdp_add_test_suite(views_tests OWN_MAIN fdp_app fdp_facegen Qt6::Test)
target_compile_definitions(views_tests PRIVATE FDP_GUIDE_FACES_DIR="${PROJECT_SOURCE_DIR}/guide_faces")
