find_package(Qt6 REQUIRED COMPONENTS Test)
fdp_add_test_suite(document_tests OWN_MAIN fdp_document fdp_facegen Qt6::Test)
