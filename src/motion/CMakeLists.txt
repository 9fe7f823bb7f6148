# MPEG-4 motion (issue 18): the FAP table and units, morph targets and poses, their file, the high-level
# presets, cloning a guide's motion onto a face, and the motion check. Plain C++20 + GLM, no Qt.
add_library(fdp_motion STATIC
  animated_guide.cpp
  animated_vrml.cpp
  clone.cpp
  clone_mapping.cpp
  eye_clearance.cpp
  export_plan.cpp
  expressions.cpp
  face_openings.cpp
  fap_table.cpp
  fap_units.cpp
  gltf_animation.cpp
  gltf_buffers.cpp
  gltf_export.cpp
  gltf_materials.cpp
  motion_check.cpp
  motion_file.cpp
  motion_file_reader.cpp
  motion_set.cpp
  pose_stretch.cpp
  stretch_relaxation.cpp
  pose_text.cpp
)
target_include_directories(fdp_motion PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(fdp_motion PUBLIC fdp_fdp fdp_assist fdp_vrml fdp_sys glm::glm PRIVATE fdp_image nlohmann_json::nlohmann_json ZLIB::ZLIB)
