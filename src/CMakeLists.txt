add_subdirectory(vrml)
add_subdirectory(facegen)
add_subdirectory(cli)
