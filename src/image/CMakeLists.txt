# Decoded texture images and their codecs (PNG through libpng, SGI by hand), without GL or Qt: used by the renderer's
# callers, the importer, the CLI and the image tests, and fuzzed on their own (tests/fuzz).
find_package(PNG REQUIRED)
add_library(fdp_image STATIC
  binary_file.cpp
  png_io.cpp
  sgi_image.cpp
)
target_include_directories(fdp_image PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(fdp_image PRIVATE fdp_sys PNG::PNG)
