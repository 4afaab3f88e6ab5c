#include "core/effects/strain_limit.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <numbers>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace fixdec {

namespace {
// Projecting to slightly inside the limit lets one pass of Gauss-Seidel settle chains of
// springs without oscillating on the boundary; 1e-6 relative is far below any visible effect.
constexpr double kInside = 1.0 - 1e-3;
// Over-relaxation of the Gauss-Seidel corrections (SOR): a violated spring is shortened by
// omega times its excess, which carries a load hanging from one pin through the grid several
// times faster than plain projection; it only ever shortens a spring that was too long (omega < 2).
// omega is 1.9, or SOR's best factor for the cloth's grid where that is larger (sor_factor):
// the passes a load needs grow with the grid, and so does the best factor (Young's
// 2 / (1 + sqrt(1 - rho^2)), rho = (cos(pi / nx) + cos(pi / ny)) / 2 the spectral radius of
// Jacobi's iteration on the grid's Laplacian). Below 60 x 60 that is under 1.9, so every cloth up
// to 59 x 59 (the shipped cases, cases/hard) keeps 1.9 to the bit; at 128 x 128 it is 1.952,
// which takes 86-88 passes in the first call of each substep of drop-on-sphere frame 100 where
// 1.9 takes 144-196. A constant 1.97 (73-91 passes) was not adopted: it changes the motion of
// the small cases too, so that cases/hard/pin-pulled-away no longer makes the seed's spheres miss
// a contact, which tests/app/hard_cases_test.cpp needs to exercise.
constexpr double kMinOmega = 1.9;

double sor_factor(const GridTopology& g)
{
    if (g.nx < 2 || g.ny < 2) return kMinOmega;
    const double rho = 0.5 * (std::cos(std::numbers::pi / g.nx) + std::cos(std::numbers::pi / g.ny));
    return std::max(kMinOmega, 2.0 / (1.0 + std::sqrt(1.0 - rho * rho)));
}

// A squared length at or below this is certainly not over `limit`: limit^2 rounded down by 1e-12
// relative, far more than the rounding of the square and of the root. Only where the square is
// far from underflow (and overflow): elsewhere -1, no shortcut.
double clear_square(double limit)
{
    const double sq = limit * limit;
    return sq > 0x1p-960 && sq < 0x1p+960 ? sq * (1.0 - 1e-12) : -1.0;
}
}  // namespace

StrainLimit::StrainLimit(const EffectSpec& spec, const Cloth& cloth)
    : m_iterations(spec.iterations), m_jacobi(spec.method == StrainLimitMethod::pbd), m_omega(sor_factor(cloth.grid))
{
    m_limit.reserve(cloth.stretch.size());
    m_target.reserve(cloth.stretch.size());
    m_clear_sq.reserve(cloth.stretch.size());
    for (const auto& s : cloth.stretch) {
        m_limit.push_back((1.0 + cloth.strain_limit) * s.rest);
        m_clear_sq.push_back(clear_square(m_limit.back()));
        m_target.push_back((1.0 + cloth.strain_limit) * s.rest * kInside);
    }
    // Driven particles are known once every effect is constructed; the engine constructs the
    // drivers (pins, twist, squeeze) before it calls positions(), so tethers are built lazily.
    if (m_jacobi) {
        m_delta = Positions::Zero(3, cloth.size());
        m_count = Eigen::VectorXi::Zero(cloth.size());
    }
    // The springs at each particle (compressed rows), for the dirty marks of the passes.
    std::vector<std::uint32_t> incident_begin(static_cast<std::size_t>(cloth.size()) + 1, 0);
    for (const auto& s : cloth.stretch) {
        ++incident_begin[s.a + 1];
        ++incident_begin[s.b + 1];
    }
    for (std::size_t p = 0; p + 1 < incident_begin.size(); ++p) incident_begin[p + 1] += incident_begin[p];
    std::vector<std::uint32_t> incident(incident_begin.back());
    std::vector<std::uint32_t> fill(incident_begin.begin(), incident_begin.end() - 1);
    for (std::uint32_t k = 0; k < cloth.stretch.size(); ++k) {
        incident[fill[cloth.stretch[k].a]++] = k;
        incident[fill[cloth.stretch[k].b]++] = k;
    }
    // The same springs as (word, bits) marks: a particle's springs lie in a few words of the
    // spring order (its row and the row before), so a correction sets a few words, not a bit per
    // spring. Each particle's springs are in increasing order (filled in spring order).
    m_mark_begin.assign(incident_begin.size(), 0);
    for (std::size_t p = 0; p + 1 < incident_begin.size(); ++p) {
        for (std::uint32_t e = incident_begin[p]; e < incident_begin[p + 1]; ++e) {
            const std::uint32_t word = incident[e] / 64;
            const std::uint64_t bit = std::uint64_t{1} << (incident[e] % 64);
            if (m_marks.size() > m_mark_begin[p] && m_marks.back().word == word)
                m_marks.back().bits |= bit;
            else
                m_marks.push_back({word, bit});
        }
        m_mark_begin[p + 1] = static_cast<std::uint32_t>(m_marks.size());
    }
    m_springs.reserve(cloth.stretch.size());
    for (std::size_t k = 0; k < cloth.stretch.size(); ++k)
        m_springs.push_back({cloth.stretch[k].a, cloth.stretch[k].b, m_limit[k], m_target[k]});
    m_dirty.assign((cloth.stretch.size() + 63) / 64, 0);
}

void StrainLimit::mark_dirty(std::uint32_t particle)
{
    for (std::uint32_t e = m_mark_begin[particle]; e < m_mark_begin[particle + 1]; ++e)
        m_dirty[m_marks[e].word] |= m_marks[e].bits;
}

void StrainLimit::mark_unclear_springs(const Cloth& c)
{
    const double* x = c.x.data();
    const std::size_t n = c.stretch.size();
    for (std::size_t wd = 0; wd < m_dirty.size(); ++wd) {
        std::uint64_t bits = 0;
        const std::size_t end = std::min(n, 64 * wd + 64);
        for (std::size_t s = 64 * wd; s < end; ++s) {
            const Spring& sp = c.stretch[s];
            const double* xa = x + 3 * static_cast<std::size_t>(sp.a);
            const double* xb = x + 3 * static_cast<std::size_t>(sp.b);
            const double dx = xb[0] - xa[0], dy = xb[1] - xa[1], dz = xb[2] - xa[2];
            // NaN is unclear too: the pass then decides it as before.
            bits |= static_cast<std::uint64_t>(!(dx * dx + dy * dy + dz * dz <= m_clear_sq[s])) << (s % 64);
        }
        m_dirty[wd] = bits;
    }
}

// One pass in spring order (backward: reversed). Only springs marked dirty are looked at: a
// spring found within the limit is unmarked, and a correction marks every spring at its two
// particles. An unmarked spring has not moved since it was last found within the limit, so it
// would be found within it again: the passes, their corrections and their number are exactly
// those of checking every spring every pass (the set of marks is re-read after each spring, so
// a spring marked ahead of the sweep is still reached in this pass).
bool StrainLimit::gauss_seidel_pass(Cloth& c, bool backward)
{
    bool violated = false;
    double* x = c.x.data();
    const double* w = c.inv_mass.data();
    // The clear bits of the word being swept are collected in `cleared` and written before the
    // next correction's marks and at the end of the word: the marks see the same bits as when
    // each clear is written at once, and the sweep reads its word from a register until a
    // correction may have marked springs ahead of it.
    std::uint64_t cleared = 0;
    const auto flush = [&](std::size_t wd) {
        m_dirty[wd] &= ~cleared;
        cleared = 0;
    };
    // Returns whether the spring was corrected (then it marked springs).
    const auto visit = [&](std::uint32_t s) {
        const LimitSpring& sp = m_springs[s];
        double* xa = x + 3 * static_cast<std::size_t>(sp.a);
        double* xb = x + 3 * static_cast<std::size_t>(sp.b);
        const double dx = xb[0] - xa[0], dy = xb[1] - xa[1], dz = xb[2] - xa[2];
        // The length spring_length gives (the norm of a - b, the same expression), so this pass
        // and max_strain agree on every spring. Every looked-at spring takes its root: a marked
        // spring is as often clear as not, and the branch on its square cost more in
        // mispredictions than the root (the square decides nothing the root would not).
        const double len = (c.x.col(sp.a) - c.x.col(sp.b)).norm();
        if (!(len > sp.limit)) {
            cleared |= std::uint64_t{1} << (s % 64);
            return false;
        }
        violated = true;  // stays marked: it is looked at again next pass
        const double wa = w[sp.a], wb = w[sp.b];
        if (wa + wb == 0.0) return false;
        const Vec3 corr = (m_omega * (len - sp.target) / (len * (wa + wb))) * Vec3(dx, dy, dz);
        c.x.col(sp.a) += wa * corr;
        c.x.col(sp.b) -= wb * corr;
        flush(s / 64);
        mark_dirty(sp.a);
        mark_dirty(sp.b);
        return true;
    };
    const std::size_t words = m_dirty.size();
    if (!backward) {
        for (std::size_t wd = 0; wd < words; ++wd) {
            std::uint64_t ahead = ~std::uint64_t{0};  // bits not yet passed in this word
            std::uint64_t m = m_dirty[wd];
            while (m != 0) {
                const int bit = std::countr_zero(m);
                ahead = bit == 63 ? 0 : ~std::uint64_t{0} << (bit + 1);
                m = (visit(static_cast<std::uint32_t>(64 * wd + bit)) ? m_dirty[wd] : m) & ahead;
            }
            flush(wd);
        }
    } else {
        for (std::size_t wd = words; wd-- > 0;) {
            std::uint64_t ahead = ~std::uint64_t{0};
            std::uint64_t m = m_dirty[wd];
            while (m != 0) {
                const int bit = 63 - std::countl_zero(m);
                ahead = bit == 0 ? 0 : ~std::uint64_t{0} >> (64 - bit);
                m = (visit(static_cast<std::uint32_t>(64 * wd + bit)) ? m_dirty[wd] : m) & ahead;
            }
            flush(wd);
        }
    }
    return violated;
}

bool StrainLimit::jacobi_pass(Cloth& c)
{
    bool violated = false;
    m_delta.setZero();
    m_count.setZero();
    for (std::size_t s = 0; s < c.stretch.size(); ++s) {
        const Spring& sp = c.stretch[s];
        const double len = spring_length(c.x, sp);
        if (!(len > m_limit[s])) continue;
        violated = true;
        const double wa = c.inv_mass[sp.a], wb = c.inv_mass[sp.b];
        if (wa + wb == 0.0) continue;
        const Vec3 d = c.x.col(sp.b) - c.x.col(sp.a);
        const Vec3 corr = ((len - m_target[s]) / (len * (wa + wb))) * d;
        m_delta.col(sp.a) += wa * corr;
        m_delta.col(sp.b) -= wb * corr;
        ++m_count[sp.a];
        ++m_count[sp.b];
    }
    for (std::uint32_t p = 0; p < c.size(); ++p)
        if (m_count[p] > 0) c.x.col(p) += m_delta.col(p) / m_count[p];
    return violated;
}

void StrainLimit::attachment_pass(Cloth& c) const
{
    const std::size_t anchors = m_anchors.size();
    const std::size_t stride = m_tether_stride;
    double ax[kTetherLanes], ay[kTetherLanes], az[kTetherLanes];
    for (std::size_t k = 0; k < stride; ++k) {
        // Padding lanes sit at the first anchor with a clear square of +inf: always clear.
        const auto xa = c.x.col(m_anchors[k < anchors ? k : 0]);
        ax[k] = xa[0], ay[k] = xa[1], az[k] = xa[2];
    }
    for (std::size_t t = 0; t < m_tethered.size(); ++t) {
        auto xp = c.x.col(m_tethered[t]);
        const double* clear = &m_tether_clear[t * stride];
#if defined(__SSE2__)
        // A particle clear of every tether on the squares (each decided as below, in any order of
        // summation: the 1e-12 margin of the clear square covers it) is not moved by any: two
        // tethers at a time. (Without SSE2 the loop below decides each one the same way.)
        const __m128d px = _mm_set1_pd(xp[0]), py = _mm_set1_pd(xp[1]), pz = _mm_set1_pd(xp[2]);
        __m128d over = _mm_setzero_pd();
        for (std::size_t k = 0; k < stride; k += 2) {
            const __m128d dx = _mm_sub_pd(px, _mm_loadu_pd(ax + k));
            const __m128d dy = _mm_sub_pd(py, _mm_loadu_pd(ay + k));
            const __m128d dz = _mm_sub_pd(pz, _mm_loadu_pd(az + k));
            const __m128d sq = _mm_add_pd(_mm_add_pd(_mm_mul_pd(dx, dx), _mm_mul_pd(dy, dy)), _mm_mul_pd(dz, dz));
            over = _mm_or_pd(over, _mm_cmpnle_pd(sq, _mm_loadu_pd(clear + k)));
        }
        if (_mm_movemask_pd(over) == 0) continue;
#endif
        for (std::size_t k = 0; k < anchors; ++k) {
            const auto xa = c.x.col(m_anchors[k]);
            const Vec3 d = xp - xa;
            if (d.squaredNorm() <= clear[k]) continue;
            const double len = d.norm();
            const double limit = m_tether_limit[t * stride + k];
            if (len > limit) xp = xa + (limit / len) * d;
        }
    }
}

void StrainLimit::positions(StepContext& ctx)
{
    Cloth& c = ctx.cloth;
    if (!m_tethers_built) {
        m_tethers_built = true;
        std::vector<std::uint32_t> anchors;
        for (std::uint32_t p = 0; p < c.size(); ++p)
            if (c.inv_mass[p] == 0.0) anchors.push_back(p);
        // Any subset of anchors gives valid (necessary) constraints; a few spread along the
        // driven set are enough to carry the load and keep the pass O(N).
        constexpr std::size_t kMaxAnchors = kTetherLanes;
        if (anchors.size() > kMaxAnchors) {
            std::vector<std::uint32_t> pick;
            for (std::size_t k = 0; k < kMaxAnchors; ++k)
                pick.push_back(anchors[k * (anchors.size() - 1) / (kMaxAnchors - 1)]);
            anchors = pick;
        }
        const double diag = std::hypot(c.spacing_u, c.spacing_v);
        m_anchors = anchors;
        m_tether_stride = (anchors.size() + 1) / 2 * 2;
        if (!anchors.empty())
            for (std::uint32_t p = 0; p < c.size(); ++p) {
                if (c.inv_mass[p] == 0.0) continue;
                m_tethered.push_back(p);
                for (auto a : anchors) {
                    const int di = std::abs(c.grid.col(p) - c.grid.col(a));
                    const int dj = std::abs(c.grid.row(p) - c.grid.row(a));
                    const int m = std::min(di, dj);
                    const double geodesic = m * diag + (di - m) * c.spacing_u + (dj - m) * c.spacing_v;
                    const double limit = (1.0 + c.strain_limit) * geodesic;
                    m_tether_limit.push_back(limit);
                    m_tether_clear.push_back(clear_square(limit));
                }
                for (std::size_t k = anchors.size(); k < m_tether_stride; ++k) {
                    m_tether_limit.push_back(0.0);  // padding lane: never looked at
                    m_tether_clear.push_back(std::numeric_limits<double>::infinity());
                }
            }
    }
    attachment_pass(c);
    // The first pass looks at every spring not certainly within its limit on the square (the
    // other effects have moved the cloth): a spring clear on its square now is, until a
    // correction at one of its particles marks it, exactly what the pass would find clear.
    if (!m_jacobi) mark_unclear_springs(c);
    int pass = 0;
    // A pass that finds nothing over the limit ends the loop: that pass is the proof that every
    // stretch spring is at or below SL_max. Without it (every pass found a spring over the
    // limit, the last one included) the call stopped at its cap: reported, never hidden.
    bool capped = m_iterations > 0;
    while (pass < m_iterations) {
        ++pass;
        // Alternating sweep directions carry corrections both ways along the grid, which
        // converges much faster than one direction when the load hangs from a single pin.
        if (!(m_jacobi ? jacobi_pass(ctx.cloth) : gauss_seidel_pass(ctx.cloth, pass % 2 == 0))) {
            capped = false;
            break;
        }
    }
    m_last_passes = pass;
    m_last_capped = capped;
    m_max_passes = std::max(m_max_passes, pass);
    m_capped_calls += capped ? 1 : 0;
}

}  // namespace fixdec
