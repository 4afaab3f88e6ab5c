// The StepObserver `fixdec run` attaches (app/run_job.cpp): every substep goes to the oracles that
// judge substeps (check_substep, e.g. `continuous`), and, when asked to judge every detection,
// every broad-phase call inside a substep goes to the oracles that judge detections
// (check_detection, e.g. `contacts`). The end-of-frame detection is not handled here: check()
// judges it after the frame. Everything found adds into the frame's verdict.
#pragma once

#include "core/cloth/cloth.hpp"
#include "core/engine/step_observer.hpp"
#include "oracle/oracle.hpp"

#include <chrono>
#include <memory>
#include <vector>

namespace fixdec::app {

class DetectionJudge final : public StepObserver {
public:
    // oracles: the run's enabled oracles; oracle_ms[o] accumulates the time oracle o spends here.
    DetectionJudge(const std::vector<std::unique_ptr<oracle::Oracle>>& oracles, const Cloth& cloth,
                   bool judge_detections, std::vector<double>& oracle_ms);

    // The verdict of the frame being stepped; nullptr ignores what the engine reports.
    void begin_frame(oracle::FrameVerdict* verdict) { m_verdict = verdict; }
    // true: some enabled oracle is called from here (substeps or detections).
    bool active() const { return !m_substep_judges.empty() || !m_detection_judges.empty(); }
    bool judges_detections() const { return !m_detection_judges.empty(); }

    void on_detection(const DetectionEvent& e) override;
    void on_substep(const SubstepEvent& e) override;

private:
    const Cloth& m_cloth;
    std::vector<std::size_t> m_substep_judges, m_detection_judges;  // indices into m_oracles
    const std::vector<std::unique_ptr<oracle::Oracle>>& m_oracles;
    std::vector<double>& m_ms;
    oracle::FrameVerdict* m_verdict = nullptr;
};

}  // namespace fixdec::app
