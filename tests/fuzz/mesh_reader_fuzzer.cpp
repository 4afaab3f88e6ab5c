// libFuzzer target: any byte string given to the OBJ, OFF and PLY readers either parses or
// throws InputError. The first byte picks the format so one corpus covers all three.
#include "core/types.hpp"
#include "oracle/mesh_io/mesh.hpp"

#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    if (size == 0) return 0;
    const std::string_view bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
    using fixdec::oracle::MeshFormat;
    const MeshFormat formats[] = {MeshFormat::obj, MeshFormat::off, MeshFormat::ply};
    try {
        (void)fixdec::oracle::parse_mesh(bytes, "fuzz.mesh", formats[data[0] % 3]);
    } catch (const fixdec::InputError&) {}
    return 0;
}
