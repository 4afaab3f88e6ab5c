// Suspends floating-point exception traps (feenableexcept, which the debug test run turns on)
// for the lifetime of the object, and restores the caller's traps and flags afterwards.
// Used only around code that signals on purpose: strtod on an out-of-range number, and the
// inexact third-party libraries: FCL's segment-segment step divides by
// zero for parallel edges and libccd's simplex code can do the same, both by design (they rely
// on IEEE infinities and compare them away). Their results are checked for finiteness by the
// callers; our own code runs with the traps on.
#pragma once

#include <cfenv>

namespace fixdec::oracle {

class FpTrapsSuspended {
public:
    FpTrapsSuspended() : m_traps(fegetexcept())
    {
        std::fegetexceptflag(&m_flags, FE_ALL_EXCEPT);
        if (m_traps) fedisableexcept(m_traps);
    }
    ~FpTrapsSuspended()
    {
        // Restore the flags first: re-enabling a trap with its flag raised would fire it.
        std::fesetexceptflag(&m_flags, FE_ALL_EXCEPT);
        if (m_traps) feenableexcept(m_traps);
    }
    FpTrapsSuspended(const FpTrapsSuspended&) = delete;
    FpTrapsSuspended& operator=(const FpTrapsSuspended&) = delete;

private:
    int m_traps;
    std::fexcept_t m_flags;
};

}  // namespace fixdec::oracle
