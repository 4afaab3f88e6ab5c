// The per-format parsers behind parse_mesh (oracle/mesh_io/mesh.hpp). Each validates everything
// it reads and throws InputError naming the file and the position.
#pragma once

#include "oracle/mesh_io/mesh.hpp"

#include <string>
#include <string_view>

namespace fixdec::oracle::mesh_io {

Mesh parse_obj(std::string_view bytes, const std::string& name);
Mesh parse_off(std::string_view bytes, const std::string& name);
Mesh parse_ply(std::string_view bytes, const std::string& name);

}  // namespace fixdec::oracle::mesh_io
