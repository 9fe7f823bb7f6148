fdp_add_test_suite(image_tests fdp_image ZLIB::ZLIB)
