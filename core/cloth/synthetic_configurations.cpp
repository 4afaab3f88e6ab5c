#include "core/cloth/synthetic_configurations.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace fixdec {

namespace {

// splitmix64: a fixed, portable stream (std::uniform_real_distribution is not specified exactly
// enough to give the same configuration on every standard library).
class SplitMix64 {
public:
    explicit SplitMix64(std::uint64_t seed) : m_state(seed) {}
    std::uint64_t next()
    {
        std::uint64_t z = (m_state += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
    // Uniform in [0, 1) with 53 random bits.
    double uniform() { return static_cast<double>(next() >> 11) * 0x1p-53; }
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

private:
    std::uint64_t m_state;
};

void require_grid_size(int n, const char* what)
{
    if (n < 2)
        throw InputError(std::string(what) + ": the grid needs at least 2 x 2 particles (n = " + std::to_string(n) +
                         ")");
}

SyntheticConfiguration make_base(const char* name, int n)
{
    SyntheticConfiguration c;
    c.name = name;
    c.grid = GridTopology{n, n};
    c.h = kSyntheticSpacing;
    c.thickness = 0.5 * c.h;
    c.neighbour_rings = 2;
    c.x.resize(3, static_cast<Eigen::Index>(c.grid.size()));
    return c;
}

// The structural and shear springs of a grid as index pairs, each once.
std::vector<std::array<std::uint32_t, 2>> structural_shear_springs(const GridTopology& g)
{
    std::vector<std::array<std::uint32_t, 2>> s;
    for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < g.nx; ++i) {
            const std::uint32_t p = g.index(i, j);
            if (i + 1 < g.nx) s.push_back({p, g.index(i + 1, j)});
            if (j + 1 < g.ny) s.push_back({p, g.index(i, j + 1)});
            if (i + 1 < g.nx && j + 1 < g.ny) s.push_back({p, g.index(i + 1, j + 1)});
            if (i > 0 && j + 1 < g.ny) s.push_back({p, g.index(i - 1, j + 1)});
        }
    return s;
}

double shear_bound(double h) { return (1.0 + kSyntheticStrainSlack) * std::numbers::sqrt2 * h; }

void finish_spring_bound(SyntheticConfiguration& c)
{
    c.max_spring_length = std::max(shear_bound(c.h), max_structural_shear_spring(c.x, c.grid));
}

}  // namespace

double max_structural_shear_spring(const Positions& x, const GridTopology& grid)
{
    double longest = 0.0;
    for (const auto& s : structural_shear_springs(grid))
        longest = std::max(longest, (x.col(s[0]) - x.col(s[1])).norm());
    return longest;
}

SyntheticConfiguration accordion_fold(int n, int layers, double gap_ratio)
{
    require_grid_size(n, "accordion_fold");
    if (layers < 1) throw InputError("accordion_fold: layers must be >= 1");
    if (!std::isfinite(gap_ratio) || gap_ratio <= 0.0)
        throw InputError("accordion_fold: gap_ratio must be positive and finite");
    SyntheticConfiguration c = make_base("accordion", n);
    const double gap = gap_ratio * c.thickness;
    // Rows [L m, (L + 1) m) form layer L; odd layers run backwards, so the last row of one layer
    // and the first row of the next lie one gap apart, straight above each other (the fold).
    const int rows_per_layer = (n + layers - 1) / layers;
    for (int j = 0; j < n; ++j) {
        const int layer = j / rows_per_layer;
        const int t = j - layer * rows_per_layer;
        const int along = (layer % 2 == 0) ? t : rows_per_layer - 1 - t;
        for (int i = 0; i < n; ++i) c.x.col(c.grid.index(i, j)) = Vec3(i * c.h, along * c.h, layer * gap);
    }
    finish_spring_bound(c);
    return c;
}

SyntheticConfiguration crumpled_ball(int n, std::uint64_t seed)
{
    require_grid_size(n, "crumpled_ball");
    SyntheticConfiguration c = make_base("crumpled", n);
    SplitMix64 rng(seed ^ 0x6372756D706C6564ull);

    // In-plane compression of the rest grid, plus a sum of plane waves in the grid parameter
    // (i, j): each wave displaces along its own random 3D direction, with an amplitude
    // proportional to its wavelength so every wave bends the sheet about equally.
    // Tuned so the true contact count is about 2.1 pairs per particle at n = 64..256 and the mean
    // structural spring about 0.42 h (the measured configuration B: about 2, mean 0.38 h).
    constexpr double kCompression = 0.21;
    constexpr int kWaves = 12;
    constexpr double kSlope = 0.04;  // amplitude / wavelength
    struct Wave {
        double kx, ky, phase, amplitude;
        Vec3 direction;
    };
    std::array<Wave, kWaves> waves{};
    for (Wave& w : waves) {
        const double wavelength = rng.uniform(6.0, 16.0);  // in grid steps
        const double angle = rng.uniform(0.0, 2.0 * std::numbers::pi);
        const double kk = 2.0 * std::numbers::pi / wavelength;
        w.kx = kk * std::cos(angle);
        w.ky = kk * std::sin(angle);
        w.phase = rng.uniform(0.0, 2.0 * std::numbers::pi);
        w.amplitude = kSlope * wavelength * c.h;
        const double z = rng.uniform(-1.0, 1.0);
        const double phi = rng.uniform(0.0, 2.0 * std::numbers::pi);
        const double rho = std::sqrt(std::max(0.0, 1.0 - z * z));
        w.direction = Vec3(rho * std::cos(phi), rho * std::sin(phi), z);
    }
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            Vec3 p(kCompression * i * c.h, kCompression * j * c.h, 0.0);
            for (const Wave& w : waves) p += w.amplitude * std::sin(w.kx * i + w.ky * j + w.phase) * w.direction;
            c.x.col(c.grid.index(i, j)) = p;
        }

    // Provot strain limiting (algorithms.md "The cloth"): shorten every spring longer than
    // SL_max symmetrically, Gauss-Seidel, until none is (or the iteration cap); the reported
    // bound is then the longest remaining spring if that is still longer.
    const double limit = shear_bound(c.h);
    const auto springs = structural_shear_springs(c.grid);
    for (int iteration = 0; iteration < 200; ++iteration) {
        bool stretched = false;
        for (const auto& s : springs) {
            const Vec3 d = c.x.col(s[1]) - c.x.col(s[0]);
            const double len = d.norm();
            if (len > limit) {
                const Vec3 corr = (0.5 * (len - limit) / len) * d;
                c.x.col(s[0]) += corr;
                c.x.col(s[1]) -= corr;
                stretched = true;
            }
        }
        if (!stretched) break;
    }
    finish_spring_bound(c);
    return c;
}

SyntheticConfiguration flat_sheet(int n)
{
    require_grid_size(n, "flat_sheet");
    SyntheticConfiguration c = make_base("flat", n);
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) c.x.col(c.grid.index(i, j)) = Vec3(i * c.h, j * c.h, 0.0);
    finish_spring_bound(c);
    return c;
}

}  // namespace fixdec
