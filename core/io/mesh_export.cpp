#include "core/io/mesh_export.hpp"

#include "core/io/atomic_file.hpp"

#include <cstdio>
#include <string>

namespace fixdec {

void write_obj(const std::filesystem::path& path, const Positions& x, const std::vector<Triangle>& triangles)
{
    std::string out;
    out.reserve(static_cast<std::size_t>(x.cols()) * 64 + triangles.size() * 32);
    char line[160];
    for (Eigen::Index p = 0; p < x.cols(); ++p) {
        const int n = std::snprintf(line, sizeof line, "v %.17g %.17g %.17g\n", x(0, p), x(1, p), x(2, p));
        out.append(line, static_cast<std::size_t>(n));
    }
    for (const auto& t : triangles) {
        const int n = std::snprintf(line, sizeof line, "f %u %u %u\n", t[0] + 1, t[1] + 1, t[2] + 1);
        out.append(line, static_cast<std::size_t>(n));
    }
    write_file_atomic(path, out);
}

}  // namespace fixdec
