find_package(Qt6 REQUIRED COMPONENTS Test)
fdp_add_test_suite(views_tests OWN_MAIN fdp_app Qt6::Test)
