# fdptool: the command line. Each command is a function in its own file; main.cpp only dispatches.
add_executable(fdptool
  main.cpp
  arguments.cpp
  command_inputs.cpp
  info_command.cpp
  make_face_command.cpp
  render_command.cpp
  rematch_command.cpp
  validate_command.cpp
  lips_command.cpp
  suggest_command.cpp
  detect_command.cpp
  export_command.cpp
  import_command.cpp
  convert_command.cpp
  clone_command.cpp
  motion_inputs.cpp
  json_output.cpp
)
target_link_libraries(fdptool PRIVATE fdp_vrml fdp_fdp fdp_facegen fdp_render_headless fdp_sys fdp_assist fdp_import fdp_detect fdp_motion nlohmann_json::nlohmann_json)
# fdptool suggest's default guide face when no installed copy sits beside the executable.
target_compile_definitions(fdptool PRIVATE FDP_SOURCE_GUIDE_FACES="${PROJECT_SOURCE_DIR}/guide_faces")

include(GNUInstallDirs)
install(TARGETS fdptool RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
