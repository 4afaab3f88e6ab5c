#include "app/detection_judge.hpp"

namespace fixdec::app {

namespace {
using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }
}  // namespace

DetectionJudge::DetectionJudge(const std::vector<std::unique_ptr<oracle::Oracle>>& oracles, const Cloth& cloth,
                               bool judge_detections, std::vector<double>& oracle_ms)
    : m_cloth(cloth), m_oracles(oracles), m_ms(oracle_ms)
{
    for (std::size_t o = 0; o < oracles.size(); ++o) {
        if (oracles[o]->judges_substeps()) m_substep_judges.push_back(o);
        if (judge_detections && oracles[o]->judges_detections()) m_detection_judges.push_back(o);
    }
}

void DetectionJudge::on_detection(const DetectionEvent& e)
{
    // The end-of-frame detection is judged by check() on the frame's final positions.
    if (!m_verdict || e.end_of_frame || m_detection_judges.empty() || !e.x || !e.contacts) return;
    // A NaN or Inf is the run's non_finite record at the end of the frame, not an oracle input.
    if (!e.x->allFinite()) return;
    oracle::FrameInput in;
    in.frame = e.frame;
    in.substep = e.substep;
    in.x = e.x;
    in.triangles = &m_cloth.triangles;
    in.thickness = m_cloth.thickness;
    in.grid = m_cloth.grid;
    in.neighbour_rings = m_cloth.neighbour_rings;
    in.engine_contacts = e.contacts;
    // The oracle that compares the detection counts it (detections_judged).
    for (std::size_t o : m_detection_judges) {
        const auto t0 = Clock::now();
        m_oracles[o]->check_detection(in, *m_verdict);
        m_ms[o] += ms_since(t0);
    }
}

void DetectionJudge::on_substep(const SubstepEvent& e)
{
    if (!m_verdict || m_substep_judges.empty() || !e.x_start || !e.x_end) return;
    if (!e.x_start->allFinite() || !e.x_end->allFinite()) return;
    oracle::SubstepInput in;
    in.frame = e.frame;
    in.substep = e.substep;
    in.x_start = e.x_start;
    in.x_end = e.x_end;
    in.triangles = &m_cloth.triangles;
    in.thickness = m_cloth.thickness;
    for (std::size_t o : m_substep_judges) {
        const auto t0 = Clock::now();
        m_oracles[o]->check_substep(in, *m_verdict);
        m_ms[o] += ms_since(t0);
    }
}

}  // namespace fixdec::app
