// A scene on a different n x n grid, so one case can be measured at several cloth sizes.
// Pins keep their relative place on the grid (a corner stays a corner, the top middle stays the
// top middle); the thickness and the fold gap (the parser has resolved their defaults) keep their
// ratio to the grid spacing. The physical size, mass and stiffnesses are the scene's.
#pragma once

#include "core/scene/scene.hpp"

#include <string>

namespace fixdec::app::report {

// Index i of an n_old grid moved to the same relative place on an n_new grid.
int remap_grid_index(int i, int n_old, int n_new);

// Throws InputError when nx or ny < 2. The result is not validated (two pins can land on one node
// of a coarse grid): validated_scene writes it as TOML and parses it back, so it is exactly a
// scene the parser accepts.
Scene resize_scene(const Scene& s, int nx, int ny);

// The same on an n x n grid.
Scene resize_scene(const Scene& s, int n);

// Parses the scene's TOML form back: the one validation every sweep configuration passes before
// any run starts. The source path is kept for the records.
Scene validated_scene(const Scene& s, const std::string& what);

}  // namespace fixdec::app::report
