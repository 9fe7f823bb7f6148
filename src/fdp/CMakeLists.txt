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
  point_export_text.cpp
  point_import_reader.cpp
  points_json.cpp
  points_csv.cpp
  points_pp.cpp
  points_ljson.cpp
  points_xface.cpp
  json_reader.cpp
)
# nlohmann-json reads the point JSON (json_reader.h); no public header needs it.
target_link_libraries(fdp_fdp PRIVATE nlohmann_json::nlohmann_json)
target_include_directories(fdp_fdp PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(fdp_fdp PUBLIC glm::glm PRIVATE fdp_sys)
