find_package(GTest REQUIRED)
include(GoogleTest)

# Fixture files are found through this definition, never through the working directory.
set(FDP_TEST_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)
get_filename_component(FDP_SHARED_DATA_DIR ${PROJECT_SOURCE_DIR}/../shared/data ABSOLUTE)

# fdp_add_test_suite(name [OWN_MAIN] libraries...): every *_test.cpp of the folder in one executable, each test
# case a ctest test. OWN_MAIN: the suite brings its main() (GUI suites create their QApplication).
function(fdp_add_test_suite name)
  cmake_parse_arguments(ARG "OWN_MAIN" "" "" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
  add_executable(${name} ${sources})
  if(ARG_OWN_MAIN)
    target_link_libraries(${name} PRIVATE ${ARG_UNPARSED_ARGUMENTS} GTest::gtest)
  else()
    target_link_libraries(${name} PRIVATE ${ARG_UNPARSED_ARGUMENTS} GTest::gtest_main)
  endif()
  target_compile_definitions(${name} PRIVATE
    FDP_TEST_DATA_DIR="${FDP_TEST_DATA_DIR}"
    FDP_SHARED_DATA_DIR="${FDP_SHARED_DATA_DIR}"
    FDP_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES)
endfunction()

add_subdirectory(sys)
add_subdirectory(architecture)
add_subdirectory(vrml)
add_subdirectory(import)
add_subdirectory(image)
add_subdirectory(fdp)
add_subdirectory(facegen)
add_subdirectory(assist)
if(TARGET fdp_detect)
  add_subdirectory(detect)
endif()
add_subdirectory(motion)
add_subdirectory(render)
add_subdirectory(cli)
add_subdirectory(document)
add_subdirectory(views)
add_subdirectory(install)
find_package(Coin QUIET)
if(Coin_FOUND AND FDP_WITH_COIN)
  add_subdirectory(coin)
endif()
