// The seed's claims judged by the measurements. Every sentence of a verdict is computed from the
// numbers: what was measured, which way it points, and whether the difference exceeds the spread
// of the repeats. Nothing here states a conclusion that the data could contradict.
#pragma once

#include "app/report/measurement_lookup.hpp"
#include "app/report/number_format.hpp"
#include "app/report/response_rungs.hpp"
#include "app/report/seed_figures.hpp"
#include "app/report/seed_tables.hpp"

#include <string>
#include <vector>

namespace fixdec::app::report {

// Unconfirmed: the seed claims a difference and the measurements show none beyond the spread of
// the repeats, either way. NotTested: measured, but the cloth never touched itself in the runs
// behind the claim, so nothing could have contradicted it (a --quick sweep, say).
enum class Verdict { Agrees, Partly, Unconfirmed, Disagrees, NotTested, NotMeasured };

// An "agrees" that no contact stood behind is "not tested"; any other verdict stays.
Verdict unless_untouched(Verdict v, bool touched);

std::string verdict_name(Verdict v);

struct ClaimVerdict {
    std::string id;
    std::string claim;     // the seed's claim
    std::string source;    // where the seed makes it
    std::string measured;  // what we measured (generated)
    Verdict verdict = Verdict::NotMeasured;
};

// How two timings compare given their repeats: a is "slower" only when its fastest repeat is
// slower than b's slowest, "faster" the other way round, otherwise the spreads overlap.
// Negligible: the responses compared take under 1% of both frames (rung_costs.hpp), so what
// differs is not the response.
enum class Order { Slower, Faster, Overlap, Negligible };

Order compare_spreads(const Spread& a, const Spread& b);

std::string order_words(Order o);

// From how many of `total` cases went the claimed way (`expected`) and how many the opposite way
// (`contrary`); the rest showed no difference. All the claimed way: agrees; some: partly; none
// but some the opposite way: disagrees; no difference anywhere: not confirmed.
Verdict tally(int expected, int contrary, int total);

Order opposite(Order o);

// The seed's claims (seed_figures.hpp), each judged by the measurements.
std::vector<ClaimVerdict> judge_seed_claims(const std::vector<Measurement>& all);

// Checks of the harness itself (not claims of the seed), computed the same way.
std::vector<ClaimVerdict> judge_harness(const std::vector<Measurement>& all);

}  // namespace fixdec::app::report
