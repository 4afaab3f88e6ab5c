#include "oracle/continuous/real_root.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace fixdec::oracle {
namespace {

// Sign of p over the whole rational interval [lo, hi] (0 <= lo <= hi): +1 or -1 when the exact
// interval Horner enclosure excludes 0, 0 when it does not (undecided, not "p = 0").
int enclosure_sign(const Polynomial& p, const Rational& lo, const Rational& hi)
{
    const auto& c = p.coefficients();
    if (c.empty()) return 0;
    Rational a = c.back();
    Rational b = c.back();
    for (std::size_t k = c.size() - 1; k-- > 0;) {
        // [a, b] * [lo, hi] for lo >= 0: the extremes come from these corners.
        Rational na = sgn(a) >= 0 ? Rational(a * lo) : Rational(a * hi);
        Rational nb = sgn(b) >= 0 ? Rational(b * hi) : Rational(b * lo);
        a = na + c[k];
        b = nb + c[k];
    }
    if (sgn(a) > 0) return 1;
    if (sgn(b) < 0) return -1;
    return 0;
}

// Standard Sturm sequence of a squarefree polynomial.
std::vector<Polynomial> sturm_sequence(const Polynomial& g)
{
    std::vector<Polynomial> s{g, g.derivative()};
    while (!s.back().is_zero()) {
        Polynomial q, r;
        divide(s[s.size() - 2], s.back(), q, r);
        s.push_back(-r);
    }
    s.pop_back();
    return s;
}

int sign_variations(const std::vector<Polynomial>& s, const Rational& x)
{
    int v = 0;
    int last = 0;
    for (const auto& p : s) {
        const int sg = p.sign_at(x);
        if (sg == 0) continue;
        if (last != 0 && sg != last) ++v;
        last = sg;
    }
    return v;
}

}  // namespace

RealRoot RealRoot::exact(const Rational& value)
{
    RealRoot r;
    r.lo_ = value;
    r.hi_ = value;
    r.exact_ = true;
    return r;
}

RealRoot::RealRoot(Polynomial g, Rational lower, Rational upper)
    : g_(std::move(g)), lo_(std::move(lower)), hi_(std::move(upper))
{
    sign_lo_ = g_.sign_at(lo_);
}

void RealRoot::refine()
{
    if (exact_) return;
    Rational m = (lo_ + hi_) / 2;
    const int s = g_.sign_at(m);
    if (s == 0) {
        lo_ = m;
        hi_ = m;
        exact_ = true;
    } else if (s == sign_lo_) {
        lo_ = std::move(m);
    } else {
        hi_ = std::move(m);
    }
}

int RealRoot::sign_of(const Polynomial& h)
{
    if (h.is_zero()) return 0;
    if (exact_) return h.sign_at(lo_);
    if (const int s = enclosure_sign(h, lo_, hi_); s != 0) return s;
    // h vanishes at the root iff gcd(g, h) does; that gcd divides g, so it has at most this one
    // root in (lo, hi), a simple one, which shows as a sign change.
    const Polynomial d = gcd(g_, h);
    if (d.degree() >= 1 && d.sign_at(lo_) * d.sign_at(hi_) < 0) return 0;
    // h(root) != 0, so the enclosure excludes 0 once the interval is small enough.
    for (;;) {
        refine();
        if (exact_) return h.sign_at(lo_);
        if (const int s = enclosure_sign(h, lo_, hi_); s != 0) return s;
    }
}

double RealRoot::approximate()
{
    Rational width = hi_ - lo_;
    // 2^-53 absolute width is below the spacing of doubles near 1 and enough for a time value.
    Rational limit(1);
    mpq_div_2exp(limit.get_mpq_t(), limit.get_mpq_t(), 53);
    while (!exact_ && width > limit) {
        refine();
        width = hi_ - lo_;
    }
    const Rational mid = (lo_ + hi_) / 2;
    return std::clamp(mid.get_d(), 0.0, 1.0);
}

std::vector<RealRoot> roots_in_unit_interval(const Polynomial& p)
{
    if (p.is_zero()) throw std::invalid_argument("roots of the zero polynomial");
    std::vector<RealRoot> roots;
    Polynomial g = squarefree_part(p);
    if (g.degree() < 1) return roots;
    // Roots at the ends are found exactly and divided out, so that the Sturm counts below run
    // between non-roots.
    const Rational zero(0), one(1);
    Polynomial q, r;
    if (g.sign_at(zero) == 0) {
        roots.push_back(RealRoot::exact(zero));
        divide(g, Polynomial::identity(), q, r);
        g = q;
    }
    bool root_at_one = false;
    if (g.degree() >= 1 && g.sign_at(one) == 0) {
        root_at_one = true;
        divide(g, Polynomial::linear(-1, 1), q, r);
        g = q;
    }
    if (g.degree() >= 1) {
        const std::vector<Polynomial> s = sturm_sequence(g);
        struct Span {
            Rational lo, hi;
            int vlo, vhi;
        };
        std::vector<Span> todo{{zero, one, sign_variations(s, zero), sign_variations(s, one)}};
        std::vector<RealRoot> inner;
        while (!todo.empty()) {
            Span sp = std::move(todo.back());
            todo.pop_back();
            const int count = sp.vlo - sp.vhi;
            if (count <= 0) continue;
            if (count == 1) {
                inner.emplace_back(g, sp.lo, sp.hi);
                continue;
            }
            Rational m = (sp.lo + sp.hi) / 2;
            if (g.sign_at(m) != 0) {
                const int vm = sign_variations(s, m);
                todo.push_back({sp.lo, m, sp.vlo, vm});
                todo.push_back({m, sp.hi, vm, sp.vhi});
                continue;
            }
            // m is an exact root: step aside to non-roots m -/+ delta that leave only m between them.
            inner.push_back(RealRoot::exact(m));
            Rational delta = (sp.hi - sp.lo) / 4;
            for (;;) {
                const Rational a = m - delta;
                const Rational b = m + delta;
                if (g.sign_at(a) != 0 && g.sign_at(b) != 0) {
                    const int va = sign_variations(s, a);
                    const int vb = sign_variations(s, b);
                    if (va - vb == 1) {
                        todo.push_back({sp.lo, a, sp.vlo, va});
                        todo.push_back({b, sp.hi, vb, sp.vhi});
                        break;
                    }
                }
                delta /= 2;
            }
        }
        std::sort(inner.begin(), inner.end(),
                  [](const RealRoot& x, const RealRoot& y) { return x.lower() < y.lower(); });
        for (auto& x : inner) roots.push_back(std::move(x));
    }
    if (root_at_one) roots.push_back(RealRoot::exact(one));
    return roots;
}

}  // namespace fixdec::oracle
