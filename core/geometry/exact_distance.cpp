#include "core/geometry/exact_distance.hpp"

#include <array>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <limits>

namespace fixdec {

namespace {

__extension__ typedef unsigned __int128 Uint128;  // GCC/Clang extension; __extension__ keeps -Wpedantic quiet

struct TwoTerms {
    double hi;
    double lo;
};

// Knuth's two-sum: hi + lo == a + b exactly when hi does not overflow (also in the subnormal
// range, where every addition error is representable).
inline TwoTerms two_sum(double a, double b)
{
    const double s = a + b;
    const double bv = s - a;
    const double av = s - bv;
    return {s, (a - av) + (b - bv)};
}

// fma two-product: hi + lo == a * b exactly when the product neither overflows nor falls below
// the range where its rounding error is representable (exponent sum >= -970, Boldo-Muller).
inline TwoTerms two_product(double a, double b)
{
    const double p = a * b;
    return {p, std::fma(a, b, -p)};
}

// A nonoverlapping expansion with components in increasing magnitude (Shewchuk 1997), zeros
// eliminated. Its sign is the sign of its largest component.
class Expansion {
public:
    // Grow-Expansion: adds one double exactly.
    void add(double b)
    {
        if (b == 0.0) return;
        double q = b;
        int out = 0;
        for (int i = 0; i < m_size; ++i) {
            const TwoTerms t = two_sum(q, m_c[i]);
            q = t.hi;
            if (t.lo != 0.0) m_c[out++] = t.lo;
        }
        if (q != 0.0) m_c[out++] = q;
        m_size = out;
    }
    void add(TwoTerms t)
    {
        add(t.lo);
        add(t.hi);
    }
    int sign() const
    {
        if (m_size == 0) return 0;
        return m_c[m_size - 1] > 0.0 ? 1 : -1;
    }

private:
    // 20 input terms can produce at most 20 nonzero components.
    std::array<double, 24> m_c{};
    int m_size = 0;
};

// Every nonzero scaled operand must lie in [2^-485, 2^2): products then have exponent sums
// >= -970 (exact two-products) and the 20-term sum stays far below overflow.
constexpr double kExpansionMinMagnitude = 0x1p-485;

bool expansion_safe(double original, double scaled)
{
    if (original == 0.0) return true;
    return std::fabs(scaled) >= kExpansionMinMagnitude;
}

// Unsigned big integer, little-endian 64-bit limbs, large enough for the square of any difference
// of finite doubles expressed on their common binary grid (see compare_distance_integer).
class BigUnsigned {
public:
    static constexpr int kLimbs = 72;

    static BigUnsigned shifted(std::uint64_t m, int shift)
    {
        BigUnsigned v;
        if (m == 0) return v;
        const int limb = shift / 64;
        const int bit = shift % 64;
        v.m_w[limb] = m << bit;
        if (bit != 0) v.m_w[limb + 1] = m >> (64 - bit);
        v.m_n = limb + 2;
        v.trim();
        return v;
    }

    friend int compare(const BigUnsigned& a, const BigUnsigned& b)
    {
        if (a.m_n != b.m_n) return a.m_n < b.m_n ? -1 : 1;
        for (int i = a.m_n - 1; i >= 0; --i)
            if (a.m_w[i] != b.m_w[i]) return a.m_w[i] < b.m_w[i] ? -1 : 1;
        return 0;
    }

    friend BigUnsigned add(const BigUnsigned& a, const BigUnsigned& b)
    {
        BigUnsigned s;
        const int n = a.m_n > b.m_n ? a.m_n : b.m_n;
        Uint128 carry = 0;
        for (int i = 0; i < n; ++i) {
            carry += static_cast<Uint128>(a.m_w[i]) + b.m_w[i];
            s.m_w[i] = static_cast<std::uint64_t>(carry);
            carry >>= 64;
        }
        s.m_n = n;
        if (carry != 0) s.m_w[s.m_n++] = static_cast<std::uint64_t>(carry);
        return s;
    }

    // a - b, requires a >= b.
    friend BigUnsigned subtract(const BigUnsigned& a, const BigUnsigned& b)
    {
        BigUnsigned d;
        std::uint64_t borrow = 0;
        for (int i = 0; i < a.m_n; ++i) {
            const std::uint64_t bi = b.m_w[i];
            const std::uint64_t t = a.m_w[i] - bi - borrow;
            borrow = (a.m_w[i] < bi || (a.m_w[i] == bi && borrow)) ? 1 : 0;
            d.m_w[i] = t;
        }
        d.m_n = a.m_n;
        d.trim();
        return d;
    }

    friend BigUnsigned multiply(const BigUnsigned& a, const BigUnsigned& b)
    {
        BigUnsigned p;
        if (a.m_n == 0 || b.m_n == 0) return p;
        for (int i = 0; i < a.m_n; ++i) {
            Uint128 carry = 0;
            for (int j = 0; j < b.m_n; ++j) {
                carry += static_cast<Uint128>(a.m_w[i]) * b.m_w[j] + p.m_w[i + j];
                p.m_w[i + j] = static_cast<std::uint64_t>(carry);
                carry >>= 64;
            }
            p.m_w[i + b.m_n] = static_cast<std::uint64_t>(carry);
        }
        p.m_n = a.m_n + b.m_n;
        p.trim();
        return p;
    }

private:
    void trim()
    {
        while (m_n > 0 && m_w[m_n - 1] == 0) --m_n;
    }
    std::array<std::uint64_t, kLimbs> m_w{};
    int m_n = 0;
};

// A finite double as sign * m * 2^e with an integer m < 2^53.
struct BinaryValue {
    bool negative = false;
    std::uint64_t m = 0;
    int e = 0;
};

BinaryValue decompose(double x)
{
    BinaryValue v;
    if (x == 0.0) return v;
    int ex = 0;
    const double f = std::frexp(std::fabs(x), &ex);  // f in [0.5, 1), exact
    v.negative = x < 0.0;
    v.m = static_cast<std::uint64_t>(std::ldexp(f, 53));  // integer: f has at most 53 bits
    v.e = ex - 53;
    return v;
}

}  // namespace

namespace detail {

int compare_distance_expansion(const Vec3& a, const Vec3& b, double r)
{
    // 2Sum is free of spurious intermediate overflow below 2^1020 (Boldo, Graillat, Muller).
    constexpr double kMaxInput = 0x1p+1020;
    std::array<TwoTerms, 3> d{};
    double top = r;
    for (int i = 0; i < 3; ++i) {
        if (std::fabs(a[i]) >= kMaxInput || std::fabs(b[i]) >= kMaxInput) return 2;
        d[i] = two_sum(a[i], -b[i]);
        top = std::fmax(top, std::fabs(d[i].hi));
    }
    // Exact power-of-two rescaling so the largest of |hi_i| and r lies in [1, 2); any operand that
    // would lose bits (become subnormal) fails expansion_safe and sends the input to step 3.
    const int shift = -std::ilogb(top);
    const double rs = std::ldexp(r, shift);
    if (!expansion_safe(r, rs)) return 2;
    Expansion sum;
    for (int i = 0; i < 3; ++i) {
        const double hs = std::ldexp(d[i].hi, shift);
        const double ls = std::ldexp(d[i].lo, shift);
        if (!expansion_safe(d[i].hi, hs) || !expansion_safe(d[i].lo, ls)) return 2;
        // (h + l)^2 = h^2 + 2hl + l^2, each product split exactly into two doubles.
        sum.add(two_product(hs, hs));
        sum.add(two_product(2.0 * hs, ls));
        sum.add(two_product(ls, ls));
    }
    const TwoTerms rr = two_product(rs, rs);
    sum.add(-rr.lo);
    sum.add(-rr.hi);
    return sum.sign();
}

int compare_distance_integer(const Vec3& a, const Vec3& b, double r)
{
    // Every finite double is an integer multiple of 2^E for the smallest exponent E among the
    // seven inputs; on that grid the squared distance and r^2 are integers below 2^4400.
    std::array<BinaryValue, 7> v{};
    for (int i = 0; i < 3; ++i) {
        v[2 * i] = decompose(a[i]);
        v[2 * i + 1] = decompose(b[i]);
    }
    v[6] = decompose(r);
    int e_min = std::numeric_limits<int>::max();
    for (const BinaryValue& x : v)
        if (x.m != 0 && x.e < e_min) e_min = x.e;
    if (e_min == std::numeric_limits<int>::max()) return 0;  // unreachable for r > 0
    auto magnitude = [&](const BinaryValue& x) { return BigUnsigned::shifted(x.m, x.e - e_min); };

    BigUnsigned s;
    for (int i = 0; i < 3; ++i) {
        const BinaryValue& ai = v[2 * i];
        const BinaryValue& bi = v[2 * i + 1];
        const BigUnsigned ma = magnitude(ai);
        const BigUnsigned mb = magnitude(bi);
        // |a - b| from sign-magnitude operands.
        BigUnsigned diff;
        if (ai.negative != bi.negative && ai.m != 0 && bi.m != 0)
            diff = add(ma, mb);
        else
            diff = compare(ma, mb) >= 0 ? subtract(ma, mb) : subtract(mb, ma);
        s = add(s, multiply(diff, diff));
    }
    const BigUnsigned mr = magnitude(v[6]);
    return compare(s, multiply(mr, mr));
}

int compare_distance_exact(const Vec3& a, const Vec3& b, double r)
{
    if (std::isnan(r)) return 1;
    for (int i = 0; i < 3; ++i)
        if (!std::isfinite(a[i]) || !std::isfinite(b[i])) return 1;
    if (r == std::numeric_limits<double>::infinity()) return -1;
    if (r < 0.0) return 1;
    if (r == 0.0) return (a.array() == b.array()).all() ? 0 : 1;
    const int fast = compare_distance_expansion(a, b, r);
    if (fast != 2) return fast;
    return compare_distance_integer(a, b, r);
}

}  // namespace detail

double distance(const Vec3& a, const Vec3& b)
{
    constexpr double kMax = std::numeric_limits<double>::max();
    for (int i = 0; i < 3; ++i)
        if (!std::isfinite(a[i]) || !std::isfinite(b[i])) return kMax;
    // Halving keeps the differences finite (it can only lose bits of subnormal components, which
    // are far below the rounding of a distance above 2^1000); hypot has no intermediate overflow
    // or underflow.
    bool huge = false;
    for (int i = 0; i < 3; ++i) huge = huge || std::fabs(a[i]) > 0x1p+1000 || std::fabs(b[i]) > 0x1p+1000;
    const double f = huge ? 0.5 : 1.0;
    const double d = std::hypot(f * a.x() - f * b.x(), f * a.y() - f * b.y(), f * a.z() - f * b.z());
    if (!huge) return d;
    return d > kMax / 2.0 ? kMax : 2.0 * d;
}

}  // namespace fixdec
