cmake_minimum_required(VERSION 3.25)
project(fdpedit VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

option(FDP_BUILD_TESTS "Build the test suite" ON)
option(FDP_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(FDP_BUILD_FUZZ "Build the libFuzzer targets (clang only)" OFF)
option(FDP_WITH_COIN "Build the Coin3D differential test when libcoin-dev is present" ON)
option(FDP_SANITIZE "Build everything with ASan and UBSan" OFF)

add_compile_options(-Wall -Wextra -Wpedantic)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12 at -O3 reports std::string concatenation as an overlapping memcpy (GCC bug 105329, a false positive).
  add_compile_options(-Wno-restrict)
endif()
if(FDP_BUILD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "FDP_BUILD_FUZZ needs clang (CC=clang CXX=clang++)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(FDP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(glm REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(ZLIB REQUIRED)
find_package(Threads REQUIRED)

add_subdirectory(src)
add_subdirectory(resources)

if(FDP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FDP_BUILD_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(FDP_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# `cpack` makes a Debian package of what `cmake --install` puts in place (binaries stripped); its Depends line
# comes from dpkg-shlibdeps, so it names exactly the Debian 12 libraries the binaries link.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME fdpedit)
set(CPACK_PACKAGE_VENDOR "fdpedit")
set(CPACK_PACKAGE_CONTACT "fdpedit developers <fdpedit@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Editor for MPEG-4 facial feature points on 3D face models")
set(CPACK_PACKAGE_DESCRIPTION "fdpedit marks the 84 MPEG-4 facial feature points on a VRML97, OBJ, glTF or FBX
face model, classifies the lip vertices and saves them as an .fdp file for Facial Motion Cloning.
It includes fdptool, the command-line companion (information, rendering, validation, conversion).")
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# The toolbar icons are SVG, drawn by the SVG plugins of libqt6svg6, which no binary links directly; the GL
# views need a Mesa driver when the machine has no other. Detect points reads dlib's landmark predictor, which
# libdlib-data ships (fdptool detect and the editor say so when it is missing).
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libqt6svg6")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "libgl1-mesa-dri, shared-mime-info, desktop-file-utils, libdlib-data")
include(CPack)
