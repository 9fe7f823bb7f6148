# Procedural face models (skin with cut lips and ears, eyes, teeth, tongue, hair), their feature points as a .fdp
# and a fast VRML97 writer for them: test data, benchmark input, the guide face and demo models. Plain C++20 + GLM.
add_library(fdp_facegen STATIC
  anatomy.cpp
  ears.cpp
  face_fdp.cpp
  face_generator.cpp
  hair.cpp
  iris.cpp
  landmark_vertices.cpp
  number_text.cpp
  parts.cpp
  skin_landmarks.cpp
  skin_mesh.cpp
  skin_shape.cpp
  vrml_writer.cpp
)
target_include_directories(fdp_facegen PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(fdp_facegen PUBLIC glm::glm fdp_fdp PRIVATE fdp_sys Threads::Threads)
