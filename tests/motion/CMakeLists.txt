# fdp_image, nlohmann-json and Assimp for the export tests: the glTF export's embedded PNG and its JSON are read
# back, and Assimp reads the .glb as other tools would.
find_package(assimp 5.2 REQUIRED)
fdp_add_test_suite(motion_tests fdp_motion fdp_facegen fdp_vrml fdp_fdp fdp_image nlohmann_json::nlohmann_json
  assimp::assimp)
