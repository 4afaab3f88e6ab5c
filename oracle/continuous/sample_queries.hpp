// Reader for the Sample-Queries CSV files of the continuous collision benchmark
// (github.com/Continuous-Collision-Detection/Sample-Queries): 8 rows per query, 7 integer
// columns x_num,x_den,y_num,y_den,z_num,z_den,gt. Rows in file order are
//   vertex-face: v_t0, f0_t0, f1_t0, f2_t0, v_t1, f0_t1, f1_t1, f2_t1
//   edge-edge:   ea0_t0, ea1_t0, eb0_t0, eb1_t0, ea0_t1, ea1_t1, eb0_t1, eb1_t1
// gt = 1 iff the linear trajectories collide for some t in [0, 1]. Numerators and denominators
// are arbitrary-size integers (denominators up to 2^106 occur), read into GMP rationals.
#pragma once

#include "core/types.hpp"
#include "oracle/continuous/certified_filter.hpp"
#include "oracle/continuous/rational_point.hpp"

#include <array>
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace fixdec::oracle {

enum class QueryKind { vertex_face, edge_edge };

struct SampleQuery {
    std::array<RationalPoint, 8> points;  // the 8 rows in file order
    // The same points as the nearest doubles (nearest_double); exact_doubles when every
    // coordinate is exactly a double (true of every upstream file: they were written from
    // doubles). The exact check then runs on the doubles, as an engine would call it: the
    // certified filter first, the exact check when it cannot decide. A floating-point check (the
    // engine's) can only ever see the doubles.
    std::array<Vec3, 8> doubles;
    bool exact_doubles = false;
    bool expected = false;  // gt
    std::size_t line = 0;   // 1-based line of the query's first row
};

// The double nearest to q (ties to even), an infinity beyond the double range.
double nearest_double(const Rational& q);

// Throws InputError "FILE:LINE:COL: reason" for a malformed file: a row without exactly 7
// columns, a field that is not an integer, a zero denominator, gt not 0/1 or not the same on all
// 8 rows of a query, an empty row, a row count that is not a positive multiple of 8; and
// InputError when the file cannot be read.
std::vector<SampleQuery> read_sample_queries(const std::filesystem::path& file);
// The same for text already in memory; `name` stands for FILE in messages.
std::vector<SampleQuery> parse_sample_queries(std::string_view text, const std::string& name);

// The continuous check for one query (exact answer): vertex_face_ccd_decision or
// edge_edge_ccd_decision on the doubles when exact_doubles, else the exact rational check.
CcdDecision check(QueryKind kind, const SampleQuery& query);
inline bool collides(QueryKind kind, const SampleQuery& query) { return check(kind, query).collides; }

}  // namespace fixdec::oracle
