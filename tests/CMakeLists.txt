find_package(GTest REQUIRED)
include(GoogleTest)

# Fixture files are found through this definition, never through the working directory.
set(FDP_TEST_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)
get_filename_component(FDP_SHARED_DATA_DIR ${PROJECT_SOURCE_DIR}/../shared/data ABSOLUTE)

function(fdp_add_test_suite name)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    FDP_TEST_DATA_DIR="${FDP_TEST_DATA_DIR}"
    FDP_SHARED_DATA_DIR="${FDP_SHARED_DATA_DIR}"
    FDP_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(vrml)
add_subdirectory(cli)
