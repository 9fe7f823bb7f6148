# Other model formats (OBJ, PLY, STL, glTF, FBX, COLLADA) through Debian's Assimp, into the same vrml::Scene as
# the VRML97 reader; one entry point for every format. Plain C++20, no Qt.
find_package(assimp 5.2 REQUIRED)
add_library(fdp_import STATIC
  model_import.cpp
  assimp_import.cpp
  assimp_material.cpp
  mesh_numbering.cpp
)
target_include_directories(fdp_import PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(fdp_import PUBLIC fdp_vrml PRIVATE fdp_image assimp::assimp)
