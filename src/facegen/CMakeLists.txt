# Procedural face models (skin with cut lips, eyes, teeth, tongue) and a fast VRML97 writer for them: test data,
# benchmark input and demo models. Plain C++20 + GLM, no Qt.
add_library(fdp_facegen STATIC
  anatomy.cpp
  face_generator.cpp
  parts.cpp
  skin_landmarks.cpp
  skin_mesh.cpp
  skin_shape.cpp
  vrml_writer.cpp
)
target_include_directories(fdp_facegen PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(fdp_facegen PUBLIC glm::glm PRIVATE Threads::Threads)
