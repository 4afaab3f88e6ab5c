// A scene on a different n x n grid, so one case can be measured at several cloth sizes.
// Pins keep their relative place on the grid (a corner stays a corner, the top middle stays the
// top middle); the thickness and the fold gap (the parser has resolved their defaults) keep their
// ratio to the grid spacing. The physical size, mass and stiffnesses are the scene's.
#pragma once

#include "core/scene/scene.hpp"
#include "core/scene/scene_writer.hpp"
#include "core/types.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace fixdec::app::report {

inline int remap_grid_index(int i, int n_old, int n_new)
{
    if (n_old < 2) return 0;
    return static_cast<int>(std::lround(static_cast<double>(i) * (n_new - 1) / (n_old - 1)));
}

// Throws InputError when nx or ny < 2. The result is not validated (two pins can land on one node
// of a coarse grid): validated_scene writes it as TOML and parses it back, so it is exactly a
// scene the parser accepts.
inline Scene resize_scene(const Scene& s, int nx, int ny)
{
    if (nx < 2 || ny < 2)
        throw InputError(s.source_path + ": cannot resize to a " + std::to_string(nx) + "x" + std::to_string(ny) + " grid");
    Scene t = s;
    t.cloth.nx = nx;
    t.cloth.ny = ny;
    for (auto& p : t.pins) {
        p.i = remap_grid_index(p.i, s.cloth.nx, nx);
        p.j = remap_grid_index(p.j, s.cloth.ny, ny);
    }
    const double old_spacing = std::min(s.cloth.width / (s.cloth.nx - 1), s.cloth.height / (s.cloth.ny - 1));
    const double new_spacing = std::min(t.cloth.width / (nx - 1), t.cloth.height / (ny - 1));
    t.cloth.thickness = s.cloth.thickness * new_spacing / old_spacing;
    t.cloth.fold_gap = s.cloth.fold_gap * new_spacing / old_spacing;
    return t;
}

// The same on an n x n grid.
inline Scene resize_scene(const Scene& s, int n) { return resize_scene(s, n, n); }

// Parses the scene's TOML form back: the one validation every sweep configuration passes before
// any run starts. The source path is kept for the records.
inline Scene validated_scene(const Scene& s, const std::string& what)
{
    Scene v = parse_scene(scene_to_toml(s), what);
    v.source_path = s.source_path;
    return v;
}

} // namespace fixdec::app::report
