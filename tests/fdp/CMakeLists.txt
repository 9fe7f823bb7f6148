fdp_add_test_suite(fdp_tests fdp_fdp)
