# The MPEG-4 feature point catalogue and the .fdp file model, reader and writer. Plain C++20, no Qt.
add_library(fdp_fdp STATIC
  feature_points.cpp
  fdp_file.cpp
)
target_include_directories(fdp_fdp PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
