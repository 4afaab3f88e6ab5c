// libFuzzer target: any byte string given to the scene parser either parses or throws
// InputError; anything else (another exception, a crash, a sanitizer report) is a bug.
#include "core/scene/scene.hpp"

#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    try {
        (void)fixdec::parse_scene(std::string(reinterpret_cast<const char*>(data), size), "fuzz.toml");
    } catch (const fixdec::InputError&) {}
    return 0;
}
