# The document: the model being edited and the edit state. QtCore/QtGui only (QUndoStack is in QtGui since Qt 6).
find_package(Qt6 REQUIRED COMPONENTS Core Gui)
add_library(fdp_document STATIC
  autosave.cpp
  commands/lip_commands.cpp
  commands/point_commands.cpp
  document.cpp
  document_reload.cpp
  file_stamp.cpp
  model_reloader.cpp
  model_watcher.cpp
  lip_session.cpp
  model_loader.cpp
)
set_target_properties(fdp_document PROPERTIES AUTOMOC ON)
target_include_directories(fdp_document PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(fdp_document PUBLIC fdp_vrml fdp_fdp fdp_image Qt6::Core Qt6::Gui PRIVATE fdp_import)
