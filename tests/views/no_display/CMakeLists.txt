# View logic that needs neither a display nor GL (pure functions of src/views/), in an executable of its own
# without a QApplication: its many short test processes never connect to the X server that the GUI suites share.
fdp_add_test_suite(views_no_display_tests fdp_views)
