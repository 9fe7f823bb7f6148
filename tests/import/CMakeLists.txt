# Assimp too: one test drives its importer directly to check that a failed internal check no longer aborts.
find_package(assimp 5.2 REQUIRED)
fdp_add_test_suite(import_tests fdp_import fdp_vrml assimp::assimp)
