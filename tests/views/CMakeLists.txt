find_package(Qt6 REQUIRED COMPONENTS Test)
fdp_add_test_suite(views_tests OWN_MAIN fdp_app fdp_facegen Qt6::Test)
target_compile_definitions(views_tests PRIVATE FDP_GUIDE_FACES_DIR="${PROJECT_SOURCE_DIR}/guide_faces")

# The editor in a child process for recovery_test.cpp: fdpedit's start-up around the real MainWindow.
add_executable(recovery_helper recovery_helper.cpp)
target_link_libraries(recovery_helper PRIVATE fdp_app Qt6::Test)
add_dependencies(views_tests recovery_helper)
target_compile_definitions(views_tests PRIVATE RECOVERY_HELPER_PATH="$<TARGET_FILE:recovery_helper>")

add_subdirectory(no_display)
