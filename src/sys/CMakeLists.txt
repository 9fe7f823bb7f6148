# Process-level helpers for the executables (memory tuning at start-up). Plain C++.
add_library(fdp_sys STATIC memory_tuning.cpp)
target_include_directories(fdp_sys PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
