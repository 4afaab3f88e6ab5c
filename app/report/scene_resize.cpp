#include "app/report/scene_resize.hpp"

#include "core/scene/scene_writer.hpp"
#include "core/types.hpp"

#include <algorithm>
#include <cmath>

namespace fixdec::app::report {

int remap_grid_index(int i, int n_old, int n_new)
{
    if (n_old < 2) return 0;
    return static_cast<int>(std::lround(static_cast<double>(i) * (n_new - 1) / (n_old - 1)));
}

Scene resize_scene(const Scene& s, int nx, int ny)
{
    if (nx < 2 || ny < 2)
        throw InputError(s.source_path + ": cannot resize to a " + std::to_string(nx) + "x" + std::to_string(ny) +
                         " grid");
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

Scene resize_scene(const Scene& s, int n) { return resize_scene(s, n, n); }

Scene validated_scene(const Scene& s, const std::string& what)
{
    Scene v = parse_scene(scene_to_toml(s), what);
    v.source_path = s.source_path;
    return v;
}

}  // namespace fixdec::app::report
