#pragma once
#include "core/types.hpp"

#include <filesystem>
#include <vector>

namespace fixdec {

// Writes positions + triangles as a Wavefront OBJ (coordinates to 17 significant digits, so the
// file reproduces the double configuration exactly). Atomic (temporary file, then rename).
void write_obj(const std::filesystem::path& path, const Positions& x, const std::vector<Triangle>& triangles);

}  // namespace fixdec
