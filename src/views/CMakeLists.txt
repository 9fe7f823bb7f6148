# Views: the QOpenGLWidget adapters, panels and dialogs. QtWidgets; GL only through src/render/.
find_package(Qt6 REQUIRED COMPONENTS Widgets OpenGLWidgets)
add_library(fdp_views STATIC
  viewport_widget.cpp
  surface_panel.cpp
  messages_panel.cpp
  preferences.cpp
  preferences_dialog.cpp
  shortcut_sheet.cpp
  theme.cpp
  feature_point_model.cpp
  feature_point_panel.cpp
  step_order_dialog.cpp
  guide_camera.cpp
  guide_view.cpp
  lip_panel.cpp
  motion_panel.cpp
  viewport_pose.cpp
)
set_target_properties(fdp_views PROPERTIES AUTOMOC ON)
target_include_directories(fdp_views PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(fdp_views PUBLIC fdp_document fdp_render fdp_motion Qt6::Widgets Qt6::OpenGLWidgets)
