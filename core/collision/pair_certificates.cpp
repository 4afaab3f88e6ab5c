#include "core/collision/pair_certificates.hpp"

#include <algorithm>

namespace fixdec {

PairCertificates::PairCertificates(std::uint32_t particles)
{
    m_travel.assign(particles, 0.0);
    m_step_plain.assign(particles, 0.0);
    m_step_relative.assign(particles, 0.0);
    m_prev0.resize(3, particles);
    m_prev1.resize(3, particles);
    for (auto* v : {&m_vf, &m_ee, &m_scratch}) v->reserve(32 * static_cast<std::size_t>(particles));
    m_vf_keys.reserve(16 * static_cast<std::size_t>(particles));
    m_ee_keys.reserve(32 * static_cast<std::size_t>(particles));
}

namespace {
// Room for n: growing by doubling, as push_back would (assign alone would allocate exactly n, and
// again at every larger list).
template <class T>
void make_room(std::vector<T>& v, std::size_t n)
{
    if (n > v.capacity()) v.reserve(std::max(n, 2 * v.capacity()));
}

template <class Pair>
bool strictly_ascending(const std::vector<Pair>& v)
{
    return std::adjacent_find(v.begin(), v.end(), [](const Pair& a, const Pair& b) { return !(a < b); }) == v.end();
}
}  // namespace

// The slots of the pairs of `now` found in `keys` (both ascending: one merge pass), new ones for
// the rest. A slot moves only to the same pair, so a list out of order would only lose
// certificates; it starts them all over, as documented. `keys` was the `now` of the previous
// carry (or a start-over's list), whose order that pass checked (keys_sorted).
template <class Pair>
void PairCertificates::carry_over(std::vector<Pair>& keys, bool& keys_sorted, std::vector<Slot>& slots,
                                  const std::vector<Pair>& now, std::vector<Slot>& scratch)
{
    make_room(scratch, now.size());
    make_room(slots, now.size());
    make_room(keys, now.size());
    scratch.resize(now.size());
    bool sorted = keys_sorted;
    std::size_t j = 0;
    for (std::size_t i = 0; i < now.size() && sorted; ++i) {
        if (i > 0 && !(now[i - 1] < now[i])) sorted = false;
        while (j < keys.size() && keys[j] < now[i]) ++j;
        scratch[i] = j < keys.size() && keys[j] == now[i] ? slots[j] : Slot{};
    }
    if (!sorted) std::fill(scratch.begin(), scratch.end(), Slot{});
    slots.swap(scratch);
    keys.assign(now.begin(), now.end());
    keys_sorted = sorted || strictly_ascending(keys);
}

void PairCertificates::update(const PrimitiveBroadphase& broadphase, const Positions& x0, const Positions& x1)
{
    const auto n = static_cast<std::uint32_t>(m_travel.size());
    if (m_updates >= 4096 || x0.cols() != n || x1.cols() != n) {  // start over
        m_seen_rebuilds = broadphase.list_version();
        m_updates = 0;
        std::fill(m_travel.begin(), m_travel.end(), 0.0);
        make_room(m_vf_keys, broadphase.cached_vertex_faces().size());
        make_room(m_ee_keys, broadphase.cached_edge_edges().size());
        make_room(m_vf, broadphase.cached_vertex_faces().size());
        make_room(m_ee, broadphase.cached_edge_edges().size());
        m_vf_keys.assign(broadphase.cached_vertex_faces().begin(), broadphase.cached_vertex_faces().end());
        m_ee_keys.assign(broadphase.cached_edge_edges().begin(), broadphase.cached_edge_edges().end());
        m_vf.assign(m_vf_keys.size(), Slot{});
        m_ee.assign(m_ee_keys.size(), Slot{});
        m_vf_keys_sorted = strictly_ascending(m_vf_keys);
        m_ee_keys_sorted = strictly_ascending(m_ee_keys);
    } else {
        if (broadphase.list_version() != m_seen_rebuilds) {  // a new kept list: carry the certificates over
            m_seen_rebuilds = broadphase.list_version();
            carry_over(m_vf_keys, m_vf_keys_sorted, m_vf, broadphase.cached_vertex_faces(), m_scratch);
            carry_over(m_ee_keys, m_ee_keys_sorted, m_ee, broadphase.cached_edge_edges(), m_scratch);
        }
        ++m_updates;
        // Each end's mean motion (the header: any vector is sound; a NaN or Inf one is not used).
        Vec3 c0 = Vec3::Zero(), c1 = Vec3::Zero();
        for (std::uint32_t p = 0; p < n; ++p) {
            c0 += x0.col(p) - m_prev0.col(p);
            c1 += x1.col(p) - m_prev1.col(p);
        }
        c0 /= static_cast<double>(std::max<std::uint32_t>(n, 1));
        c1 /= static_cast<double>(std::max<std::uint32_t>(n, 1));
        const bool common = c0.allFinite() && c1.allFinite();
        // Upper bounds, both ways. Plain: the norm's relative error is a few units in the last
        // place. Relative: a = fl(x - prev) is within u |a| of the exact motion per coordinate and
        // b = fl(a - c) within u |b| of a - c, so |motion - c| <= |b| (1 + 1.0001 u) + 1.0001 u |a|
        // in norm; with the norms' own rounding, |b| (1 + 1e-13) + 1e-15 |a|. A NaN makes a
        // travel NaN, which no certificate passes, until the next start-over.
        double plain = 0.0, relative = 0.0;
        for (std::uint32_t p = 0; p < n; ++p) {
            const Vec3 a0 = x0.col(p) - m_prev0.col(p), a1 = x1.col(p) - m_prev1.col(p);
            const double n0 = a0.norm(), n1 = a1.norm();
            const double d = std::max(n0, n1);
            m_step_plain[p] = d != 0.0 ? d * (1.0 + 1e-13) + 1e-300 : 0.0;
            plain += m_step_plain[p];
            if (common) {
                const double r0 = (a0 - c0).norm() * (1.0 + 1e-13) + 1e-15 * n0;
                const double r1 = (a1 - c1).norm() * (1.0 + 1e-13) + 1e-15 * n1;
                const double r = std::max(r0, r1);
                m_step_relative[p] = r != 0.0 ? r + 1e-300 : 0.0;
                relative += m_step_relative[p];
            }
        }
        const std::vector<double>& step = common && relative < plain ? m_step_relative : m_step_plain;
        for (std::uint32_t p = 0; p < n; ++p) m_travel[p] += step[p];
    }
    if (x0.cols() == n && x1.cols() == n) {
        m_prev0 = x0;
        m_prev1 = x1;
    }
}

}  // namespace fixdec
