# The editor executable: main() and the window that wires the document, views and actions together.
find_package(Qt6 REQUIRED COMPONENTS Widgets)
qt_add_resources(FDP_RESOURCES ${PROJECT_SOURCE_DIR}/resources/fdpedit.qrc)

# The window as a library, so GUI tests drive the same code the executable runs.
add_library(fdp_app STATIC
  main_window.cpp
  main_window_motion.cpp
  motion_controller.cpp
  lip_mode_motion.cpp
  editor_actions.cpp
  editor_menus.cpp
  recent_files_menu.cpp
  recovery_controller.cpp
  status_labels.cpp
  point_markers.cpp
  points_file_controller.cpp
  model_export_controller.cpp
  lip_mode_controller.cpp
  suggestion_controller.cpp
  detection_controller.cpp
  live_reload_controller.cpp
  rematch_messages.cpp
  ${FDP_RESOURCES})
set_target_properties(fdp_app PROPERTIES AUTOMOC ON)
target_include_directories(fdp_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(fdp_app PUBLIC fdp_views fdp_assist PRIVATE fdp_import fdp_detect)
target_compile_definitions(fdp_app PRIVATE FDP_SOURCE_GUIDE_FACES="${PROJECT_SOURCE_DIR}/guide_faces")

add_executable(fdpedit main.cpp)
target_compile_definitions(fdpedit PRIVATE FDP_VERSION="${PROJECT_VERSION}")
target_link_libraries(fdpedit PRIVATE fdp_app fdp_sys)

include(GNUInstallDirs)
install(TARGETS fdpedit RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
