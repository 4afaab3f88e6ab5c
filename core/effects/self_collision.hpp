#pragma once
#include "core/broadphase/broadphase.hpp"
#include "core/effects/effect.hpp"
#include "core/engine/step_observer.hpp"
#include "core/response/ccd.hpp"
#include "core/response/pcm.hpp"
#include "core/response/proximity.hpp"
#include "core/scene/scene.hpp"

#include <memory>
#include <vector>

namespace fixdec {

// What self-collision did in one frame. Pair counts and cluster statistics come from the
// detection at the end of the frame (the configuration the oracles judge); times add up over
// all substeps.
struct SelfCollisionStats {
    std::uint64_t pairs_brute_force = 0;
    BroadphaseStats broadphase;           // of the end-of-frame detection
    std::uint64_t contacts = 0;           // of the end-of-frame detection
    std::uint64_t response_contacts = 0;  // contacts the response handled, summed over substeps
    std::uint64_t bound_violations = 0;   // maximum over the frame's detections
    double broadphase_ms = 0.0;           // detections inside substeps
    double response_ms = 0.0;
    double detect_ms = 0.0;    // end-of-frame detection
    CcdStats ccd;              // the ccd (and proximity) response, summed over the frame's substeps
    ProximityStats proximity;  // the proximity response's repulsion stage
};

// Self-collision: a broad phase (one backend of core/broadphase) finds the contact pairs and a
// response (none | pcm | im) handles them in canonical (sorted) order, so every backend gives a
// bit-identical trajectory. IM runs in the positions phase on the predicted positions; PCM in
// the velocities phase; ccd (and proximity, which runs ccd after its repulsion) in the positions phase, after every other position effect (the
// engine runs it last: it checks the whole motion from the substep's start). At the end of each frame one more detection runs on the final
// positions: its contacts are what the oracles compare against.
class SelfCollision final : public Effect {
public:
    SelfCollision(const EffectSpec& spec, const Cloth& cloth);
    std::string_view name() const override { return "self_collision"; }
    unsigned phases() const override;
    void positions(StepContext& ctx) override;
    void velocities(StepContext& ctx) override;
    void end_frame(StepContext& ctx) override;
    // ccd and proximity: the ccd response alone (no repulsion) on the substep's motion
    // x_start -> x once more, after the engine's strain limiting moved the ccd-clean positions
    // (Engine::limit_strain_after_ccd). Its impulse passes and zones add to the frame's ccd
    // counters; ccd_colliding_pairs stays the substep's first check. No-op for other responses.
    void resolve_motion(StepContext& ctx);

    const SelfCollisionStats& stats() const { return m_stats; }
    void reset_frame_stats();
    const std::vector<ParticlePair>& frame_contacts() const { return m_frame_contacts; }
    const Broadphase& broadphase() const { return *m_broadphase; }
    Response response() const { return m_response; }
    void set_observer(StepObserver* observer) { m_observer = observer; }

private:
    void detect(const StepContext& ctx, bool end_of_frame, std::vector<ParticlePair>& out, BroadphaseStats& stats);
    std::unique_ptr<Broadphase> m_broadphase;
    Response m_response;
    int m_iterations;
    PcmParams m_pcm;
    std::unique_ptr<CcdResponse> m_ccd;              // ccd and proximity
    std::unique_ptr<ProximityResponse> m_proximity;  // proximity
    BroadphaseInput m_input;
    std::vector<ParticlePair> m_contacts;
    std::vector<ParticlePair> m_frame_contacts;
    SelfCollisionStats m_stats;
    StepObserver* m_observer = nullptr;
};

}  // namespace fixdec
