fdp_add_test_suite(sys_tests fdp_sys)
