# Automatic detection (issue 17): the face found on the model's own off-screen renders by dlib, its landmarks taken
# back to the mesh, the guide face registered to it. No Qt.
find_package(dlib CONFIG REQUIRED)

# The one translation unit that includes dlib's headers (about 25 s to compile).
add_library(fdp_landmarks STATIC landmark_model.cpp)
target_include_directories(fdp_landmarks PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(fdp_landmarks PUBLIC glm::glm PRIVATE dlib::dlib)

add_library(fdp_detect STATIC
  brow_mesh.cpp
  chin_profile.cpp
  ear_points.cpp
  eyeball_pupil.cpp
  face_search.cpp
  feature_refinement.cpp
  ibug_points.cpp
  jaw_corners.cpp
  offscreen_view.cpp
  placement.cpp
  tongue_points.cpp
)
target_include_directories(fdp_detect PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(fdp_detect PUBLIC fdp_landmarks fdp_assist fdp_render_headless fdp_vrml fdp_fdp glm::glm)
