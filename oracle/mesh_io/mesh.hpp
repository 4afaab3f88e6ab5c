// A triangle mesh read from a file (OBJ, PLY or OFF), the input of `fixdec certify` and of the
// oracle tests on external data. Polygons are fan-triangulated (v0, vi, vi+1) in file order.
#pragma once

#include "core/types.hpp"

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace fixdec::oracle {

struct Mesh {
    Positions V;  // 3 x #V vertex positions, all finite
    // #F triangles, every index < #V, the three indices of each distinct (a file face that names
    // a vertex twice is rejected). Zero-area triangles with distinct indices (collinear or
    // coincident points) are kept; the triangle oracle reports them as degenerate.
    std::vector<Triangle> F;
};

enum class MeshFormat { obj, ply, off };

// From the extension (.obj, .ply, .off, any case). Throws InputError for anything else.
MeshFormat mesh_format_from_path(const std::filesystem::path& path);

// The whole file as bytes. Throws InputError ("FILE: cannot read: reason").
std::string read_file_bytes(const std::filesystem::path& path);

// Parses `bytes` as `format`; `name` is the file name used in error messages. Throws InputError
// "NAME:LINE:COL: what" (binary PLY: "NAME:byte OFFSET: what") for any malformed content, an
// index out of range, a face that names a vertex twice, a NaN or infinite coordinate, a truncated
// file, a declared count the file is too small to hold, or a file without any face.
Mesh parse_mesh(std::string_view bytes, const std::string& name, MeshFormat format);

// read_file_bytes + parse_mesh with the format from the extension.
Mesh read_mesh(const std::filesystem::path& path);

}  // namespace fixdec::oracle
