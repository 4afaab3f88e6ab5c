#include "oracle/continuous/root_time.hpp"

#include "oracle/continuous/polynomial.hpp"
#include "oracle/continuous/rational_point.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fixdec::oracle {
namespace {

// Double-double: hi + lo, |lo| <= ulp(hi) / 2.
struct DD {
    double hi = 0.0, lo = 0.0;
};

// Error-free transformations (round to nearest, no overflow: |values| far below 1e300).
void two_sum(double a, double b, double& s, double& e)
{
    s = a + b;
    const double bb = s - a;
    e = (a - (s - bb)) + (b - bb);
}

void split(double a, double& h, double& l)
{
    const double c = 134217729.0 * a;  // 2^27 + 1 (Veltkamp)
    h = c - (c - a);
    l = a - h;
}

void two_prod(double a, double b, double& p, double& e)
{
    p = a * b;
    double ah, al, bh, bl;
    split(a, ah, al);
    split(b, bh, bl);
    e = ((ah * bh - p) + ah * bl + al * bh) + al * bl;
}

DD normalized(double s, double e)
{
    DD r;
    r.hi = s + e;
    r.lo = e - (r.hi - s);
    return r;
}

// v * t + c.
DD mul_add(const DD& v, double t, const DD& c)
{
    double p, pe;
    two_prod(v.hi, t, p, pe);
    pe += v.lo * t;
    double s, se;
    two_sum(p, c.hi, s, se);
    se += pe + c.lo;
    return normalized(s, se);
}

DD to_dd(const Rational& x)
{
    DD r;
    r.hi = x.get_d();
    const Rational rest = x - Rational(r.hi);
    r.lo = rest.get_d();
    return normalized(r.hi, r.lo);
}

Polynomial build(const std::array<Vec3, 4>& x_t0, const std::array<Vec3, 4>& x_t1, const RootPolynomial& g)
{
    std::array<PolyVec3, 4> x;
    for (int i = 0; i < 4; ++i) x[i] = linear_trajectory(to_rational(x_t0[i]), to_rational(x_t1[i]));
    const PolyVec3 u = x[g.d[1]] - x[g.d[0]];
    const PolyVec3 v = x[g.d[3]] - x[g.d[2]];
    if (g.dropped_axis < 0) return dot(cross(u, v), x[g.d[5]] - x[g.d[4]]);
    const int a = (g.dropped_axis + 1) % 3, b = (g.dropped_axis + 2) % 3;
    return u[a] * v[b] - u[b] * v[a];
}

class Signs {
public:
    explicit Signs(Polynomial p) : p_(std::move(p))
    {
        for (const Rational& c : p_.coefficients()) {
            c_.push_back(to_dd(c));
            scale_ += std::abs(c_.back().hi);
        }
        bound_ = 1e-28 * scale_;
        exact_only_ = !(scale_ >= 1e-200);
    }
    int at(double t) const
    {
        if (!exact_only_ && !c_.empty()) {
            DD v = c_.back();
            for (std::size_t k = c_.size() - 1; k-- > 0;) v = mul_add(v, t, c_[k]);
            const double value = v.hi + v.lo;
            if (value > bound_) return 1;
            if (value < -bound_) return -1;
        }
        return p_.sign_at(Rational(t));
    }

private:
    Polynomial p_;
    std::vector<DD> c_;
    double scale_ = 0.0, bound_ = 0.0;
    bool exact_only_ = true;
};

}  // namespace

double exact_root_time(const std::array<Vec3, 4>& x_t0, const std::array<Vec3, 4>& x_t1, const RootPolynomial& g,
                       double lo, double hi)
{
    const Signs sign(build(x_t0, x_t1, g));
    const int sign_lo = sign.at(lo);
    if (sign_lo == 0) throw std::logic_error("exact_root_time: a root at the bracket's start");
    // As RealRoot::refine until the width is 2^-53 (lo and hi stay exact dyadic doubles).
    while (hi - lo > 0x1p-53) {
        const double m = 0.5 * (lo + hi);
        const int s = sign.at(m);
        if (s == 0) return m;  // an exact root: RealRoot::approximate gives it
        if (s == sign_lo)
            lo = m;
        else
            hi = m;
    }
    // As RealRoot::approximate: the midpoint, truncated to double, clamped.
    const Rational mid = (Rational(lo) + Rational(hi)) / 2;
    return std::clamp(mid.get_d(), 0.0, 1.0);
}

}  // namespace fixdec::oracle
