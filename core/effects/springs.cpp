#include "core/effects/springs.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define FIXDEC_SPRINGS_AVX 1
#endif

#include <algorithm>
#include <cmath>

namespace fixdec {

namespace {
constexpr int kMaxClasses = 64;

bool cpu_has_avx()
{
#if defined(FIXDEC_SPRINGS_AVX)
    static const bool has = __builtin_cpu_supports("avx");
    return has;
#else
    return false;
#endif
}
}  // namespace

void XpbdSprings::use_avx(bool on) { m_avx = on && cpu_has_avx(); }

XpbdSprings::XpbdSprings(std::string_view name, const std::vector<Spring>& springs,
                         const std::vector<double>& stiffness, int iterations)
    : m_name(name), m_iterations(iterations)
{
    std::uint32_t particles = 0;
    for (const auto& s : springs) particles = std::max({particles, s.a + 1, s.b + 1});
    // used[p]: classes that already hold a spring at particle p.
    std::vector<std::uint64_t> used(particles, 0);
    std::vector<std::vector<std::uint32_t>> cls(kMaxClasses);
    for (std::uint32_t s = 0; s < springs.size(); ++s) {
        // A spring with zero stiffness exerts nothing (infinite compliance): not swept.
        if (!(stiffness[s] > 0.0)) continue;
        const std::uint64_t taken = used[springs[s].a] | used[springs[s].b];
        int c = 0;
        while (c < kMaxClasses - 1 && (taken >> c) & 1u) ++c;
        cls[static_cast<std::size_t>(c)].push_back(s);
        used[springs[s].a] |= std::uint64_t{1} << c;
        used[springs[s].b] |= std::uint64_t{1} << c;
    }
    for (const auto& c : cls) {
        if (c.empty()) continue;
        m_class_begin.push_back(static_cast<std::uint32_t>(m_sweep.size()));
        for (std::uint32_t s : c) {
            m_order.push_back(s);
            m_sweep.push_back({springs[s].a, springs[s].b, springs[s].rest, 1.0 / stiffness[s]});
        }
    }
    m_class_begin.push_back(static_cast<std::uint32_t>(m_sweep.size()));
    m_lambda.resize(m_sweep.size());
    m_avx = cpu_has_avx();
}

namespace {

// One projection, scalar. wa, wb: inverse masses; alpha: compliance / h^2.
inline void project(double* xa, double* xb, double wa, double wb, double rest, double alpha, double& lambda)
{
    const double wsum = wa + wb;
    const double dx = xb[0] - xa[0], dy = xb[1] - xa[1], dz = xb[2] - xa[2];
    const double len = std::sqrt(dx * dx + dy * dy + dz * dz);
    // Coincident endpoints give no direction, and a spring between two driven particles cannot
    // move: both are skipped for this pass (deliberately: any direction would be arbitrary, and
    // no NaN may leave here).
    if (!(len > 1e-300) || wsum == 0.0) return;
    const double dl = (-(len - rest) - alpha * lambda) / (wsum + alpha);
    lambda += dl;
    const double f = dl / len;
    const double cx = f * dx, cy = f * dy, cz = f * dz;
    xa[0] -= wa * cx;
    xa[1] -= wa * cy;
    xa[2] -= wa * cz;
    xb[0] += wb * cx;
    xb[1] += wb * cy;
    xb[2] += wb * cz;
}

#if defined(__SSE2__)
inline __m128d gather(const double* p0, const double* p1) { return _mm_loadh_pd(_mm_load_sd(p0), p1); }

inline void scatter(double* p0, double* p1, __m128d v)
{
    _mm_store_sd(p0, v);
    _mm_storeh_pd(p1, v);
}
#endif

#if defined(FIXDEC_SPRINGS_AVX)
// Four springs of one class at a time in AVX lanes, each lane computing exactly what the SSE2
// lanes and the scalar projection compute (the same operations in the same order; AVX without
// FMA, so nothing can be fused). Returns where it stopped (fewer than four springs left).
// Compiled for AVX whatever the build's baseline and called only when the processor has it.
__attribute__((target("avx"))) inline __m256d gather4(double* const* p, int k)
{
    return _mm256_insertf128_pd(_mm256_castpd128_pd256(gather(p[0] + k, p[1] + k)), gather(p[2] + k, p[3] + k), 1);
}

__attribute__((target("avx"))) inline void scatter4(double* const* p, int k, __m256d v)
{
    scatter(p[0] + k, p[1] + k, _mm256_castpd256_pd128(v));
    scatter(p[2] + k, p[3] + k, _mm256_extractf128_pd(v, 1));
}

template <class Projection>
__attribute__((target("avx"))) std::size_t project_fours_avx(double* x, const double* w, const Projection* sweep,
                                                             double* lambda_of, std::size_t s, std::size_t end,
                                                             double inv_h2)
{
    const __m256d tiny = _mm256_set1_pd(1e-300), zero = _mm256_setzero_pd(), one = _mm256_set1_pd(1.0);
    const __m256d vinv_h2 = _mm256_set1_pd(inv_h2);
    for (; s + 3 < end; s += 4) {
        const Projection* p = sweep + s;
        double* xa[4];
        double* xb[4];
        for (int l = 0; l < 4; ++l) {
            xa[l] = x + 3 * static_cast<std::size_t>(p[l].a);
            xb[l] = x + 3 * static_cast<std::size_t>(p[l].b);
        }
        const __m256d wa = _mm256_set_pd(w[p[3].a], w[p[2].a], w[p[1].a], w[p[0].a]);
        const __m256d wb = _mm256_set_pd(w[p[3].b], w[p[2].b], w[p[1].b], w[p[0].b]);
        const __m256d wsum = _mm256_add_pd(wa, wb);
        const __m256d ga[3] = {gather4(xa, 0), gather4(xa, 1), gather4(xa, 2)};
        const __m256d gb[3] = {gather4(xb, 0), gather4(xb, 1), gather4(xb, 2)};
        const __m256d dx = _mm256_sub_pd(gb[0], ga[0]);
        const __m256d dy = _mm256_sub_pd(gb[1], ga[1]);
        const __m256d dz = _mm256_sub_pd(gb[2], ga[2]);
        const __m256d len = _mm256_sqrt_pd(
            _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dy, dy)), _mm256_mul_pd(dz, dz)));
        const __m256d rest = _mm256_set_pd(p[3].rest, p[2].rest, p[1].rest, p[0].rest);
        const __m256d alpha =
            _mm256_mul_pd(_mm256_set_pd(p[3].compliance, p[2].compliance, p[1].compliance, p[0].compliance), vinv_h2);
        const __m256d den = _mm256_add_pd(wsum, alpha);
        const __m256d ok = _mm256_and_pd(_mm256_cmp_pd(len, tiny, _CMP_GT_OQ), _mm256_cmp_pd(wsum, zero, _CMP_NEQ_UQ));
        const __m256d safe_len = _mm256_blendv_pd(one, len, ok);
        const __m256d safe_den = _mm256_blendv_pd(one, den, ok);
        __m256d lambda = _mm256_loadu_pd(lambda_of + s);
        const __m256d dl = _mm256_and_pd(ok, _mm256_div_pd(_mm256_sub_pd(_mm256_sub_pd(zero, _mm256_sub_pd(len, rest)),
                                                                         _mm256_mul_pd(alpha, lambda)),
                                                           safe_den));
        lambda = _mm256_add_pd(lambda, dl);
        _mm256_storeu_pd(lambda_of + s, lambda);
        const __m256d f = _mm256_div_pd(dl, safe_len);
        const __m256d nwb = _mm256_sub_pd(zero, wb);
        const __m256d c[3] = {_mm256_mul_pd(f, dx), _mm256_mul_pd(f, dy), _mm256_mul_pd(f, dz)};
        // The eight endpoints are distinct (one class), so the gathered coordinates are the
        // current ones: x - w c is computed in the lanes and only stored.
        for (int k = 0; k < 3; ++k) {
            scatter4(xa, k, _mm256_sub_pd(ga[k], _mm256_mul_pd(wa, c[k])));
            scatter4(xb, k, _mm256_sub_pd(gb[k], _mm256_mul_pd(nwb, c[k])));
        }
    }
    return s;
}
#endif

}  // namespace

void XpbdSprings::positions(StepContext& ctx)
{
    double* x = ctx.cloth.x.data();
    const double* w = ctx.cloth.inv_mass.data();
    const double inv_h2 = 1.0 / (ctx.h * ctx.h);
    std::fill(m_lambda.begin(), m_lambda.end(), 0.0);
#if defined(__SSE2__)
    const __m128d tiny = _mm_set1_pd(1e-300), zero = _mm_setzero_pd(), one = _mm_set1_pd(1.0);
    const __m128d vinv_h2 = _mm_set1_pd(inv_h2);
#endif
    for (int it = 0; it < m_iterations; ++it)
        for (std::size_t c = 0; c + 1 < m_class_begin.size(); ++c) {
            std::size_t s = m_class_begin[c];
            const std::size_t end = m_class_begin[c + 1];
#if defined(__SSE2__)
            // The 64th class may hold springs that share particles: projected one at a time.
            const bool independent = c < 63;
#if defined(FIXDEC_SPRINGS_AVX)
            if (independent && m_avx) s = project_fours_avx(x, w, m_sweep.data(), m_lambda.data(), s, end, inv_h2);
#endif
            for (; independent && s + 1 < end; s += 2) {
                const Projection& p = m_sweep[s];
                const Projection& q = m_sweep[s + 1];
                double* xa0 = x + 3 * static_cast<std::size_t>(p.a);
                double* xb0 = x + 3 * static_cast<std::size_t>(p.b);
                double* xa1 = x + 3 * static_cast<std::size_t>(q.a);
                double* xb1 = x + 3 * static_cast<std::size_t>(q.b);
                const __m128d wa = _mm_set_pd(w[q.a], w[p.a]), wb = _mm_set_pd(w[q.b], w[p.b]);
                const __m128d wsum = _mm_add_pd(wa, wb);
                const __m128d ga[3] = {gather(xa0, xa1), gather(xa0 + 1, xa1 + 1), gather(xa0 + 2, xa1 + 2)};
                const __m128d gb[3] = {gather(xb0, xb1), gather(xb0 + 1, xb1 + 1), gather(xb0 + 2, xb1 + 2)};
                const __m128d dx = _mm_sub_pd(gb[0], ga[0]);
                const __m128d dy = _mm_sub_pd(gb[1], ga[1]);
                const __m128d dz = _mm_sub_pd(gb[2], ga[2]);
                const __m128d len =
                    _mm_sqrt_pd(_mm_add_pd(_mm_add_pd(_mm_mul_pd(dx, dx), _mm_mul_pd(dy, dy)), _mm_mul_pd(dz, dz)));
                const __m128d alpha = _mm_mul_pd(_mm_set_pd(q.compliance, p.compliance), vinv_h2);
                const __m128d den = _mm_add_pd(wsum, alpha);
                // Lanes the scalar projection would skip (see project) get zero corrections;
                // their divisors are replaced by one so no lane divides by zero (den > 0 where
                // wsum > 0: the compliance is not negative).
                const __m128d ok = _mm_and_pd(_mm_cmpgt_pd(len, tiny), _mm_cmpneq_pd(wsum, zero));
                const __m128d safe_len = _mm_or_pd(_mm_and_pd(ok, len), _mm_andnot_pd(ok, one));
                const __m128d safe_den = _mm_or_pd(_mm_and_pd(ok, den), _mm_andnot_pd(ok, one));
                __m128d lambda = _mm_loadu_pd(&m_lambda[s]);
                const __m128d rest = _mm_set_pd(q.rest, p.rest);
                const __m128d dl = _mm_and_pd(
                    ok, _mm_div_pd(_mm_sub_pd(_mm_sub_pd(zero, _mm_sub_pd(len, rest)), _mm_mul_pd(alpha, lambda)),
                                   safe_den));
                lambda = _mm_add_pd(lambda, dl);
                _mm_storeu_pd(&m_lambda[s], lambda);
                const __m128d f = _mm_div_pd(dl, safe_len);
                const __m128d c[3] = {_mm_mul_pd(f, dx), _mm_mul_pd(f, dy), _mm_mul_pd(f, dz)};
                const __m128d nwb = _mm_sub_pd(zero, wb);
                // The four endpoints are distinct (one class): the gathered coordinates are the
                // current ones, so x - w c is computed in the lanes and only stored.
                for (int k = 0; k < 3; ++k) {
                    scatter(xa0 + k, xa1 + k, _mm_sub_pd(ga[k], _mm_mul_pd(wa, c[k])));
                    scatter(xb0 + k, xb1 + k, _mm_sub_pd(gb[k], _mm_mul_pd(nwb, c[k])));
                }
            }
#endif
            for (; s < end; ++s) {
                const Projection& p = m_sweep[s];
                project(x + 3 * static_cast<std::size_t>(p.a), x + 3 * static_cast<std::size_t>(p.b), w[p.a], w[p.b],
                        p.rest, p.compliance * inv_h2, m_lambda[s]);
            }
        }
}

}  // namespace fixdec
