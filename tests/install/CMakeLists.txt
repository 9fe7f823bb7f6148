# Installation and packaging, checked in clean folder trees under the build folder.
add_test(NAME install.tree COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_check.sh ${CMAKE_BINARY_DIR}
                                   ${CMAKE_CURRENT_BINARY_DIR}/tree)
add_test(NAME install.debian_package COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package_check.sh ${CMAKE_BINARY_DIR}
                                             ${CMAKE_CURRENT_BINARY_DIR}/package)
set_tests_properties(install.tree install.debian_package PROPERTIES TIMEOUT 300)
