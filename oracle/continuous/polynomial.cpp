#include "oracle/continuous/polynomial.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace fixdec::oracle {

Polynomial::Polynomial(std::vector<Rational> coefficients) : c_(std::move(coefficients)) { trim(); }

Polynomial Polynomial::constant(const Rational& c) { return Polynomial(std::vector<Rational>{c}); }

Polynomial Polynomial::linear(const Rational& c0, const Rational& c1)
{
    return Polynomial(std::vector<Rational>{c0, c1});
}

Polynomial Polynomial::identity() { return linear(0, 1); }

void Polynomial::trim()
{
    while (!c_.empty() && sgn(c_.back()) == 0) c_.pop_back();
}

Rational Polynomial::operator()(const Rational& x) const
{
    Rational r = 0;
    for (auto it = c_.rbegin(); it != c_.rend(); ++it) {
        r *= x;
        r += *it;
    }
    return r;
}

int Polynomial::sign_at(const Rational& x) const { return sgn((*this)(x)); }

Polynomial Polynomial::derivative() const
{
    if (c_.size() <= 1) return {};
    std::vector<Rational> d(c_.size() - 1);
    for (std::size_t k = 1; k < c_.size(); ++k) d[k - 1] = c_[k] * static_cast<unsigned long>(k);
    return Polynomial(std::move(d));
}

Polynomial operator+(const Polynomial& a, const Polynomial& b)
{
    std::vector<Rational> c(std::max(a.c_.size(), b.c_.size()));
    for (std::size_t k = 0; k < a.c_.size(); ++k) c[k] = a.c_[k];
    for (std::size_t k = 0; k < b.c_.size(); ++k) c[k] += b.c_[k];
    return Polynomial(std::move(c));
}

Polynomial operator-(const Polynomial& a)
{
    std::vector<Rational> c(a.c_.size());
    for (std::size_t k = 0; k < a.c_.size(); ++k) c[k] = -a.c_[k];
    return Polynomial(std::move(c));
}

Polynomial operator-(const Polynomial& a, const Polynomial& b)
{
    std::vector<Rational> c(std::max(a.c_.size(), b.c_.size()));
    for (std::size_t k = 0; k < a.c_.size(); ++k) c[k] = a.c_[k];
    for (std::size_t k = 0; k < b.c_.size(); ++k) c[k] -= b.c_[k];
    return Polynomial(std::move(c));
}

Polynomial operator*(const Polynomial& a, const Polynomial& b)
{
    if (a.is_zero() || b.is_zero()) return {};
    std::vector<Rational> c(a.c_.size() + b.c_.size() - 1);
    for (std::size_t i = 0; i < a.c_.size(); ++i) {
        if (sgn(a.c_[i]) == 0) continue;
        for (std::size_t j = 0; j < b.c_.size(); ++j) c[i + j] += a.c_[i] * b.c_[j];
    }
    return Polynomial(std::move(c));
}

void divide(const Polynomial& a, const Polynomial& b, Polynomial& quotient, Polynomial& remainder)
{
    if (b.is_zero()) throw std::invalid_argument("polynomial division by zero");
    std::vector<Rational> r = a.coefficients();
    const std::vector<Rational>& d = b.coefficients();
    const std::size_t db = d.size() - 1;
    if (r.size() < d.size()) {
        quotient = {};
        remainder = a;
        return;
    }
    std::vector<Rational> q(r.size() - db);
    for (std::size_t k = r.size(); k-- > db;) {
        if (sgn(r[k]) == 0) continue;
        const Rational f = r[k] / d[db];
        q[k - db] = f;
        for (std::size_t j = 0; j <= db; ++j) r[k - db + j] -= f * d[j];
    }
    r.resize(db);
    quotient = Polynomial(std::move(q));
    remainder = Polynomial(std::move(r));
}

namespace {
Polynomial monic(const Polynomial& p)
{
    if (p.is_zero()) return p;
    const Rational lead = p.leading();
    std::vector<Rational> c = p.coefficients();
    for (auto& x : c) x /= lead;
    return Polynomial(std::move(c));
}
}  // namespace

Polynomial gcd(const Polynomial& a, const Polynomial& b)
{
    // Euclid with monic normalisation at every step keeps the rational coefficients small.
    Polynomial x = monic(a);
    Polynomial y = monic(b);
    while (!y.is_zero()) {
        Polynomial q, r;
        divide(x, y, q, r);
        x = std::move(y);
        y = monic(r);
    }
    return x;
}

Polynomial squarefree_part(const Polynomial& a)
{
    if (a.degree() <= 0) return monic(a);
    const Polynomial g = gcd(a, a.derivative());
    Polynomial q, r;
    divide(a, g, q, r);
    return monic(q);
}

PolyVec3 linear_trajectory(const RationalPoint& x0, const RationalPoint& x1)
{
    PolyVec3 p;
    for (int k = 0; k < 3; ++k) p[k] = Polynomial::linear(x0[k], x1[k] - x0[k]);
    return p;
}

PolyVec3 operator-(const PolyVec3& a, const PolyVec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }

PolyVec3 cross(const PolyVec3& a, const PolyVec3& b)
{
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

Polynomial dot(const PolyVec3& a, const PolyVec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

bool is_zero(const PolyVec3& a) { return a[0].is_zero() && a[1].is_zero() && a[2].is_zero(); }

}  // namespace fixdec::oracle
