# The portable renderer: OpenGL 3.3 core + GLM, no Qt. Every GL call of the project lives in this folder.

# The GL loader is generated at build time by Debian's python3-glad (glad 2, --mx: one function table per
# renderer instance, no global GL state); --reproducible makes it use the specification files it ships.
find_program(GLAD_EXECUTABLE glad REQUIRED)
set(FDP_GLAD_DIR ${CMAKE_CURRENT_BINARY_DIR}/glad)
add_custom_command(
  OUTPUT ${FDP_GLAD_DIR}/src/gl.c ${FDP_GLAD_DIR}/include/glad/gl.h
  COMMAND ${GLAD_EXECUTABLE} --quiet --reproducible --api gl:core=3.3 --extensions= --out-path ${FDP_GLAD_DIR} c --mx
  COMMENT "Generating the OpenGL 3.3 core loader with glad"
  VERBATIM)
add_library(fdp_glad STATIC ${FDP_GLAD_DIR}/src/gl.c)
target_include_directories(fdp_glad SYSTEM PUBLIC ${FDP_GLAD_DIR}/include)
set_target_properties(fdp_glad PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(fdp_glad PRIVATE -w)

add_library(fdp_render STATIC
  camera.cpp
  picking.cpp
  renderer.cpp
  render_target.cpp
  scene_layer_cache.cpp
  progressive_refinement.cpp
  scene_pass.cpp
  shaders.cpp
  gpu_mesh.cpp
  surface_pose.cpp
  mesh_lod.cpp
  marker_pass.cpp
  marker_depth.cpp
  label_font.cpp
)
target_include_directories(fdp_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(fdp_render PUBLIC fdp_vrml fdp_image glm::glm PRIVATE fdp_glad Threads::Threads)

# Off-screen contexts for fdptool render and the image tests. Kept apart so that the Qt views never link OSMesa.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
add_library(fdp_render_headless STATIC
  osmesa_context.cpp
)
target_link_libraries(fdp_render_headless PUBLIC fdp_render PRIVATE PkgConfig::OSMESA)
