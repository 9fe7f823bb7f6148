# The MPEG-4 feature point catalogue, the .fdp file model, reader and writer, and what works on a point set
# against a model: re-matching, validation, point profiles. Plain C++20 + GLM, no Qt, no VRML.
add_library(fdp_fdp STATIC
  feature_points.cpp
  fdp_file.cpp
  fdp_reader.cpp
  fdp_tokens.cpp
  fdp_writer.cpp
  lip_classification.cpp
  model_geometry.cpp
  profile.cpp
  face_frame.cpp
  rematch.cpp
  surface_kind.cpp
  validate.cpp
  vertex_grid.cpp
  point_formats.cpp
  json_text.cpp
)
target_include_directories(fdp_fdp PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(fdp_fdp PUBLIC glm::glm PRIVATE fdp_sys)
