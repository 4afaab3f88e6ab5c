#include "app/frame_columns.hpp"

#include "core/effects/self_collision.hpp"

#include <cmath>
#include <memory>

namespace fixdec::app {

namespace {
// The cloth's centre of mass (mass-weighted; the plain mean when no particle has mass), computed
// once per frame: com_x computes it, com_y and com_z read the same frame's value. Allocates
// nothing after the cache is made.
struct CentreOfMass {
    const Cloth* cloth = nullptr;
    int frame = -1;
    double c[3] = {0.0, 0.0, 0.0};
    bool finite = true;

    const CentreOfMass& at(int f)
    {
        if (f == frame) return *this;
        frame = f;
        double m_sum = 0.0, w[3] = {0.0, 0.0, 0.0}, u[3] = {0.0, 0.0, 0.0};
        const std::uint32_t n = cloth->size();
        for (std::uint32_t p = 0; p < n; ++p) {
            const double m = cloth->mass[p];
            for (int a = 0; a < 3; ++a) {
                w[a] += m * cloth->x(a, p);
                u[a] += cloth->x(a, p);
            }
            m_sum += m;
        }
        finite = n > 0;
        for (int a = 0; a < 3; ++a) {
            c[a] = m_sum > 0.0 ? w[a] / m_sum : (n > 0 ? u[a] / n : 0.0);
            finite = finite && std::isfinite(c[a]);
        }
        return *this;
    }
};
}  // namespace

std::vector<FrameColumn> frame_columns(const Engine& engine, const std::vector<std::string>& oracle_names,
                                       const MeasuredSet& measured, bool detections_measured)
{
    std::vector<FrameColumn> c;
    c.push_back({"frame", [](const FrameRow& r) { return Cell::count(static_cast<std::uint64_t>(r.frame->frame)); }});
    c.push_back({"time", [](const FrameRow& r) { return Cell::real9(r.frame->time); }});
    c.push_back({"step_ms", [](const FrameRow& r) { return Cell::ms(r.frame->step_ms); }});
    c.push_back({"integrate_ms", [](const FrameRow& r) { return Cell::ms(r.frame->integrate_ms); }});
    const auto& timings = engine.timings();
    for (std::size_t k = 0; k < timings.size(); ++k)
        c.push_back({timings[k].name + "_ms", [k](const FrameRow& r) { return Cell::ms((*r.timings)[k].frame_ms); }});
    c.push_back({"max_strain", [](const FrameRow& r) { return Cell::real9(r.frame->max_strain); }});
    // A non-finite state has no centre of mass or energy: the cells are empty, never "nan".
    auto com = std::make_shared<CentreOfMass>();
    com->cloth = &engine.cloth();
    for (int axis = 0; axis < 3; ++axis)
        c.push_back({std::string("com_") + "xyz"[axis], [com, axis](const FrameRow& r) {
                         const CentreOfMass& m = com->at(r.frame->frame);
                         return m.finite ? Cell::real9(m.c[axis]) : Cell::none();
                     }});
    c.push_back({"kinetic_energy", [](const FrameRow& r) {
                     const double e = r.frame->kinetic_energy;
                     return std::isfinite(e) ? Cell::real9(e) : Cell::none();
                 }});
    for (std::size_t k = 0; k < timings.size(); ++k)
        if (timings[k].passes >= 0)
            c.push_back({timings[k].name + "_passes", [k](const FrameRow& r) {
                             const int p = (*r.timings)[k].passes;
                             return p >= 0 ? Cell::count(static_cast<std::uint64_t>(p)) : Cell::none();
                         }});
    // Calls of the frame that stopped at their pass cap without a clean pass (the limit is not
    // proven for them); 0 in a frame where every call proved it.
    for (std::size_t k = 0; k < timings.size(); ++k)
        if (timings[k].capped >= 0)
            c.push_back({timings[k].name + "_capped", [k](const FrameRow& r) {
                             const int n = (*r.timings)[k].capped;
                             return n >= 0 ? Cell::count(static_cast<std::uint64_t>(n)) : Cell::none();
                         }});
    if (engine.limits_strain_after_ccd()) {
        c.push_back({"strain_ccd_rounds", [](const FrameRow& r) {
                         return Cell::count(static_cast<std::uint64_t>(r.frame->strain_ccd_rounds));
                     }});
        c.push_back({"strain_limit_unmet", [](const FrameRow& r) {
                         return Cell::count(static_cast<std::uint64_t>(r.frame->strain_limit_unmet));
                     }});
    }
    if (engine.self_collision()) {
        using S = SelfCollisionStats;
        const auto counter = [&c](const char* name, std::uint64_t (*get)(const S&)) {
            c.push_back({name, [get](const FrameRow& r) { return Cell::count(get(*r.self_collision)); }});
        };
        counter("pairs_brute_force", [](const S& s) { return s.pairs_brute_force; });
        counter("pairs_candidate", [](const S& s) { return static_cast<std::uint64_t>(s.broadphase.candidates); });
        counter("pairs_contact", [](const S& s) { return s.contacts; });
        counter("clusters", [](const S& s) { return static_cast<std::uint64_t>(s.broadphase.clusters); });
        counter("border_clusters", [](const S& s) { return static_cast<std::uint64_t>(s.broadphase.border_clusters); });
        counter("noise_points", [](const S& s) { return static_cast<std::uint64_t>(s.broadphase.noise_points); });
        counter("bound_violations", [](const S& s) { return s.bound_violations; });
        c.push_back({"broadphase_ms", [](const FrameRow& r) { return Cell::ms(r.self_collision->broadphase_ms); }});
        c.push_back({"response_ms", [](const FrameRow& r) { return Cell::ms(r.self_collision->response_ms); }});
        c.push_back({"detect_ms", [](const FrameRow& r) { return Cell::ms(r.self_collision->detect_ms); }});
        const Response resp = engine.self_collision()->response();
        if (resp == Response::proximity)
            counter("proximity_pairs_repelled", [](const S& s) { return s.proximity.pairs; });
        if (intersection_free(resp)) {
            counter("ccd_colliding_pairs", [](const S& s) { return s.ccd.colliding_pairs; });
            counter("impulse_iterations", [](const S& s) { return s.ccd.impulse_iterations; });
            counter("impact_zones", [](const S& s) { return s.ccd.impact_zones; });
            counter("impact_zones_frozen", [](const S& s) { return s.ccd.impact_zones_frozen; });
            counter("impact_zone_max_particles", [](const S& s) { return s.ccd.impact_zone_max_particles; });
        }
    }
    // Every count column is always there; its cells are empty where it was not measured.
    for (const MetricInfo& m : kMetrics) {
        const bool on = measured.has(m.metric);
        c.push_back({std::string(m.name), [on, metric = m.metric](const FrameRow& r) {
                         return on && r.judged ? Cell::count(count_of(*r.verdict, metric)) : Cell::none();
                     }});
    }
    c.push_back({"detections_judged", [detections_measured](const FrameRow& r) {
                     return detections_measured && r.judged ? Cell::count(r.verdict->detections_judged) : Cell::none();
                 }});
    for (std::size_t o = 0; o < oracle_names.size(); ++o)
        c.push_back({"oracle_" + oracle_names[o] + "_ms",
                     [o](const FrameRow& r) { return r.judged ? Cell::ms((*r.oracle_ms)[o]) : Cell::none(); }});
    return c;
}

void write_header(std::FILE* out, const std::vector<FrameColumn>& columns)
{
    for (std::size_t k = 0; k < columns.size(); ++k) std::fprintf(out, "%s%s", k ? "," : "", columns[k].name.c_str());
    std::fputc('\n', out);
}

void write_row(std::FILE* out, const std::vector<FrameColumn>& columns, const FrameRow& row)
{
    for (std::size_t k = 0; k < columns.size(); ++k) {
        if (k) std::fputc(',', out);
        const Cell v = columns[k].cell(row);
        switch (v.format) {
        case Cell::Format::empty: break;
        case Cell::Format::integer: std::fprintf(out, "%llu", static_cast<unsigned long long>(v.integer)); break;
        case Cell::Format::fixed6: std::fprintf(out, "%.6f", v.real); break;
        case Cell::Format::general9: std::fprintf(out, "%.9g", v.real); break;
        }
    }
    std::fputc('\n', out);
}

}  // namespace fixdec::app
