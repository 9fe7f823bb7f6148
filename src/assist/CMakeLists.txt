# Assisted placement (issue 6): suggestions for every feature point from a guide face and the accepted points,
# and the face's mirror plane. Plain C++20 + GLM, no Qt.
add_library(fdp_assist STATIC
  connected_parts.cpp
  linear_algebra.cpp
  mesh_index.cpp
  mirror.cpp
  ear_fit.cpp
  part_presence.cpp
  point_tree.cpp
  shape_alignment.cpp
  similarity.cpp
  suggest.cpp
  surface_matching.cpp
  surface_registration.cpp
  warp.cpp
)
target_include_directories(fdp_assist PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(fdp_assist PUBLIC fdp_fdp glm::glm)
