// The checks `fixdec queries` runs on a Sample-Queries query, and how the engine's check is
// judged. The engine's continuous check (core/collision/swept_ccd.hpp, swept_check) is
// conservative: it answers "close" unless it proves the pair farther apart than its separation
// min(D, d0 / 2) over the whole step. Judged against the file's gt (contact at some t in [0, 1]),
// a false negative is a contact it missed (must never happen), a false positive a pair it could
// not prove apart; classify_min_distance says whether such a pair really came within the
// separation (a legitimate "close") or not.
#pragma once

#include "core/collision/swept_ccd.hpp"
#include "oracle/continuous/sample_queries.hpp"

#include <cstdint>

namespace fixdec::app {

enum class QueryCheck : std::uint8_t { exact, engine, all };

constexpr const char* name_of(QueryCheck c)
{
    switch (c) {
    case QueryCheck::exact: return "exact";
    case QueryCheck::engine: return "engine";
    case QueryCheck::all: return "all";
    }
    return "";
}

inline bool runs_exact(QueryCheck c) { return c != QueryCheck::engine; }
inline bool runs_engine(QueryCheck c) { return c != QueryCheck::exact; }

// A query as the engine sees it: the nearest doubles of the file's rationals (exact for every
// upstream file), corners in swept_check's order (vertex-face p, a, b, c; edge-edge a0, a1, b0,
// b1: the files' row order).
struct EngineInput {
    PrimitivePair kind = PrimitivePair::vertex_face;
    PairCorners x0{}, x1{};
};
EngineInput engine_input(oracle::QueryKind kind, const oracle::SampleQuery& q);

// The exact answer for the doubles the engine receives (the exact rational check on them): the
// file's gt when q.exact_doubles; when rounding moved an input it may differ from gt, and the
// engine is then judged against this answer (it never saw the file's rationals).
bool rounded_truth(oracle::QueryKind kind, const oracle::SampleQuery& q);

// Whether the minimum over t in [0, 1] of the pair's distance along the linear motion is at most
// `s`: a branch and bound over time with the distance's Lipschitz bound (|d'(t)| <= the largest
// relative speed of two corners of different primitives) and a rounding margin of 1e-12 times the
// pair's extent (a floating-point estimate, not an exact verdict). `within`: a time found where
// the distance is at most s - margin; `farther`: every time proven farther than s + margin;
// `undetermined`: neither within 2^-40 of the step or 10,000 intervals (the minimum is within
// the margin of s, or the bound is too loose).
enum class MinDistance : std::uint8_t { within, farther, undetermined };

MinDistance classify_min_distance(const EngineInput& in, double s);

}  // namespace fixdec::app
