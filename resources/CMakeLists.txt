# What `cmake --install` puts beside the executables (the executables install themselves in src/app and
# src/cli): the guide faces, the demo face, the point profiles, and the desktop integration (menu entry, icon,
# the MIME type of .fdp files). The executables look for their data in ../share/fdpedit from their own folder,
# so an installed tree can be moved anywhere.
include(GNUInstallDirs)
set(FDP_DATA_DESTINATION ${CMAKE_INSTALL_DATADIR}/fdpedit)

install(FILES ${PROJECT_SOURCE_DIR}/guide_faces/standard.wrl.gz ${PROJECT_SOURCE_DIR}/guide_faces/standard.fdp
              ${PROJECT_SOURCE_DIR}/guide_faces/standard-iris.png
        DESTINATION ${FDP_DATA_DESTINATION}/guide_faces)
install(FILES demo/demo-face.wrl.gz demo/demo-face-iris.png DESTINATION ${FDP_DATA_DESTINATION}/demo)
install(DIRECTORY profiles/ DESTINATION ${FDP_DATA_DESTINATION}/profiles FILES_MATCHING PATTERN "*.profile")

install(FILES desktop/fdpedit.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES desktop/fdpedit-mime.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages RENAME fdpedit.xml)
install(FILES icons/app.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps RENAME fdpedit.svg)
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
