#include "oracle/continuous/sample_queries.hpp"

#include "oracle/continuous/edge_edge_ccd.hpp"
#include "oracle/continuous/vertex_face_ccd.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>

namespace fixdec::oracle {
namespace {

[[noreturn]] void fail(const std::string& name, std::size_t line, std::size_t col, const std::string& why)
{
    throw InputError(name + ":" + std::to_string(line) + ":" + std::to_string(col) + ": " + why);
}

bool is_integer(std::string_view s)
{
    std::size_t i = (!s.empty() && (s[0] == '-' || s[0] == '+')) ? 1 : 0;
    if (i == s.size()) return false;
    for (; i < s.size(); ++i)
        if (s[i] < '0' || s[i] > '9') return false;
    return true;
}

mpz_class to_integer(std::string_view s)
{
    // mpz_class rejects a leading '+'.
    if (s[0] == '+') s.remove_prefix(1);
    return mpz_class(std::string(s), 10);
}

}  // namespace

double nearest_double(const Rational& q)
{
    // mpq_get_d truncates towards zero (and gives an infinity past the double range); the
    // nearest double is it or its neighbour away from zero, whichever is nearer (ties to even).
    const double d = q.get_d();
    if (!std::isfinite(d) || Rational(d) == q) return d;
    const double away = std::nextafter(d, sgn(q) > 0 ? HUGE_VAL : -HUGE_VAL);
    Rational mid;
    if (std::isfinite(away)) {
        mid = (Rational(d) + Rational(away)) / 2;
    } else {  // d = +-DBL_MAX: half an ulp beyond it rounds to infinity
        mid = Rational(d) + Rational(std::copysign(std::ldexp(1.0, 970), d));
    }
    const int c = cmp(abs(q), abs(mid));
    if (c < 0) return d;
    if (c > 0) return away;
    std::int64_t bits = 0;
    std::memcpy(&bits, &d, sizeof bits);
    return (bits & 1) == 0 ? d : away;
}

std::vector<SampleQuery> parse_sample_queries(std::string_view text, const std::string& name)
{
    std::vector<SampleQuery> queries;
    std::size_t line_no = 0;
    std::size_t rows = 0;
    std::size_t pos = 0;
    while (pos < text.size()) {
        std::size_t end = text.find('\n', pos);
        if (end == std::string_view::npos) end = text.size();
        std::string_view line = text.substr(pos, end - pos);
        pos = end + 1;
        ++line_no;
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        if (line.empty()) fail(name, line_no, 1, "empty row (expected 7 comma-separated integers)");

        std::array<std::string_view, 7> field;
        std::array<std::size_t, 7> col{};
        std::size_t n = 0;
        std::size_t start = 0;
        for (;;) {
            const std::size_t comma = line.find(',', start);
            const std::size_t stop = comma == std::string_view::npos ? line.size() : comma;
            if (n == 7)
                fail(name, line_no, start + 1, "too many columns (expected 7: x_num,x_den,y_num,y_den,z_num,z_den,gt)");
            field[n] = line.substr(start, stop - start);
            col[n] = start + 1;
            ++n;
            if (comma == std::string_view::npos) break;
            start = comma + 1;
        }
        if (n != 7)
            fail(name, line_no, line.size() + 1,
                 "expected 7 columns (x_num,x_den,y_num,y_den,z_num,z_den,gt), found " + std::to_string(n));
        for (std::size_t k = 0; k < 7; ++k)
            if (!is_integer(field[k])) fail(name, line_no, col[k], "not an integer: '" + std::string(field[k]) + "'");

        const std::size_t slot = rows % 8;
        if (slot == 0) {
            queries.emplace_back();
            queries.back().line = line_no;
        }
        SampleQuery& q = queries.back();
        for (int axis = 0; axis < 3; ++axis) {
            const mpz_class num = to_integer(field[2 * axis]);
            const mpz_class den = to_integer(field[2 * axis + 1]);
            if (sgn(den) == 0) fail(name, line_no, col[2 * axis + 1], "zero denominator");
            Rational r(num, den);
            r.canonicalize();
            q.points[slot][axis] = r;
        }
        const std::string_view gt = field[6];
        if (gt != "0" && gt != "1") fail(name, line_no, col[6], "gt must be 0 or 1, found '" + std::string(gt) + "'");
        const bool expected = gt == "1";
        if (slot == 0)
            q.expected = expected;
        else if (q.expected != expected)
            fail(name, line_no, col[6], "gt differs from the query's first row (line " + std::to_string(q.line) + ")");
        ++rows;
    }
    for (auto& q : queries) {
        q.exact_doubles = true;
        for (std::size_t i = 0; i < 8; ++i)
            for (int axis = 0; axis < 3; ++axis) {
                const double d = nearest_double(q.points[i][axis]);
                q.doubles[i][axis] = d;
                if (!std::isfinite(d) || Rational(d) != q.points[i][axis]) q.exact_doubles = false;
            }
    }
    if (rows == 0) fail(name, 1, 1, "no rows (expected 8 rows per query)");
    if (rows % 8 != 0)
        fail(name, line_no, 1, "row count " + std::to_string(rows) + " is not a multiple of 8 (8 rows per query)");
    return queries;
}

std::vector<SampleQuery> read_sample_queries(const std::filesystem::path& file)
{
    std::ifstream in(file, std::ios::binary);
    if (!in) throw InputError(file.string() + ": cannot open query file");
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) throw InputError(file.string() + ": cannot read query file");
    return parse_sample_queries(text.str(), file.string());
}

CcdDecision check(QueryKind kind, const SampleQuery& query)
{
    if (query.exact_doubles) {
        const auto& d = query.doubles;
        if (kind == QueryKind::vertex_face)
            return vertex_face_ccd_decision(d[0], d[1], d[2], d[3], d[4], d[5], d[6], d[7]);
        return edge_edge_ccd_decision(d[0], d[1], d[2], d[3], d[4], d[5], d[6], d[7]);
    }
    const auto& p = query.points;
    if (kind == QueryKind::vertex_face) return {vertex_face_ccd(p[0], p[1], p[2], p[3], p[4], p[5], p[6], p[7]), false};
    return {edge_edge_ccd(p[0], p[1], p[2], p[3], p[4], p[5], p[6], p[7]), false};
}

}  // namespace fixdec::oracle
