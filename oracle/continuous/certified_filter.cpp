#include "oracle/continuous/certified_filter.hpp"

#include <array>
#include <cmath>
#include <cstdint>

namespace fixdec::oracle {
namespace {

// See the header for the derivation of these bounds.
constexpr double kRelative = 2e-15;
constexpr double kCubicUnderflow = 1e-240;
constexpr double kQuadraticUnderflow = 1e-300;
constexpr double kRange = 1e75;

// Beyond kRange (or NaN, or infinite) nothing is decided.
bool in_range(const Vec3& p)
{
    return std::abs(p.x()) <= kRange && std::abs(p.y()) <= kRange && std::abs(p.z()) <= kRange;
}

// A blossom value being accumulated: the computed sum and the permanent (sum of |terms|).
struct Sum {
    double value = 0.0;
    double permanent = 0.0;
};

// Adds det(x, y, z) (x, y, z rounded differences) to s.
void add_det3(const Vec3& x, const Vec3& y, const Vec3& z, Sum& s)
{
    const double p0 = y.y() * z.z(), q0 = y.z() * z.y();
    const double p1 = y.z() * z.x(), q1 = y.x() * z.z();
    const double p2 = y.x() * z.y(), q2 = y.y() * z.x();
    s.value += x.x() * (p0 - q0) + x.y() * (p1 - q1) + x.z() * (p2 - q2);
    s.permanent += std::abs(x.x()) * (std::abs(p0) + std::abs(q0)) + std::abs(x.y()) * (std::abs(p1) + std::abs(q1)) +
                   std::abs(x.z()) * (std::abs(p2) + std::abs(q2));
}

// A certain enclosure [lo, hi] of a real number.
struct Interval {
    double lo = 0.0, hi = 0.0;
    int sign() const { return lo > 0.0 ? 1 : (hi < 0.0 ? -1 : 0); }
};

// The enclosure of a computed sum with bound err. fl(value -/+ err) is still an enclosure: err is
// at least 2e-15 P against a true error of at most 1.12e-15 P (header), and the rounding of the
// subtraction, at most 2^-53 (|value| + err), fits in the difference.
Interval enclose(const Sum& s, double underflow)
{
    const double err = kRelative * s.permanent + underflow;
    return {s.value - err, s.value + err};
}

// m, the result of at most two roundings of a real x (each within 2^-53 relative, or 2^-1075
// absolute on underflow), moved outwards past x: 2^-51 |m| + 1e-310 covers both roundings and
// the rounding of this subtraction (addition) itself.
double down(double m) { return m - (std::abs(m) * 0x1p-51 + 1e-310); }
double up(double m) { return m + (std::abs(m) * 0x1p-51 + 1e-310); }

// (a + b) / 2 and x / k, enclosed.
Interval half_sum(const Interval& a, const Interval& b) { return {down((a.lo + b.lo) * 0.5), up((a.hi + b.hi) * 0.5)}; }
Interval divided(const Interval& x, double k) { return {down(x.lo / k), up(x.hi / k)}; }
Interval third(const Interval& x) { return divided(x, 3.0); }

// A polynomial of degree <= 3 in Bernstein form on a subinterval of [0, 1], each coefficient an
// enclosure. De Casteljau at the midpoint gives both halves; every new coefficient is a positive
// combination of the old ones, so enclosures map to enclosures.
struct Bernstein {
    int degree = 0;
    Interval c[4];

    // The sign of the polynomial on the whole subinterval when all coefficients certainly share it.
    int sign_throughout() const
    {
        const int s = c[0].sign();
        for (int k = 1; k <= degree; ++k)
            if (c[k].sign() != s) return 0;
        return s;
    }
    // Certain opposite signs at the two ends: a root inside.
    bool certain_root() const { return c[0].sign() * c[degree].sign() < 0; }

    void split(Bernstein& left, Bernstein& right) const
    {
        Interval w[4];
        for (int k = 0; k <= degree; ++k) w[k] = c[k];
        left.degree = right.degree = degree;
        for (int level = 0; level <= degree; ++level) {
            left.c[level] = w[0];
            right.c[degree - level] = w[degree - level];
            for (int k = 0; k < degree - level; ++k) w[k] = half_sum(w[k], w[k + 1]);
        }
    }
};

// f(t) = det(e1(t), e2(t), e3(t)) on [0, 1], e_i(t) = (1 - t) e_i[0] + t e_i[1], in Bernstein form:
// the coefficients are the blossoms (the middle two scaled by 3, which keeps their signs but not
// the polynomial, so they are divided by 3 in interval arithmetic).
Bernstein coplanarity(const Vec3 (&e1)[2], const Vec3 (&e2)[2], const Vec3 (&e3)[2])
{
    Sum b0, b1, b2, b3;
    add_det3(e1[0], e2[0], e3[0], b0);
    add_det3(e1[1], e2[0], e3[0], b1);
    add_det3(e1[0], e2[1], e3[0], b1);
    add_det3(e1[0], e2[0], e3[1], b1);
    add_det3(e1[0], e2[1], e3[1], b2);
    add_det3(e1[1], e2[0], e3[1], b2);
    add_det3(e1[1], e2[1], e3[0], b2);
    add_det3(e1[1], e2[1], e3[1], b3);
    Bernstein f;
    f.degree = 3;
    f.c[0] = enclose(b0, kCubicUnderflow);
    f.c[1] = third(enclose(b1, 3 * kCubicUnderflow));
    f.c[2] = third(enclose(b2, 3 * kCubicUnderflow));
    f.c[3] = enclose(b3, kCubicUnderflow);
    return f;
}

// The dropped axis of the coordinate projection tried first, the one in which `normal` is not
// foreshortened much (any choice is correct; the other two are tried when it decides nothing:
// the normal turns during the step, and near-degenerate projections decide less).
int dominant_axis(const Vec3& normal)
{
    const Vec3 a = normal.cwiseAbs();
    if (a.x() >= a.y() && a.x() >= a.z()) return 0;
    return a.y() >= a.z() ? 1 : 2;
}

// A 2D orientation in the projection that drops axis k.
class Projection {
public:
    explicit Projection(int k) : u_((k + 1) % 3), v_((k + 2) % 3) {}

    // orient2(q(t), r(t), s(t)), a quadratic, in Bernstein form on [0, 1]. Arrays hold the t = 0
    // and t = 1 points.
    Bernstein orientation(const Vec3 (&q)[2], const Vec3 (&r)[2], const Vec3 (&s)[2]) const
    {
        return quadratic(q, r, s, &Projection::add_det2);
    }

    // (r(t) - q(t)) . (s(t) - q(t)) in the projection, a quadratic, in Bernstein form (the same
    // sums of products of two rounded differences as orientation(), so the same bounds).
    Bernstein inner(const Vec3 (&q)[2], const Vec3 (&r)[2], const Vec3 (&s)[2]) const
    {
        return quadratic(q, r, s, &Projection::add_dot2);
    }

private:
    using Product = void (*)(const double (&)[2], const double (&)[2], Sum&);
    // product(r(t) - q(t), s(t) - q(t)) in the projection (det2 or dot2), bilinear in the two
    // differences: in Bernstein form, the products at (0, 0), (0, 1) + (1, 0) halved, (1, 1).
    Bernstein quadratic(const Vec3 (&q)[2], const Vec3 (&r)[2], const Vec3 (&s)[2], Product product) const
    {
        double x[2][2], y[2][2];
        for (int t = 0; t < 2; ++t) {
            x[t][0] = r[t][u_] - q[t][u_];
            x[t][1] = r[t][v_] - q[t][v_];
            y[t][0] = s[t][u_] - q[t][u_];
            y[t][1] = s[t][v_] - q[t][v_];
        }
        Sum g0, g1, g2;
        product(x[0], y[0], g0);
        product(x[0], y[1], g1);
        product(x[1], y[0], g1);
        product(x[1], y[1], g2);
        Bernstein g;
        g.degree = 2;
        g.c[0] = enclose(g0, kQuadraticUnderflow);
        g.c[1] = divided(enclose(g1, 2 * kQuadraticUnderflow), 2.0);
        g.c[2] = enclose(g2, kQuadraticUnderflow);
        return g;
    }
    static void add_dot2(const double (&x)[2], const double (&y)[2], Sum& s)
    {
        const double p = x[0] * y[0], q = x[1] * y[1];
        s.value += p + q;
        s.permanent += std::abs(p) + std::abs(q);
    }
    static void add_det2(const double (&x)[2], const double (&y)[2], Sum& s)
    {
        const double p = x[0] * y[1], q = x[1] * y[0];
        s.value += p - q;
        s.permanent += std::abs(p) + std::abs(q);
    }
    int u_, v_;
};

// Subintervals are halved down to 2^-kDepth of [0, 1] before giving up.
constexpr int kDepth = 6;

// The polynomials of one query on one subinterval (poly[0] the coplanarity cubic, the others
// projected orientations); decide() says what they prove there.
// at_end: the subinterval ends at t = 1.
template <int N, class Decide>
FilterVerdict subdivide(const Bernstein (&poly)[N], const Decide& decide, int depth, bool at_end)
{
    const FilterVerdict v = decide(poly, at_end);
    if (v != FilterVerdict::undecided || depth == kDepth) return v;
    Bernstein left[N], right[N];
    for (int i = 0; i < N; ++i) poly[i].split(left[i], right[i]);
    const FilterVerdict l = subdivide(left, decide, depth + 1, false);
    if (l == FilterVerdict::collides) return l;
    const FilterVerdict r = subdivide(right, decide, depth + 1, at_end);
    if (r == FilterVerdict::collides) return r;
    // Apart over the whole interval only when apart over both halves.
    return l == FilterVerdict::apart && r == FilterVerdict::apart ? FilterVerdict::apart : FilterVerdict::undecided;
}

// Exactly one root of f inside its subinterval: every coefficient of a certain sign and exactly
// one sign change along them (the Bernstein form's rule of signs: at most as many roots as sign
// changes, of the same parity), so f is non-zero at both ends.
bool single_root(const Bernstein& f)
{
    int prev = f.c[0].sign(), changes = 0;
    if (prev == 0) return false;
    for (int k = 1; k <= f.degree; ++k) {
        const int s = f.c[k].sign();
        if (s == 0) return false;
        changes += s != prev;
        prev = s;
    }
    return changes == 1;
}

// The single root of f on [a, b] (single_root(f)) bracketed by halving: the sign of f at each
// midpoint (the last coefficient of the left half) picks the half that keeps a certain sign
// change. True with t the bracket's midpoint once the bracket is at most 2 kCertifiedTimeError
// wide (|t - root| <= kCertifiedTimeError); false when a midpoint's sign is uncertain before.
// a and b are multiples of 2^-kDepth in [0, 1] and every midpoint a multiple of 2^-45: exact.
bool bracket_root(Bernstein f, double a, double b, double& t)
{
    const int sign_a = f.c[0].sign();
    while (b - a > 2 * kCertifiedTimeError) {
        Bernstein left, right;
        f.split(left, right);
        const int s = left.c[f.degree].sign();
        if (s == 0) return false;
        const double m = 0.5 * (a + b);
        if (s == sign_a) {
            f = right;
            a = m;
        } else {
            f = left;
            b = m;
        }
    }
    t = 0.5 * (a + b);
    return true;
}

// The first contact, walking the subintervals from t = 0: the first subinterval that is not
// apart must prove a contact (decide() says collides: coplanar exactly at the roots of poly[0]
// there and in contact at every such root) with a single root of poly[0], which is then the first
// contact; anything else leaves the pair undecided. Apart: every subinterval is.
// When the root is certain but halving in doubles cannot bracket it to kCertifiedTimeError
// (the midpoints' signs get lost in rounding: motion tiny against the coordinates), the contact
// is still certain: `found` keeps the subinterval and the root's polynomial, for exact timing
// (root_time.hpp).
enum class Walk { apart, contact, unknown };

// Where a certified contact's root lies: bracketed (t set), or only known to be the single root
// of poly[index] inside [lo, hi].
struct Found {
    double t = 0.0;
    bool bracketed = false;
    double lo = 0.0, hi = 0.0;
    int index = 0;
};

// The contact found on [a, b], the single root of poly (poly[index] of the walk); bracket: try
// to bracket it in doubles.
Walk contact_at(const Bernstein& poly, int index, double a, double b, Found& found, bool bracket = true)
{
    found.bracketed = bracket && bracket_root(poly, a, b, found.t);
    found.lo = a;
    found.hi = b;
    found.index = index;
    return Walk::contact;
}

template <int N, class Decide>
Walk walk(const Bernstein (&poly)[N], const Decide& decide, double a, double b, int depth, Found& found)
{
    const FilterVerdict v = decide(poly);
    if (v == FilterVerdict::apart) return Walk::apart;
    if (v == FilterVerdict::collides) return single_root(poly[0]) ? contact_at(poly[0], 0, a, b, found) : Walk::unknown;
    if (depth == kDepth) return Walk::unknown;
    Bernstein left[N], right[N];
    for (int i = 0; i < N; ++i) poly[i].split(left[i], right[i]);
    const double m = 0.5 * (a + b);
    const Walk l = walk(left, decide, a, m, depth + 1, found);
    if (l != Walk::apart) return l;
    return walk(right, decide, m, b, depth + 1, found);
}

// Which question the filter answers: contact on the closed [0, 1], or on [0, 1) given that the
// four points are exactly coplanar at t = 1 (the caller's precondition). In the second, a
// subinterval [a, 1] is apart when the coplanarity cubic's coefficients other than the last (its
// value at 1, zero by the precondition) share one strict sign: f(t) = sum c_k B_k(t) then keeps
// that sign on [a, 1), every B_k being positive inside and B_0 = 1 at a. "Collides" is not
// reported there (a contact before t = 1 is left to the exact check).
enum class Span { closed, open_end };

bool nonzero_before_end(const Bernstein& f)
{
    const int s = f.c[0].sign();
    if (s == 0) return false;
    for (int k = 1; k < f.degree; ++k)
        if (f.c[k].sign() != s) return false;
    return true;
}

template <class Decide>
auto in_span(const Decide& decide, Span span)
{
    return [&decide, span](const Bernstein(&q)[5], bool at_end) {
        if (span == Span::closed) return decide(q);
        if (at_end && nonzero_before_end(q[0])) return FilterVerdict::apart;
        const FilterVerdict v = decide(q);
        return v == FilterVerdict::collides ? FilterVerdict::undecided : v;
    };
}

FilterVerdict verdict_of(Walk w)
{
    return w == Walk::apart     ? FilterVerdict::apart
           : w == Walk::contact ? FilterVerdict::collides
                                : FilterVerdict::undecided;
}

CoplanarityBound bound_of(const Bernstein& f) { return {f.sign_throughout() != 0, f.c[0].sign() == 0}; }

bool all_in_range(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, const Vec3& e, const Vec3& f,
                  const Vec3& g, const Vec3& h)
{
    return in_range(a) && in_range(b) && in_range(c) && in_range(d) && in_range(e) && in_range(f) && in_range(g) &&
           in_range(h);
}

// The certified contact of a walk that found one (found.index: the walk's polynomial), with
// `root` the description of the walk's polynomial 0 (the coplanarity cubic) or of the other ones.
CertifiedContact certified(const Found& found, const RootPolynomial& root)
{
    CertifiedContact c;
    c.verdict = FilterVerdict::collides;
    if (found.bracketed) {
        c.t = found.t;
        return c;
    }
    c.exact_time = true;
    c.lo = found.lo;
    c.hi = found.hi;
    c.root = root;
    return c;
}

// first_time: answer the first-contact question instead (Span closed): *first_time the contact.
FilterVerdict vertex_face(const Vec3& v_t0, const Vec3& f0_t0, const Vec3& f1_t0, const Vec3& f2_t0, const Vec3& v_t1,
                          const Vec3& f0_t1, const Vec3& f1_t1, const Vec3& f2_t1, Span span,
                          CertifiedContact* first_time = nullptr)
{
    if (!all_in_range(v_t0, f0_t0, f1_t0, f2_t0, v_t1, f0_t1, f1_t1, f2_t1)) return FilterVerdict::undecided;
    const Vec3 e1[2] = {f1_t0 - f0_t0, f1_t1 - f0_t1};
    const Vec3 e2[2] = {f2_t0 - f0_t0, f2_t1 - f0_t1};
    const Vec3 e3[2] = {v_t0 - f0_t0, v_t1 - f0_t1};
    const Bernstein f = coplanarity(e1, e2, e3);
    if (f.sign_throughout() != 0) return FilterVerdict::apart;  // the common case, before more work
    if (span == Span::open_end && nonzero_before_end(f)) return FilterVerdict::apart;

    const Vec3 p[2] = {v_t0, v_t1}, a[2] = {f0_t0, f0_t1}, b[2] = {f1_t0, f1_t1}, c[2] = {f2_t0, f2_t1};
    const auto decide = [](const Bernstein(&q)[5]) {
        // Never coplanar on this subinterval.
        if (q[0].sign_throughout() != 0) return FilterVerdict::apart;
        const int s_ab = q[1].sign_throughout(), s_bc = q[2].sign_throughout(), s_ca = q[3].sign_throughout();
        // Strictly inside the projected triangle throughout (the three signs agree; their sum is
        // the triangle's own orientation, so it is non-degenerate) and a certain coplanarity root.
        if (s_ab != 0 && s_ab == s_bc && s_ab == s_ca)
            return q[0].certain_root() ? FilterVerdict::collides : FilterVerdict::undecided;
        // Strictly beyond one edge's line, on the side away from the triangle, throughout.
        const int s_abc = q[4].sign_throughout();
        if (s_abc != 0 && (s_ab == -s_abc || s_bc == -s_abc || s_ca == -s_abc)) return FilterVerdict::apart;
        return FilterVerdict::undecided;
    };
    const int first = dominant_axis((e1[0] + e1[1]).cross(e2[0] + e2[1]));
    FilterVerdict v = FilterVerdict::undecided;
    for (int k = 0; k < 3 && v == FilterVerdict::undecided; ++k) {
        const Projection proj((first + k) % 3);
        const Bernstein poly[5] = {f, proj.orientation(a, b, p), proj.orientation(b, c, p), proj.orientation(c, a, p),
                                   proj.orientation(a, b, c)};
        if (!first_time) {
            v = subdivide(poly, in_span(decide, span), 0, true);
            continue;
        }
        Found found;
        v = verdict_of(walk(poly, decide, 0.0, 1.0, 0, found));
        // The cubic det(f1 - f0, f2 - f0, v - f0), points in the order (v, f0, f1, f2).
        if (v == FilterVerdict::collides) *first_time = certified(found, {-1, {1, 2, 1, 3, 1, 0}});
    }
    return v;
}

FilterVerdict edge_edge(const Vec3& ea0_t0, const Vec3& ea1_t0, const Vec3& eb0_t0, const Vec3& eb1_t0,
                        const Vec3& ea0_t1, const Vec3& ea1_t1, const Vec3& eb0_t1, const Vec3& eb1_t1, Span span,
                        CertifiedContact* first_time = nullptr)
{
    if (!all_in_range(ea0_t0, ea1_t0, eb0_t0, eb1_t0, ea0_t1, ea1_t1, eb0_t1, eb1_t1)) return FilterVerdict::undecided;
    const Vec3 da[2] = {ea1_t0 - ea0_t0, ea1_t1 - ea0_t1};
    const Vec3 db[2] = {eb1_t0 - eb0_t0, eb1_t1 - eb0_t1};
    const Vec3 e[2] = {eb0_t0 - ea0_t0, eb0_t1 - ea0_t1};
    const Bernstein f = coplanarity(da, db, e);
    if (f.sign_throughout() != 0) return FilterVerdict::apart;
    if (span == Span::open_end && nonzero_before_end(f)) return FilterVerdict::apart;

    const Vec3 a0[2] = {ea0_t0, ea0_t1}, a1[2] = {ea1_t0, ea1_t1};
    const Vec3 b0[2] = {eb0_t0, eb0_t1}, b1[2] = {eb1_t0, eb1_t1};
    const auto decide = [](const Bernstein(&q)[5]) {
        if (q[0].sign_throughout() != 0) return FilterVerdict::apart;
        const int s_a0 = q[1].sign_throughout(), s_a1 = q[2].sign_throughout();
        const int s_b0 = q[3].sign_throughout(), s_b1 = q[4].sign_throughout();
        // One edge strictly on one side of the other's line throughout.
        if ((s_a0 != 0 && s_a0 == s_a1) || (s_b0 != 0 && s_b0 == s_b1)) return FilterVerdict::apart;
        // The projected segments strictly cross throughout (so they are not parallel) and a
        // certain coplanarity root.
        if (s_a0 * s_a1 < 0 && s_b0 * s_b1 < 0 && q[0].certain_root()) return FilterVerdict::collides;
        return FilterVerdict::undecided;
    };
    const int first = dominant_axis((da[0] + da[1]).cross(db[0] + db[1]));
    FilterVerdict v = FilterVerdict::undecided;
    for (int k = 0; k < 3 && v == FilterVerdict::undecided; ++k) {
        const Projection proj((first + k) % 3);
        const Bernstein poly[5] = {f, proj.orientation(b0, b1, a0), proj.orientation(b0, b1, a1),
                                   proj.orientation(a0, a1, b0), proj.orientation(a0, a1, b1)};
        if (!first_time) {
            v = subdivide(poly, in_span(decide, span), 0, true);
            continue;
        }
        Found found;
        v = verdict_of(walk(poly, decide, 0.0, 1.0, 0, found));
        // The cubic det(ea1 - ea0, eb1 - eb0, eb0 - ea0), points in the order (ea0, ea1, eb0, eb1).
        if (v == FilterVerdict::collides) *first_time = certified(found, {-1, {0, 1, 2, 3, 0, 2}});
    }
    return v;
}

// Planar motion: the axis along which all eight points share one coordinate exactly, or -1. Then
// the primitives move in one axis-aligned plane, and dropping that axis maps the plane onto the
// coordinate plane exactly, so they meet in 3D exactly when they meet in that projection.
int shared_axis(const std::array<Vec3, 8>& p)
{
    for (int k = 0; k < 3; ++k) {
        bool same = true;
        for (const Vec3& q : p) same &= q[k] == p[0][k];
        if (same) return k;
    }
    return -1;
}

// The first contact in the plane, walked from t = 0 as in walk(), when it starts on one edge: on
// the subinterval where it starts, one orientation quadratic has a single root (where the point,
// or an endpoint, reaches the other primitive's line from outside) while the other orientations
// certainly keep the signs that put that point strictly inside the rest of the other primitive.
template <int N, class Decide>
Walk planar_walk(const Bernstein (&poly)[N], const Decide& decide, double a, double b, int depth, Found& found,
                 bool bracket = true)
{
    int root = -1;
    const FilterVerdict v = decide(poly, root);
    if (v == FilterVerdict::apart) return Walk::apart;
    if (v == FilterVerdict::collides) return contact_at(poly[root], root, a, b, found, bracket);
    if (depth == kDepth) return Walk::unknown;
    Bernstein left[N], right[N];
    for (int i = 0; i < N; ++i) poly[i].split(left[i], right[i]);
    const double m = 0.5 * (a + b);
    const Walk l = planar_walk(left, decide, a, m, depth + 1, found, bracket);
    if (l != Walk::apart) return l;
    return planar_walk(right, decide, m, b, depth + 1, found, bracket);
}

// The point p (the query's point ip) against the segment ab (points ia, ib) in the projection
// that drops axis k (plane_edge_first_contact_*): orientation(a, b, p), zero when p is on the
// segment's line, and p's position along the segment from either end, (b - a) . (p - a) and
// (a - b) . (p - b), both positive when strictly between the ends.
CertifiedContact point_segment_first_contact(const Vec3 (&p)[2], const Vec3 (&a)[2], const Vec3 (&b)[2], int k,
                                             std::uint8_t ip, std::uint8_t ia, std::uint8_t ib)
{
    const Projection proj(k);
    const Bernstein poly[3] = {proj.orientation(a, b, p), proj.inner(a, b, p), proj.inner(b, a, p)};
    const auto decide = [](const Bernstein(&q)[3], int& root) {
        const int from_a = q[1].sign_throughout(), from_b = q[2].sign_throughout();
        if (q[0].sign_throughout() != 0 || from_a < 0 || from_b < 0) return FilterVerdict::apart;
        if (from_a > 0 && from_b > 0 && single_root(q[0])) {
            root = 0;
            return FilterVerdict::collides;
        }
        return FilterVerdict::undecided;
    };
    Found found;
    if (planar_walk(poly, decide, 0.0, 1.0, 0, found, false) != Walk::contact) return {};
    // orientation(a, b, p) = det2(b - a, p - a).
    return certified(found, {k, {ia, ib, ia, ip, 0, 0}});
}

// Where a point's trajectory is against the plane x[k] = c: 0 in it at t = 0 and t = 1 (so
// throughout); +1 or -1 strictly on that side on (0, 1) and at each end except where it is in
// the plane (at t = 0 only if apart_at_start); kNoSide otherwise (it crosses the plane, or is in
// it at t = 0 with a possible touch there). Exact comparisons.
constexpr int kNoSide = 2;
int side_of_plane(const Vec3& x_t0, const Vec3& x_t1, int k, double c, bool apart_at_start)
{
    const int s0 = (x_t0[k] > c) - (x_t0[k] < c), s1 = (x_t1[k] > c) - (x_t1[k] < c);
    if (s0 == 0 && s1 == 0) return 0;
    if (s0 * s1 < 0 || (s0 == 0 && !apart_at_start)) return kNoSide;
    return s0 != 0 ? s0 : s1;
}

// The start sign of a single-root quadratic (0 if it has not a single root).
int entering_sign(const Bernstein& g) { return single_root(g) ? g.c[0].sign() : 0; }

}  // namespace

CertifiedContact planar_first_contact_vertex_face(const Vec3& v_t0, const Vec3& f0_t0, const Vec3& f1_t0,
                                                  const Vec3& f2_t0, const Vec3& v_t1, const Vec3& f0_t1,
                                                  const Vec3& f1_t1, const Vec3& f2_t1)
{
    CertifiedContact c;
    if (!all_in_range(v_t0, f0_t0, f1_t0, f2_t0, v_t1, f0_t1, f1_t1, f2_t1)) return c;
    const int k = shared_axis({v_t0, f0_t0, f1_t0, f2_t0, v_t1, f0_t1, f1_t1, f2_t1});
    if (k < 0) return c;
    const Vec3 p[2] = {v_t0, v_t1}, a[2] = {f0_t0, f0_t1}, b[2] = {f1_t0, f1_t1}, c2[2] = {f2_t0, f2_t1};
    const Projection proj(k);
    // The point's side of each edge's line (edges ab, bc, ca), then the triangle's orientation.
    const Bernstein poly[4] = {proj.orientation(a, b, p), proj.orientation(b, c2, p), proj.orientation(c2, a, p),
                               proj.orientation(a, b, c2)};
    const auto decide = [](const Bernstein(&q)[4], int& root) {
        const int s = q[3].sign_throughout();  // the triangle's orientation, when certain
        if (s == 0) return FilterVerdict::undecided;
        const int side[3] = {q[0].sign_throughout(), q[1].sign_throughout(), q[2].sign_throughout()};
        // Strictly beyond one edge's line throughout: apart.
        for (int e = 0; e < 3; ++e)
            if (side[e] == -s) return FilterVerdict::apart;
        // Entering through edge e: from outside its line (a single root) while strictly inside
        // the other two lines throughout; at the root the point is on the open edge.
        for (int e = 0; e < 3; ++e)
            if (side[(e + 1) % 3] == s && side[(e + 2) % 3] == s && entering_sign(q[e]) == -s) {
                root = e;
                return FilterVerdict::collides;
            }
        return FilterVerdict::undecided;
    };
    Found found;
    c.verdict = verdict_of(planar_walk(poly, decide, 0.0, 1.0, 0, found));
    if (c.verdict != FilterVerdict::collides) return c;
    // orientation(q, r, s) = det2(r - q, s - q); points in the order (v, f0, f1, f2).
    constexpr std::uint8_t kEdges[3][2] = {{1, 2}, {2, 3}, {3, 1}};
    const auto [q, r] = kEdges[found.index];
    return certified(found, {k, {q, r, q, 0, 0, 0}});
}

CertifiedContact planar_first_contact_edge_edge(const Vec3& ea0_t0, const Vec3& ea1_t0, const Vec3& eb0_t0,
                                                const Vec3& eb1_t0, const Vec3& ea0_t1, const Vec3& ea1_t1,
                                                const Vec3& eb0_t1, const Vec3& eb1_t1)
{
    CertifiedContact c;
    if (!all_in_range(ea0_t0, ea1_t0, eb0_t0, eb1_t0, ea0_t1, ea1_t1, eb0_t1, eb1_t1)) return c;
    const int k = shared_axis({ea0_t0, ea1_t0, eb0_t0, eb1_t0, ea0_t1, ea1_t1, eb0_t1, eb1_t1});
    if (k < 0) return c;
    const Vec3 a0[2] = {ea0_t0, ea0_t1}, a1[2] = {ea1_t0, ea1_t1};
    const Vec3 b0[2] = {eb0_t0, eb0_t1}, b1[2] = {eb1_t0, eb1_t1};
    const Projection proj(k);
    // Each endpoint's side of the other edge's line: a0, a1 of line b; b0, b1 of line a.
    const Bernstein poly[4] = {proj.orientation(b0, b1, a0), proj.orientation(b0, b1, a1), proj.orientation(a0, a1, b0),
                               proj.orientation(a0, a1, b1)};
    const auto decide = [](const Bernstein(&q)[4], int& root) {
        const int s[4] = {q[0].sign_throughout(), q[1].sign_throughout(), q[2].sign_throughout(),
                          q[3].sign_throughout()};
        // One edge strictly on one side of the other's line throughout: apart.
        if ((s[0] != 0 && s[0] == s[1]) || (s[2] != 0 && s[2] == s[3])) return FilterVerdict::apart;
        // Endpoint i reaching the other edge's line (a single root) while its partner stays
        // strictly on the side it comes from, and the other edge's endpoints strictly on opposite
        // sides of this edge's line throughout: at the root the endpoint is where the two lines
        // cross, inside the other edge.
        for (int i = 0; i < 4; ++i) {
            const int partner = i ^ 1, other = i < 2 ? 2 : 0;
            const int enter = entering_sign(q[i]);
            if (enter != 0 && s[partner] == enter && s[other] * s[other + 1] < 0) {
                root = i;
                return FilterVerdict::collides;
            }
        }
        return FilterVerdict::undecided;
    };
    Found found;
    c.verdict = verdict_of(planar_walk(poly, decide, 0.0, 1.0, 0, found));
    if (c.verdict != FilterVerdict::collides) return c;
    // Endpoint i against the other edge's line; points in the order (ea0, ea1, eb0, eb1).
    const std::uint8_t i = static_cast<std::uint8_t>(found.index), q = i < 2 ? 2 : 0;
    return certified(found, {k, {q, static_cast<std::uint8_t>(q + 1), q, i, 0, 0}});
}

CertifiedContact plane_edge_first_contact_vertex_face(const Vec3& v_t0, const Vec3& f0_t0, const Vec3& f1_t0,
                                                      const Vec3& f2_t0, const Vec3& v_t1, const Vec3& f0_t1,
                                                      const Vec3& f1_t1, const Vec3& f2_t1, bool apart_at_start)
{
    if (!all_in_range(v_t0, f0_t0, f1_t0, f2_t0, v_t1, f0_t1, f1_t1, f2_t1)) return {};
    const Vec3 p[2] = {v_t0, v_t1}, corner[3][2] = {{f0_t0, f0_t1}, {f1_t0, f1_t1}, {f2_t0, f2_t1}};
    for (int k = 0; k < 3; ++k) {
        const double c = v_t0[k];
        if (v_t1[k] != c) continue;
        // The vertex in the plane; two corners in it and the third on one side.
        int side[3], lifted = -1, in_plane = 0;
        for (int i = 0; i < 3; ++i) {
            side[i] = side_of_plane(corner[i][0], corner[i][1], k, c, apart_at_start);
            if (side[i] == 0)
                ++in_plane;
            else
                lifted = i;
        }
        if (in_plane != 2 || side[lifted] == kNoSide) continue;
        const int a = (lifted + 1) % 3, b = (lifted + 2) % 3;
        return point_segment_first_contact(p, corner[a], corner[b], k, 0, static_cast<std::uint8_t>(a + 1),
                                           static_cast<std::uint8_t>(b + 1));
    }
    return {};
}

CertifiedContact plane_edge_first_contact_edge_edge(const Vec3& ea0_t0, const Vec3& ea1_t0, const Vec3& eb0_t0,
                                                    const Vec3& eb1_t0, const Vec3& ea0_t1, const Vec3& ea1_t1,
                                                    const Vec3& eb0_t1, const Vec3& eb1_t1, bool apart_at_start)
{
    if (!all_in_range(ea0_t0, ea1_t0, eb0_t0, eb1_t0, ea0_t1, ea1_t1, eb0_t1, eb1_t1)) return {};
    // Endpoints by the query's index: ea0, ea1, eb0, eb1.
    const Vec3 x[4][2] = {{ea0_t0, ea0_t1}, {ea1_t0, ea1_t1}, {eb0_t0, eb0_t1}, {eb1_t0, eb1_t1}};
    for (int k = 0; k < 3; ++k)
        for (int in = 0; in < 4; in += 2) {  // the edge (in, in + 1) lies in the plane
            const double c = x[in][0][k];
            if (x[in][1][k] != c || x[in + 1][0][k] != c || x[in + 1][1][k] != c) continue;
            const int other = 2 - in;
            const int s0 = side_of_plane(x[other][0], x[other][1], k, c, apart_at_start);
            const int s1 = side_of_plane(x[other + 1][0], x[other + 1][1], k, c, apart_at_start);
            // One endpoint of the other edge in the plane, the other on one side.
            int point = -1;
            if (s0 == 0 && (s1 == 1 || s1 == -1)) point = other;
            if (s1 == 0 && (s0 == 1 || s0 == -1)) point = other + 1;
            if (point < 0) continue;
            return point_segment_first_contact(x[point], x[in], x[in + 1], k, static_cast<std::uint8_t>(point),
                                               static_cast<std::uint8_t>(in), static_cast<std::uint8_t>(in + 1));
        }
    return {};
}

FilterVerdict filter_vertex_face(const Vec3& v_t0, const Vec3& f0_t0, const Vec3& f1_t0, const Vec3& f2_t0,
                                 const Vec3& v_t1, const Vec3& f0_t1, const Vec3& f1_t1, const Vec3& f2_t1)
{
    return vertex_face(v_t0, f0_t0, f1_t0, f2_t0, v_t1, f0_t1, f1_t1, f2_t1, Span::closed);
}

FilterVerdict filter_edge_edge(const Vec3& ea0_t0, const Vec3& ea1_t0, const Vec3& eb0_t0, const Vec3& eb1_t0,
                               const Vec3& ea0_t1, const Vec3& ea1_t1, const Vec3& eb0_t1, const Vec3& eb1_t1)
{
    return edge_edge(ea0_t0, ea1_t0, eb0_t0, eb1_t0, ea0_t1, ea1_t1, eb0_t1, eb1_t1, Span::closed);
}

CertifiedContact first_contact_filter_vertex_face(const Vec3& v_t0, const Vec3& f0_t0, const Vec3& f1_t0,
                                                  const Vec3& f2_t0, const Vec3& v_t1, const Vec3& f0_t1,
                                                  const Vec3& f1_t1, const Vec3& f2_t1)
{
    CertifiedContact c;
    const FilterVerdict v = vertex_face(v_t0, f0_t0, f1_t0, f2_t0, v_t1, f0_t1, f1_t1, f2_t1, Span::closed, &c);
    if (v != FilterVerdict::collides) {
        c = CertifiedContact{};
        c.verdict = v;
    }
    return c;
}

CertifiedContact first_contact_filter_edge_edge(const Vec3& ea0_t0, const Vec3& ea1_t0, const Vec3& eb0_t0,
                                                const Vec3& eb1_t0, const Vec3& ea0_t1, const Vec3& ea1_t1,
                                                const Vec3& eb0_t1, const Vec3& eb1_t1)
{
    CertifiedContact c;
    const FilterVerdict v = edge_edge(ea0_t0, ea1_t0, eb0_t0, eb1_t0, ea0_t1, ea1_t1, eb0_t1, eb1_t1, Span::closed, &c);
    if (v != FilterVerdict::collides) {
        c = CertifiedContact{};
        c.verdict = v;
    }
    return c;
}

CoplanarityBound coplanarity_bound_vertex_face(const Vec3& v_t0, const Vec3& f0_t0, const Vec3& f1_t0,
                                               const Vec3& f2_t0, const Vec3& v_t1, const Vec3& f0_t1,
                                               const Vec3& f1_t1, const Vec3& f2_t1)
{
    if (!all_in_range(v_t0, f0_t0, f1_t0, f2_t0, v_t1, f0_t1, f1_t1, f2_t1)) return {};
    const Vec3 e1[2] = {f1_t0 - f0_t0, f1_t1 - f0_t1};
    const Vec3 e2[2] = {f2_t0 - f0_t0, f2_t1 - f0_t1};
    const Vec3 e3[2] = {v_t0 - f0_t0, v_t1 - f0_t1};
    return bound_of(coplanarity(e1, e2, e3));
}

CoplanarityBound coplanarity_bound_edge_edge(const Vec3& ea0_t0, const Vec3& ea1_t0, const Vec3& eb0_t0,
                                             const Vec3& eb1_t0, const Vec3& ea0_t1, const Vec3& ea1_t1,
                                             const Vec3& eb0_t1, const Vec3& eb1_t1)
{
    if (!all_in_range(ea0_t0, ea1_t0, eb0_t0, eb1_t0, ea0_t1, ea1_t1, eb0_t1, eb1_t1)) return {};
    const Vec3 da[2] = {ea1_t0 - ea0_t0, ea1_t1 - ea0_t1};
    const Vec3 db[2] = {eb1_t0 - eb0_t0, eb1_t1 - eb0_t1};
    const Vec3 e[2] = {eb0_t0 - ea0_t0, eb0_t1 - ea0_t1};
    return bound_of(coplanarity(da, db, e));
}

bool apart_before_end_vertex_face(const Vec3& v_t0, const Vec3& f0_t0, const Vec3& f1_t0, const Vec3& f2_t0,
                                  const Vec3& v_t1, const Vec3& f0_t1, const Vec3& f1_t1, const Vec3& f2_t1)
{
    return vertex_face(v_t0, f0_t0, f1_t0, f2_t0, v_t1, f0_t1, f1_t1, f2_t1, Span::open_end) == FilterVerdict::apart;
}

bool apart_before_end_edge_edge(const Vec3& ea0_t0, const Vec3& ea1_t0, const Vec3& eb0_t0, const Vec3& eb1_t0,
                                const Vec3& ea0_t1, const Vec3& ea1_t1, const Vec3& eb0_t1, const Vec3& eb1_t1)
{
    return edge_edge(ea0_t0, ea1_t0, eb0_t0, eb1_t0, ea0_t1, ea1_t1, eb0_t1, eb1_t1, Span::open_end) ==
           FilterVerdict::apart;
}

}  // namespace fixdec::oracle
