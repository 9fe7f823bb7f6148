fdp_add_test_suite(render_tests fdp_render fdp_render_headless ZLIB::ZLIB)
