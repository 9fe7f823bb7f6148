#pragma once

// The feature points of a generated face as a .fdp file, so a generated model comes with its answer: tests,
// the guide face and demos compare against it. Plain C++20, no Qt.

#include "facegen/face_generator.h"
#include "fdp/fdp_file.h"

#include <string>

namespace fdp::facegen {

// Every landmark of `model` as a point on its (surface, vertex), at that vertex's position (which is what a
// reader of writeVrml's output gets for it, bit for bit), in catalogue order. `modelName` goes into the header
// line ("1.0 NAME 0 0 0 0 0 0"). No lip vertex lists.
FdpFile toFdpFile(const FaceModel& model, const std::string& modelName);

// writeVrmlFile to `wrlPath` and, unless `fdpPath` is empty, fdp::writeFdpFile to `fdpPath` (both atomic; the
// header names the .wrl file without its folder). Returns false and sets *error (when given) if either fails;
// the .wrl may then already be written.
bool writeFaceFiles(const FaceModel& model, const std::string& wrlPath, const std::string& fdpPath,
                    std::string* error = nullptr);

}  // namespace fdp::facegen
