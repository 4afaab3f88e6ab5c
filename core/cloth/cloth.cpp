#include "core/cloth/cloth.hpp"

#include <algorithm>
#include <cmath>
#include <random>

namespace fixdec {

double Cloth::longest_rest() const
{
    double m = 0.0;
    for (const auto& s : stretch) m = std::max(m, s.rest);
    return m;
}

Cloth build_cloth(const ClothSpec& spec, std::uint64_t seed)
{
    Cloth c;
    c.grid = GridTopology{spec.nx, spec.ny};
    const std::uint32_t n = c.grid.size();
    c.spacing_u = spec.width / (spec.nx - 1);
    c.spacing_v = spec.height / (spec.ny - 1);
    c.thickness = spec.thickness;
    c.strain_limit = spec.strain_limit;
    c.neighbour_rings = spec.neighbour_rings;

    const Vec3 u = spec.axis_u.normalized();
    const Vec3 v = spec.axis_v.normalized();
    const Vec3 normal = u.cross(v).normalized();
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> jitter(-spec.jitter, spec.jitter);

    c.x.resize(3, n);
    for (int j = 0; j < spec.ny; ++j)
        for (int i = 0; i < spec.nx; ++i) {
            Vec3 p = spec.origin + (i * c.spacing_u) * u + (j * c.spacing_v) * v;
            if (spec.jitter > 0.0) p += jitter(rng) * normal;
            c.x.col(c.grid.index(i, j)) = p;
        }
    // Springs take their rest lengths from the flat grid, before any folding.
    c.x_rest = c.x;
    switch (spec.shape) {
    case ClothShape::flat: break;
    case ClothShape::accordion: {
        // Columns zigzag back and forth along u, one layer of `width` columns after another,
        // each layer `gap` above the last: consecutive columns stay at most one spacing apart.
        const int layers = std::max(1, std::min(spec.fold_layers, spec.nx));
        const int width = (spec.nx + layers - 1) / layers;
        const double gap = spec.fold_gap > 0.0 ? spec.fold_gap : 0.6 * spec.thickness;
        for (int j = 0; j < spec.ny; ++j)
            for (int i = 0; i < spec.nx; ++i) {
                const int layer = i / width, k = i % width;
                const int along = layer % 2 == 0 ? k : width - 1 - k;
                c.x.col(c.grid.index(i, j)) =
                    spec.origin + (along * c.spacing_u) * u + (j * c.spacing_v) * v + (layer * gap) * normal;
            }
        break;
    }
    }
    c.x_start = c.x;
    c.v = Positions::Zero(3, n);
    c.mass = Eigen::VectorXd::Constant(n, spec.mass / n);
    c.inv_mass = c.mass.cwiseInverse();

    auto add = [&c](std::vector<Spring>& list, std::uint32_t a, std::uint32_t b) {
        list.push_back({a, b, (c.x_rest.col(a) - c.x_rest.col(b)).norm()});
    };
    for (int j = 0; j < spec.ny; ++j)
        for (int i = 0; i < spec.nx; ++i) {
            const auto p = c.grid.index(i, j);
            if (i + 1 < spec.nx) add(c.stretch, p, c.grid.index(i + 1, j));
            if (j + 1 < spec.ny) add(c.stretch, p, c.grid.index(i, j + 1));
            if (i + 1 < spec.nx && j + 1 < spec.ny) {
                add(c.stretch, p, c.grid.index(i + 1, j + 1));
                add(c.stretch, c.grid.index(i + 1, j), c.grid.index(i, j + 1));
            }
            if (i + 2 < spec.nx) add(c.bend, p, c.grid.index(i + 2, j));
            if (j + 2 < spec.ny) add(c.bend, p, c.grid.index(i, j + 2));
        }
    c.triangles = grid_triangles(c.grid);
    return c;
}

double max_strain(const Cloth& cloth)
{
    // The result is the largest spring_length / rest - 1 (at least 0), each evaluated as written.
    // A spring whose squared length is below (1 + m)^2 (1 - 1e-9) rest^2, m the largest so far,
    // cannot beat m (the rounding of both sides is ~1e-16 relative), so it is passed over
    // without a root or a division: the engine calls this every substep.
    double m = 0.0;
    double bound = 1.0 - 1e-9;  // (1 + m)^2 (1 - 1e-9)
    const double* x = cloth.x.data();
    for (const auto& s : cloth.stretch) {
        const double* a = x + 3 * static_cast<std::size_t>(s.a);
        const double* b = x + 3 * static_cast<std::size_t>(s.b);
        const double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
        if (dx * dx + dy * dy + dz * dz < bound * (s.rest * s.rest)) continue;
        const double strain = spring_length(cloth.x, s) / s.rest - 1.0;
        if (strain > m) {
            m = strain;
            bound = (1.0 + m) * (1.0 + m) * (1.0 - 1e-9);
        }
    }
    return m;
}

double kinetic_energy(const Cloth& cloth)
{
    double e = 0.0;
    for (std::uint32_t p = 0; p < cloth.size(); ++p)
        if (cloth.inv_mass[p] > 0.0) e += 0.5 * cloth.mass[p] * cloth.v.col(p).squaredNorm();
    return e;
}

}  // namespace fixdec
