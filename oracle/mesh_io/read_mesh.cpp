#include "oracle/mesh_io/mesh.hpp"
#include "oracle/mesh_io/readers.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

namespace fixdec::oracle {

MeshFormat mesh_format_from_path(const std::filesystem::path& path)
{
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (ext == ".obj") return MeshFormat::obj;
    if (ext == ".ply") return MeshFormat::ply;
    if (ext == ".off") return MeshFormat::off;
    throw InputError(path.string() + ": unknown mesh format '" + ext + "' (expected .obj, .ply or .off)");
}

std::string read_file_bytes(const std::filesystem::path& path)
{
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) throw InputError(path.string() + ": cannot read: is a directory");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path.string() + ": cannot read: " + std::strerror(errno));
    std::ostringstream content;
    content << in.rdbuf();
    if (in.bad()) throw InputError(path.string() + ": cannot read: I/O error");
    return std::move(content).str();
}

Mesh parse_mesh(std::string_view bytes, const std::string& name, MeshFormat format)
{
    switch (format) {
    case MeshFormat::obj: return mesh_io::parse_obj(bytes, name);
    case MeshFormat::ply: return mesh_io::parse_ply(bytes, name);
    case MeshFormat::off: return mesh_io::parse_off(bytes, name);
    }
    throw InputError(name + ": unknown mesh format");
}

Mesh read_mesh(const std::filesystem::path& path)
{
    const MeshFormat format = mesh_format_from_path(path);
    return parse_mesh(read_file_bytes(path), path.string(), format);
}

}  // namespace fixdec::oracle
