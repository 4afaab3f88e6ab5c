// One [[effects]] table of a scene file (core/scene/FORMAT.md "Effects"): its type, its keys
// checked against the type's (effect_info, core/scene/effect_type.hpp) and every value read and
// range-checked. Internal to the scene parser, like core/scene/toml_reader.hpp.
#pragma once

#include "core/scene/scene.hpp"
#include "core/scene/toml_reader.hpp"

#include <optional>

namespace fixdec::scene_detail {

// Throws InputError "FILE:LINE:COL: key 'effects[k].KEY': expected ..., got ..." on any problem.
EffectSpec read_effect(const TableReader& r);

// A string key whose value must name an enumerator of E; the error lists enum_names<E>().
template <NamedEnum E>
std::optional<E> read_enum(const TableReader& r, std::string_view key)
{
    const auto name = r.choice(key, enum_names<E>());
    if (!name) return std::nullopt;
    return enum_from_name<E>(*name);
}

}  // namespace fixdec::scene_detail
