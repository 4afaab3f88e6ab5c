// An effect is one declared ingredient of the step pipeline (gravity, springs, wind, obstacles,
// self-collision, ...). The engine constructs exactly the effects a scene declares and calls
// each only in the phases it takes part in, in the declared order: an effect that is not
// declared is not constructed and costs nothing.
//
// One substep of length h (engine/engine.cpp):
//   1. forces:     every force effect adds to the acceleration a (gravity, damping, wind)
//   2. integrate:  v += h a; x = x_start + h v   (symplectic Euler prediction)
//   3. kinematics: driven particles (pins, twist, squeeze) are placed at their targets at t + h
//   4. positions:  position projections in declared order (springs, bending, obstacles, IM,
//                  strain limiting); self-collision with the ccd response runs last, after
//                  every other one, whatever the declared order
//   5. velocities: v = (x - x_start) / h, then velocity effects in declared order (PCM)
#pragma once

#include "core/cloth/cloth.hpp"

#include <cstdint>
#include <string_view>

namespace fixdec {

enum Phase : unsigned {
    kForces = 1u << 0,
    kKinematics = 1u << 1,
    kPositions = 1u << 2,
    kVelocities = 1u << 3,
    kEndFrame = 1u << 4,
};

struct StepContext {
    Cloth& cloth;
    Positions& accel;  // forces phase: accumulate accelerations here (zeroed by the engine)
    double t = 0.0;    // time at the start of the substep
    double h = 0.0;    // substep length
    int frame = 0;
    int substep = 0;
};

class Effect {
public:
    virtual ~Effect() = default;
    virtual std::string_view name() const = 0;
    virtual unsigned phases() const = 0;
    virtual void forces(StepContext&) {}
    virtual void kinematics(StepContext&) {}
    virtual void positions(StepContext&) {}
    virtual void velocities(StepContext&) {}
    virtual void end_frame(StepContext&) {}
    // Effects that iterate until a criterion holds (strain limiting): the most passes one call
    // took since the last take_max_passes(), which resets it (0 before any call). -1: the effect
    // does not iterate.
    virtual int take_max_passes() { return -1; }
    // The same effects: how many calls since the last take_capped_calls() (which resets it)
    // stopped at their pass cap without a pass that proves the criterion. -1: does not iterate.
    virtual int take_capped_calls() { return -1; }
};

}  // namespace fixdec
