// What a harness can watch inside a frame without core knowing who watches: every broad-phase
// call self-collision makes (the positions it saw and the pairs it returned, as returned) and
// every substep's start and end positions (the linear trajectory a continuous check judges).
// The engine calls an attached observer synchronously; with none attached nothing is done.
#pragma once

#include "core/types.hpp"

#include <vector>

namespace fixdec {

struct DetectionEvent {
    int frame = 0;                 // 1-based index of the frame being stepped
    int substep = 0;               // 0 .. substeps-1; equal to substeps for the end-of-frame detection
    bool end_of_frame = false;     // the extra detection on the frame's final positions
    const Positions* x = nullptr;  // the positions the broad phase saw
    const std::vector<ParticlePair>* contacts = nullptr;  // what it returned, unsorted as returned
};

struct SubstepEvent {
    int frame = 0;                       // 1-based index of the frame being stepped
    int substep = 0;                     // 0 .. substeps-1
    const Positions* x_start = nullptr;  // positions at the start of the substep
    const Positions* x_end = nullptr;    // positions at its end (after every projection)
};

class StepObserver {
public:
    virtual ~StepObserver() = default;
    virtual void on_detection(const DetectionEvent&) {}
    virtual void on_substep(const SubstepEvent&) {}
};

}  // namespace fixdec
