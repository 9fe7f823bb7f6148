# VRML97 reading: lexer, parser, node model, flattening into surfaces. Plain C++20, no Qt.
add_library(fdp_vrml STATIC
  diagnostic.cpp
  input.cpp
  read_ahead.cpp
  lexer.cpp
  half_worker.cpp
  bulk_number_reader.cpp
  node_spec.cpp
  node.cpp
  parser.cpp
  file_parser.cpp
  file_parser_protos.cpp
  file_parser_values.cpp
  proto_expansion.cpp
  value_skip.cpp
  flatten.cpp
  surface_builder.cpp
  per_point_surface.cpp
  index_check.cpp
  texture_coordinates.cpp
  appearance.cpp
  decoration_builder.cpp
  loader.cpp
  scene.cpp
  triangulate.cpp
  normals.cpp
  page_warmer.cpp
  primitives.cpp
  url.cpp
  scene_writer.cpp
)
target_include_directories(fdp_vrml PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(fdp_vrml PUBLIC glm::glm PRIVATE fdp_sys ZLIB::ZLIB Threads::Threads)
