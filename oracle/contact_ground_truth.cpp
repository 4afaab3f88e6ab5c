#include "oracle/contact_ground_truth.hpp"

#include "oracle/aabb_grid.hpp"
#include "oracle/exact_closer_than.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <sstream>
#include <string>

namespace fixdec::oracle {

namespace {

void check_thickness(double r)
{
    if (!std::isfinite(r) || r < 0.0)
        throw InputError("thickness must be finite and >= 0, got " + std::to_string(r));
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

class NeighbourRule {
public:
    explicit NeighbourRule(const FrameInput& in) : m_in(in)
    {
        const auto n = static_cast<std::size_t>(in.x->cols());
        if (in.grid.nx > 0) {
            if (in.grid.ny <= 0 || static_cast<std::size_t>(in.grid.size()) != n)
                throw InputError("contacts: grid " + std::to_string(in.grid.nx) + " x " + std::to_string(in.grid.ny) +
                                 " does not match the " + std::to_string(n) + " particles");
        } else {
            if (!in.triangles) throw InputError("contacts: a mesh frame (grid.nx == 0) needs its triangles");
            for (const Triangle& t : *in.triangles)
                for (std::uint32_t i : t)
                    if (i >= n) throw InputError("contacts: a triangle indexes past the particles");
            m_mesh = std::make_unique<MeshNeighbours>(n, *in.triangles);
        }
    }
    bool neighbours(std::uint32_t a, std::uint32_t b) const
    {
        if (a == b) return true;
        return m_mesh ? m_mesh->linked(a, b) : m_in.grid.are_neighbours(a, b, m_in.neighbour_rings);
    }

private:
    const FrameInput& m_in;
    std::unique_ptr<MeshNeighbours> m_mesh;
};

// Buffers reused from one frame to the next by the oracle.
struct ContactWorkspace {
    std::vector<Aabb> boxes;
    std::vector<IndexPair> candidates;
    OverlapFinder finder;
};

std::vector<ParticlePair> contacts_with(const FrameInput& in, const NeighbourRule& rule, ContactWorkspace& work)
{
    const Positions& x = *in.x;
    const double r = in.thickness;
    std::vector<ParticlePair> out;
    if (r == 0.0) return out;
    std::vector<Aabb>& boxes = work.boxes;
    boxes.resize(static_cast<std::size_t>(x.cols()));
    for (Eigen::Index i = 0; i < x.cols(); ++i) boxes[static_cast<std::size_t>(i)] = inflated(aabb_of(x.col(i)), 0.5 * r);
    work.finder.self_pairs(boxes, work.candidates);
    for (const auto& [i, j] : work.candidates) {
        if (rule.neighbours(i, j)) continue;
        if (point_point_closer(x.col(i), x.col(j), r)) out.push_back(make_pair_canonical(i, j));
    }
    std::sort(out.begin(), out.end());
    return out;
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

class ContactsOracle final : public Oracle {
public:
    std::string_view name() const override { return "contacts"; }
    std::vector<Metric> measures() const override { return {Metric::contacts, Metric::missed_contacts, Metric::extra_contacts, Metric::duplicate_contacts}; }
    void check(const FrameInput& in, FrameVerdict& verdict) override
    {
        check_input(in);
        const NeighbourRule rule(in);
        const std::vector<ParticlePair> truth = contacts_with(in, rule, m_work);
        verdict.contacts += truth.size();
        if (!in.engine_contacts) return;

        std::vector<ParticlePair> engine = *in.engine_contacts;
        for (ParticlePair& p : engine) p = make_pair_canonical(p.i, p.j);
        std::sort(engine.begin(), engine.end());
        engine.erase(std::unique(engine.begin(), engine.end()), engine.end());

        const Positions& x = *in.x;
        const auto n = static_cast<std::uint32_t>(x.cols());
        std::vector<ParticlePair> missed, extra;
        std::set_difference(truth.begin(), truth.end(), engine.begin(), engine.end(), std::back_inserter(missed));
        std::set_difference(engine.begin(), engine.end(), truth.begin(), truth.end(), std::back_inserter(extra));
        verdict.missed_contacts += missed.size();
        for (const ParticlePair& p : missed) {
            Discrepancy d;
            d.frame = in.frame;
            d.kind = DiscrepancyKind::missed_contact;
            d.oracle = "contacts";
            d.ids = {p.i, p.j};
            d.coordinates = {x.col(p.i), x.col(p.j)};
            d.distance = (x.col(p.i) - x.col(p.j)).norm();
            d.detail = "ground-truth contact (distance < thickness) absent from the engine's pairs";
            verdict.discrepancies.push_back(std::move(d));
        }
        for (const ParticlePair& p : extra) {
            Discrepancy d;
            d.frame = in.frame;
            d.kind = DiscrepancyKind::extra_contact;
            d.oracle = "contacts";
            d.ids = {p.i, p.j};
            if (p.i >= n || p.j >= n || p.i == p.j) {
                d.detail = "invalid pair (index out of range or a particle with itself)";
            } else {
                d.coordinates = {x.col(p.i), x.col(p.j)};
                d.distance = (x.col(p.i) - x.col(p.j)).norm();
                d.detail = rule.neighbours(p.i, p.j)
                               ? "engine pair is a topological neighbour pair, never a contact"
                               : "engine pair is not closer than the thickness (distance " +
                                     format_distance(d.distance) + ")";
            }
            verdict.discrepancies.push_back(std::move(d));
        }
    }

private:
    ContactWorkspace m_work;
};

} // namespace

std::vector<ParticlePair> ground_truth_contacts(const FrameInput& in)
{
    check_input(in);
    const NeighbourRule rule(in);
    ContactWorkspace work;
    return contacts_with(in, rule, work);
}

std::unique_ptr<Oracle> make_contacts_oracle() { return std::make_unique<ContactsOracle>(); }

} // namespace fixdec::oracle
