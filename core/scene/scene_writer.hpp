#pragma once
#include "core/scene/scene.hpp"

#include <string>

namespace fixdec {

// Writes a scene as TOML that load_scene reads back to the same Scene (numbers to 17
// significant digits, so every double round-trips exactly). Used for the minimised failing
// scenes of `fixdec fuzz` and for replay records.
std::string scene_to_toml(const Scene& scene);

}  // namespace fixdec
