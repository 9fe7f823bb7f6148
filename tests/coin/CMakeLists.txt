# Differential test against Coin3D's VRML97 reader (Debian: libcoin-dev). Coin is a test-only dependency: without
# it this suite is left out and everything else builds as before.
find_package(Coin QUIET)
if(Coin_FOUND)
  fdp_add_test_suite(coin_diff_tests fdp_vrml Coin::Coin)
else()
  message(STATUS "Coin3D not found: coin_diff_tests is not built (apt-get install libcoin-dev)")
endif()
