# Process-level helpers for the executables (memory tuning at start-up) and the atomic file writer every save
# goes through. Plain C++, no Qt.
add_library(fdp_sys STATIC
  atomic_file.cpp
  gzip.cpp
  memory_tuning.cpp
)
target_include_directories(fdp_sys PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(fdp_sys PRIVATE ZLIB::ZLIB)
