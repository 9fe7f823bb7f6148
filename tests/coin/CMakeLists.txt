# Differential test against Coin3D's VRML97 reader (Debian: libcoin-dev). Coin is a test-only dependency: without
# it this suite is left out and everything else builds as before.
find_package(Coin QUIET)
if(Coin_FOUND)
  add_library(fdp_coin_reader STATIC coin_reader.cpp)
  target_link_libraries(fdp_coin_reader PUBLIC Coin::Coin glm::glm)
  fdp_add_test_suite(coin_diff_tests fdp_vrml fdp_motion fdp_coin_reader)
  # What Coin reads of the files named on its command line, for scripts/real-files-check; not a test.
  add_executable(coin_counts coin_counts.cpp)
  target_link_libraries(coin_counts PRIVATE fdp_coin_reader)
else()
  message(STATUS "Coin3D not found: coin_diff_tests is not built (apt-get install libcoin-dev)")
endif()
