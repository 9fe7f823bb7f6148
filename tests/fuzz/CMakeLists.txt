# libFuzzer targets; configured only with -DFDP_BUILD_FUZZ=ON and clang (scripts/fuzz does both).
function(fdp_add_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

fdp_add_fuzzer(vrml_parser_fuzz fdp_vrml)
fdp_add_fuzzer(sgi_image_fuzz fdp_image)
fdp_add_fuzzer(fdp_reader_fuzz fdp_fdp)
fdp_add_fuzzer(png_image_fuzz fdp_image)
fdp_add_fuzzer(gzip_vrml_fuzz fdp_vrml ZLIB::ZLIB)
fdp_add_fuzzer(profile_reader_fuzz fdp_fdp)
