# Procedural face models (skin with cut lips and ears, eyes, teeth, tongue, hair), their feature points as a .fdp
# and a fast VRML97 writer for them: test data, benchmark input, the guide face and demo models. Plain C++20 + GLM.
add_library(fdp_facegen STATIC
  anatomy.cpp
  ears.cpp
  face_fdp.cpp
  face_generator.cpp
  face_motion.cpp
  face_motion_eyes.cpp
  face_motion_face.cpp
  face_motion_jaw.cpp
  face_motion_lips.cpp
  face_motion_tongue_head.cpp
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
target_link_libraries(fdp_facegen PUBLIC glm::glm fdp_fdp fdp_motion PRIVATE fdp_sys Threads::Threads)
