#include "oracle/contact_ground_truth.hpp"

#include "oracle/details/point_grid.hpp"
#include "oracle/details/worker_pool.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <sstream>
#include <string>

namespace fixdec::oracle {

namespace {

void check_thickness(double r)
{
    if (!std::isfinite(r) || r < 0.0) throw InputError("thickness must be finite and >= 0, got " + std::to_string(r));
}

// Vertices sharing a triangle, as sorted adjacency lists (compressed rows).
class MeshNeighbours {
public:
    MeshNeighbours(std::size_t n, const std::vector<Triangle>& F) : m_begin(n + 1, 0)
    {
        std::vector<std::pair<std::uint32_t, std::uint32_t>> links;
        links.reserve(F.size() * 6);
        for (const Triangle& t : F)
            for (int a = 0; a < 3; ++a)
                for (int b = 0; b < 3; ++b)
                    if (t[a] != t[b]) links.emplace_back(t[a], t[b]);
        std::sort(links.begin(), links.end());
        links.erase(std::unique(links.begin(), links.end()), links.end());
        for (const auto& l : links) ++m_begin[l.first + 1];
        for (std::size_t i = 0; i < n; ++i) m_begin[i + 1] += m_begin[i];
        m_list.reserve(links.size());
        for (const auto& l : links) m_list.push_back(l.second);
    }
    bool linked(std::uint32_t a, std::uint32_t b) const
    {
        return std::binary_search(m_list.begin() + m_begin[a], m_list.begin() + m_begin[a + 1], b);
    }

private:
    std::vector<std::size_t> m_begin;
    std::vector<std::uint32_t> m_list;
};

// The engine's neighbour rule for one frame. A mesh's adjacency is built once and kept while the
// triangles stay the same (the oracle judges every detection of every substep on one mesh).
class NeighbourRule {
public:
    void prepare(const FrameInput& in)
    {
        const auto n = static_cast<std::size_t>(in.x->cols());
        m_grid = in.grid;
        m_rings = in.neighbour_rings;
        if (in.grid.nx > 0) {
            if (in.grid.ny <= 0 || static_cast<std::size_t>(in.grid.size()) != n)
                throw InputError("contacts: grid " + std::to_string(in.grid.nx) + " x " + std::to_string(in.grid.ny) +
                                 " does not match the " + std::to_string(n) + " particles");
            m_mesh_active = false;
            return;
        }
        if (!in.triangles) throw InputError("contacts: a mesh frame (grid.nx == 0) needs its triangles");
        m_mesh_active = true;
        if (m_mesh && m_mesh_particles == n && m_mesh_triangles == *in.triangles) return;
        for (const Triangle& t : *in.triangles)
            for (std::uint32_t i : t)
                if (i >= n) throw InputError("contacts: a triangle indexes past the particles");
        m_mesh = std::make_unique<MeshNeighbours>(n, *in.triangles);
        m_mesh_particles = n;
        m_mesh_triangles = *in.triangles;
    }
    bool neighbours(std::uint32_t a, std::uint32_t b) const
    {
        if (a == b) return true;
        return m_mesh_active ? m_mesh->linked(a, b) : m_grid.are_neighbours(a, b, m_rings);
    }

private:
    GridTopology m_grid;
    int m_rings = 2;
    bool m_mesh_active = false;
    std::unique_ptr<MeshNeighbours> m_mesh;
    std::size_t m_mesh_particles = 0;
    std::vector<Triangle> m_mesh_triangles;
};

// Chunk size of the parallel loops over candidate pairs.
constexpr std::size_t kCandidateGrain = 8192;

// Buffers reused from one call to the next by the oracle (it runs on every detection), and the
// threads its work is spread over.
struct ContactWorkspace {
    explicit ContactWorkspace(int threads = 1) : pool(threads) {}
    WorkerPool pool;
    PointGrid grid;
    std::vector<ParticlePair> sort_tmp;
    NeighbourRule rule;
    std::vector<ParticlePair> truth;
    std::vector<ParticlePair> engine;  // canonical (i < j) and sorted, copies kept
    std::vector<ParticlePair> unique_engine;
    std::vector<ParticlePair> missed;
    std::vector<ParticlePair> extra;
};

// The ground-truth pairs of `in` into `out` (cleared first), sorted ascending.
void contacts_with(const FrameInput& in, const NeighbourRule& rule, ContactWorkspace& work,
                   std::vector<ParticlePair>& out)
{
    out.clear();
    if (in.thickness == 0.0) return;
    work.grid.closer_pairs(
        *in.x, in.thickness, work.pool, [&rule](std::uint32_t i, std::uint32_t j) { return !rule.neighbours(i, j); },
        out);
}

void check_input(const FrameInput& in)
{
    if (!in.x) throw InputError("contacts: the frame has no positions");
    check_thickness(in.thickness);
    if (!in.x->allFinite()) throw InputError("contacts: the positions contain a NaN or infinite coordinate");
}

std::string format_distance(double d)
{
    std::ostringstream s;
    s.precision(17);
    s << d;
    return s.str();
}

Discrepancy& new_record(const FrameInput& in, DiscrepancyKind kind, const ParticlePair& p, FrameVerdict& verdict)
{
    Discrepancy& d = verdict.discrepancies.emplace_back();
    d.frame = in.frame;
    d.substep = in.substep;
    d.kind = kind;
    d.oracle = "contacts";
    d.ids = {p.i, p.j};
    return d;
}

// Compares the engine's pairs (as returned: any order, either orientation, copies) with the
// ground truth `work.truth`: missed, extra and duplicate contacts, counted and recorded.
void compare_with_engine(const FrameInput& in, ContactWorkspace& work, FrameVerdict& verdict)
{
    const Positions& x = *in.x;
    const auto n = static_cast<std::uint32_t>(x.cols());
    // Named only in records (the string is built only for one).
    const auto where = [&] {
        return in.substep < 0 ? std::string("the end-of-frame detection")
                              : "the detection of substep " + std::to_string(in.substep);
    };
    std::vector<ParticlePair>& engine = work.engine;
    const std::vector<ParticlePair>& given = *in.engine_contacts;
    engine.resize(given.size());
    work.pool.for_chunks(given.size(), kCandidateGrain, [&](std::size_t begin, std::size_t end) {
        for (std::size_t k = begin; k < end; ++k) engine[k] = make_pair_canonical(given[k].i, given[k].j);
    });
    parallel_sort(work.pool, engine, work.sort_tmp);

    // Every copy beyond the first of a pair ((i, j) and (j, i) are one pair) is a duplicate. The
    // copies are neighbours once sorted; without any, the list is used as it is.
    const bool has_copies = std::adjacent_find(engine.begin(), engine.end()) != engine.end();
    if (has_copies) {
        work.unique_engine.clear();
        for (std::size_t k = 0; k < engine.size();) {
            std::size_t end = k + 1;
            while (end < engine.size() && engine[end] == engine[k]) ++end;
            work.unique_engine.push_back(engine[k]);
            const std::size_t copies = end - k;
            for (std::size_t c = 1; c < copies; ++c) {
                Discrepancy& d = new_record(in, DiscrepancyKind::duplicate_contact, engine[k], verdict);
                d.detail = "pair returned " + std::to_string(copies) + " times by " + where();
                ++verdict.duplicate_contacts;
            }
            k = end;
        }
    }
    const std::vector<ParticlePair>& unique = has_copies ? work.unique_engine : engine;

    const std::vector<ParticlePair>& truth = work.truth;
    work.missed.clear();
    work.extra.clear();
    // The two differences at once.
    work.pool.for_tasks(2, [&](std::size_t which) {
        if (which == 0)
            std::set_difference(truth.begin(), truth.end(), unique.begin(), unique.end(),
                                std::back_inserter(work.missed));
        else
            std::set_difference(unique.begin(), unique.end(), truth.begin(), truth.end(),
                                std::back_inserter(work.extra));
    });
    verdict.missed_contacts += work.missed.size();
    verdict.extra_contacts += work.extra.size();
    for (const ParticlePair& p : work.missed) {
        Discrepancy& d = new_record(in, DiscrepancyKind::missed_contact, p, verdict);
        d.coordinates = {x.col(p.i), x.col(p.j)};
        d.distance = (x.col(p.i) - x.col(p.j)).norm();
        d.detail = "ground-truth contact (distance < thickness) absent from " + where();
    }
    for (const ParticlePair& p : work.extra) {
        Discrepancy& d = new_record(in, DiscrepancyKind::extra_contact, p, verdict);
        if (p.i >= n || p.j >= n || p.i == p.j) {
            d.detail = "invalid pair (index out of range or a particle with itself)";
        } else {
            d.coordinates = {x.col(p.i), x.col(p.j)};
            d.distance = (x.col(p.i) - x.col(p.j)).norm();
            d.detail = work.rule.neighbours(p.i, p.j) ? "engine pair is a topological neighbour pair, never a contact"
                                                      : "engine pair is not closer than the thickness (distance " +
                                                            format_distance(d.distance) + ")";
        }
    }
}

class ContactsOracle final : public Oracle {
public:
    explicit ContactsOracle(const OracleOptions& options) : m_work(options.threads) {}
    std::string_view name() const override { return "contacts"; }
    std::vector<Metric> measures() const override
    {
        return {Metric::contacts, Metric::missed_contacts, Metric::extra_contacts, Metric::duplicate_contacts};
    }
    void check(const FrameInput& in, FrameVerdict& verdict) override
    {
        m_work.pool.execute([&] { check_in_pool(in, verdict); });
    }
    bool judges_detections() const override { return true; }
    void check_detection(const FrameInput& in, FrameVerdict& verdict) override
    {
        m_work.pool.execute([&] { check_detection_in_pool(in, verdict); });
    }

private:
    void check_in_pool(const FrameInput& in, FrameVerdict& verdict)
    {
        check_input(in);
        m_work.rule.prepare(in);
        contacts_with(in, m_work.rule, m_work, m_work.truth);
        verdict.contacts += m_work.truth.size();
        if (!in.engine_contacts) return;
        ++verdict.detections_judged;
        compare_with_engine(in, m_work, verdict);
    }
    void check_detection_in_pool(const FrameInput& in, FrameVerdict& verdict)
    {
        check_input(in);
        if (!in.engine_contacts) throw InputError("contacts: a detection to judge needs the engine's pairs");
        m_work.rule.prepare(in);
        contacts_with(in, m_work.rule, m_work, m_work.truth);
        ++verdict.detections_judged;
        compare_with_engine(in, m_work, verdict);
    }

    ContactWorkspace m_work;
};

}  // namespace

std::vector<ParticlePair> ground_truth_contacts(const FrameInput& in)
{
    check_input(in);
    ContactWorkspace work;
    work.rule.prepare(in);
    std::vector<ParticlePair> out;
    contacts_with(in, work.rule, work, out);
    return out;
}

std::unique_ptr<Oracle> make_contacts_oracle(const OracleOptions& options)
{
    return std::make_unique<ContactsOracle>(options);
}

}  // namespace fixdec::oracle
