// Hand-made measurements for the table and verdict tests: the seed group of the report with
// chosen times and counts, so each verdict's direction can be set and checked.
#pragma once

#include "app/report/measurement.hpp"

#include <string>
#include <vector>

namespace fixdec::test {

// One measurement whose repeats' self-collision times are `ms` (and frame time 10 x that), with
// `contacts` engine contacts over the run.
inline app::report::Measurement synthetic(const std::string& group, const std::string& scene,
                                          const std::string& backend, const std::string& response,
                                          std::vector<double> ms, std::uint64_t penetrations = 0,
                                          std::uint64_t missed = 0, std::uint64_t contacts = 10)
{
    app::report::Measurement m;
    m.config = {group, scene, 33, backend, response, 4, 2, 100, {}, static_cast<int>(ms.size()), false};
    m.particles = 33 * 33;
    m.frames_run = 100;
    m.counts[oracle::Metric::penetrations] = penetrations;
    m.counts[oracle::Metric::missed_contacts] = missed;
    m.counts.pairs_contact = contacts;  // the cloth touched itself: the verdicts are tested, not vacuous
    m.pair_reduction = backend == "brute" ? 0.0 : 0.99;
    for (double t : ms) {
        app::report::RepeatTiming r;
        r.collision_ms = t;
        r.broadphase_ms = 0.5 * t;
        r.response_ms = 0.5 * t;
        r.frame_ms = 10 * t;
        r.effects_ms = r.frame_ms - t;
        r.oracle_ms = {{"cgal", 1.0}, {"contacts", 0.5}};
        m.repeats.push_back(r);
    }
    return m;
}

// The seed group: every seed scene x {none, pcm, im} x {brute, fixdec}. Brute force costs
// `brute_ms`, FixDeC `fixdec_ms`; IM costs `im_factor` times PCM; IM penetrates `im_penetrations`
// times per run, PCM 50 and none 100.
inline std::vector<app::report::Measurement> seed_group(double brute_ms, double fixdec_ms, double im_factor,
                                                        std::uint64_t im_penetrations, std::uint64_t fixdec_missed = 0)
{
    std::vector<app::report::Measurement> out;
    for (const char* scene : {"hanging-1", "hanging-2", "hanging-3"})
        for (const char* rung : {"none", "pcm", "im"})
            for (const char* backend : {"brute", "fixdec"}) {
                const double base = std::string(backend) == "brute" ? brute_ms : fixdec_ms;
                const double t = std::string(rung) == "im" ? base * im_factor : base;
                const std::uint64_t pen = std::string(rung) == "im"    ? im_penetrations
                                          : std::string(rung) == "pcm" ? 50
                                                                       : 100;
                out.push_back(synthetic("seed", scene, backend, rung, {0.99 * t, t, 1.01 * t}, pen,
                                        std::string(backend) == "fixdec" ? fixdec_missed : 0));
            }
    return out;
}

}  // namespace fixdec::test
