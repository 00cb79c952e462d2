// Filtered exact predicates (exact_predicates.h). An expansion is a sum of doubles, stored from the
// smallest magnitude up, no two of which overlap bitwise; its sign is the sign of its largest (last)
// component. Zero components are dropped as they appear, so inputs whose differences and products are
// exact in double (lattices, small integers) keep every expansion a few components long and the exact
// path cheap. Built with -ffp-contract=off (CMakeLists.txt): a fused multiply-add the compiler chose on
// its own would break the error-free transformations below and change the filters' rounding.

#include "exact_predicates.h"

#include "freecut/cut/assert.h"

#include <cmath>
#include <cstddef>

namespace freecut::detail {
namespace {

/// Second stage of incircle, for differences that are exact (nearby points: Sterbenz): the
/// determinant in double-double (about 106 bits) is off from the exact one by at most about 120 u^2
/// times the permanent (each exact product is split by a fused multiply-add; what is rounded or dropped
/// is a product or sum of terms already of relative size u, and there are about 25 such per lifted term
/// and 50 more in summing the three: a tally in incircleDoubleDouble); doubled for the rounding of the
/// permanent and of the final head + tail. It settles the near-cocircular fours of a rounded lattice
/// (determinant about u times the permanent) without the expansions.
constexpr double kIncircleDoubleDoubleBound = 256.0 * kUnitRoundoff * kUnitRoundoff;

/// Largest expansions built: a difference has 2 components, a product of two m- and n-component
/// expansions at most 2mn, so a lifted length (two products of differences) 16, lift * cross 512 and the
/// incircle determinant (three of those) 1536.
constexpr std::size_t kDifference = 2;
constexpr std::size_t kProductOfDifferences = 2 * (2 * kDifference * kDifference);  // x*y + z*w: 16
constexpr std::size_t kLiftTimesCross = 2 * kProductOfDifferences * kProductOfDifferences;
constexpr std::size_t kIncircleTerms = 3 * kLiftTimesCross;

template <std::size_t Capacity>
struct Expansion {
    double component[Capacity];
    std::size_t size = 0;
    void push(double value) {
        if (value != 0.0) component[size++] = value;
    }
    [[nodiscard]] int sign() const { return size == 0 ? 0 : (component[size - 1] > 0.0 ? 1 : -1); }
};

/// sum + error == a + b exactly (Knuth's two-sum; no condition on the magnitudes).
void twoSum(double a, double b, double& sum, double& error) {
    sum = a + b;
    const double bPart = sum - a;
    const double aPart = sum - bPart;
    error = (a - aPart) + (b - bPart);
}

/// product + error == a * b exactly: the fused multiply-add rounds once, after the exact product.
void twoProduct(double a, double b, double& product, double& error) {
    product = a * b;
    error = std::fma(a, b, -product);
}

/// hi + lo, |lo| about u |hi| or less: a double-double.
struct DoubleDouble {
    double hi, lo;
};

/// x * y - z * w with error <= 3.01 u^2 (|x y| + |z w|): the heads' difference exact by two-sum,
/// the products' exact low parts (fma) and the two-sum's error summed into the tail (two roundings).
DoubleDouble crossDoubleDouble(double x, double y, double z, double w) {
    double p = 0.0, e = 0.0, q = 0.0, f = 0.0, head = 0.0, tail = 0.0;
    twoProduct(x, y, p, e);
    twoProduct(z, w, q, f);
    twoSum(p, -q, head, tail);
    return {head, tail + (e - f)};
}

/// a * b with error <= about 15 u^2 |a| |b| (for tails of relative size <= 2u): the heads' product
/// exact, the cross terms rounded, the tails' product (about 4 u^2) dropped.
DoubleDouble multiplyDoubleDouble(DoubleDouble a, DoubleDouble b) {
    double head = 0.0, error = 0.0;
    twoProduct(a.hi, b.hi, head, error);
    return {head, error + (a.hi * b.lo + a.lo * b.hi)};
}

/// a + b with error <= about u (|a.lo| + |b.lo|) + u^2 |a + b|.
DoubleDouble addDoubleDouble(DoubleDouble a, DoubleDouble b) {
    double head = 0.0, tail = 0.0;
    twoSum(a.hi, b.hi, head, tail);
    return {head, tail + (a.lo + b.lo)};
}

/// a - b as an exact two-component expansion.
Expansion<kDifference> difference(double a, double b) {
    double head = 0.0, tail = 0.0;
    twoSum(a, -b, head, tail);
    Expansion<kDifference> result;
    result.push(tail);
    result.push(head);
    return result;
}

/// e + f, both non-overlapping and sorted by magnitude: merge by magnitude, then carry a running
/// two-sum through the merged sequence, emitting each rounding error as a component (Shewchuk's
/// expansion sum; its output is non-overlapping and sorted again).
template <std::size_t Out, std::size_t A, std::size_t B>
void sum(const Expansion<A>& e, const Expansion<B>& f, Expansion<Out>& out) {
    // Capacities bound the worst case of the caller's arithmetic, not A + B (multiply accumulates).
    FREECUT_ASSERT(e.size + f.size <= Out, "expansion capacity");
    out.size = 0;
    std::size_t i = 0, j = 0;
    const auto next = [&]() {
        if (j == f.size || (i < e.size && std::fabs(e.component[i]) < std::fabs(f.component[j])))
            return e.component[i++];
        return f.component[j++];
    };
    const std::size_t total = e.size + f.size;
    if (total == 0) return;
    double running = next();
    for (std::size_t k = 1; k < total; ++k) {
        double carry = 0.0, error = 0.0;
        twoSum(running, next(), carry, error);
        out.push(error);
        running = carry;
    }
    out.push(running);
}

/// e * b: each component's exact product, its low part emitted, its high part summed into the running
/// total (Shewchuk's scale-expansion).
template <std::size_t Out, std::size_t A>
void scale(const Expansion<A>& e, double b, Expansion<Out>& out) {
    static_assert(Out >= 2 * A);
    out.size = 0;
    if (e.size == 0 || b == 0.0) return;
    double running = 0.0, low = 0.0;
    twoProduct(e.component[0], b, running, low);
    out.push(low);
    for (std::size_t k = 1; k < e.size; ++k) {
        double high = 0.0;
        twoProduct(e.component[k], b, high, low);
        double partial = 0.0, error = 0.0;
        twoSum(running, low, partial, error);
        out.push(error);
        twoSum(high, partial, running, error);
        out.push(error);
    }
    out.push(running);
}

/// e * f: the sum of e scaled by each component of f.
template <std::size_t Out, std::size_t A, std::size_t B>
void multiply(const Expansion<A>& e, const Expansion<B>& f, Expansion<Out>& out) {
    static_assert(Out >= 2 * A * B);
    out.size = 0;
    Expansion<2 * A> scaled;
    Expansion<Out> accumulated;
    for (std::size_t k = 0; k < f.size; ++k) {
        scale(e, f.component[k], scaled);
        sum(out, scaled, accumulated);
        // Copy only the live components: the capacity is sized for the worst case.
        for (std::size_t c = 0; c < accumulated.size; ++c) out.component[c] = accumulated.component[c];
        out.size = accumulated.size;
    }
}

/// x * y - z * w, exactly, for two-component x, y, z, w.
Expansion<kProductOfDifferences> crossTerm(const Expansion<kDifference>& x, const Expansion<kDifference>& y,
                                           const Expansion<kDifference>& z, const Expansion<kDifference>& w) {
    Expansion<kProductOfDifferences / 2> xy, zw;
    multiply(x, y, xy);
    multiply(z, w, zw);
    for (std::size_t k = 0; k < zw.size; ++k) zw.component[k] = -zw.component[k];
    Expansion<kProductOfDifferences> result;
    sum(xy, zw, result);
    return result;
}

/// Three points on one horizontal or vertical line: collinear, with no arithmetic.
bool onOneAxisLine(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
    return (a.x == b.x && b.x == c.x) || (a.y == b.y && b.y == c.y);
}

/// The x coordinates of the four points pair up, and so do the y coordinates: then the points are the
/// corners of an axis-aligned rectangle (concyclic), or two of them coincide, or all lie on one line;
/// the incircle determinant is exactly 0 in every case. The caps' Steiner points are cell centres of
/// an axis-aligned grid whose rows and columns share coordinates bit for bit, so this answers their
/// frequent cocircular fours without the expansions.
bool pairedCoordinates(double a, double b, double c, double d) {
    return (a == b && c == d) || (a == c && b == d) || (a == d && b == c);
}

/// Sign of the incircle determinant of exact differences to d, when the double-double value clears
/// kIncircleDoubleDoubleBound times the permanent; 2 when it does not (the caller goes exact).
int incircleDoubleDouble(double adx, double ady, double bdx, double bdy, double cdx, double cdy, double permanent) {
    const auto lift = [](double x, double y) { return crossDoubleDouble(x, x, -y, y); };
    const DoubleDouble termA = multiplyDoubleDouble(lift(adx, ady), crossDoubleDouble(bdx, cdy, cdx, bdy));
    const DoubleDouble termB = multiplyDoubleDouble(lift(bdx, bdy), crossDoubleDouble(cdx, ady, adx, cdy));
    const DoubleDouble termC = multiplyDoubleDouble(lift(cdx, cdy), crossDoubleDouble(adx, bdy, bdx, ady));
    const DoubleDouble det = addDoubleDouble(addDoubleDouble(termA, termB), termC);
    const double value = det.hi + det.lo;
    const double bound = kIncircleDoubleDoubleBound * permanent;
    if (value > bound) return 1;
    if (-value > bound) return -1;
    return 2;
}

/// a - b is exact in double.
bool exactDifference(double a, double b) {
    double head = 0.0, tail = 0.0;
    twoSum(a, -b, head, tail);
    return tail == 0.0;
}

}  // namespace

int orient2dExact(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
    const auto acx = difference(a.x, c.x), acy = difference(a.y, c.y);
    const auto bcx = difference(b.x, c.x), bcy = difference(b.y, c.y);
    return crossTerm(acx, bcy, acy, bcx).sign();
}

int incircleExact(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c, const glm::dvec2& d) {
    const auto adx = difference(a.x, d.x), ady = difference(a.y, d.y);
    const auto bdx = difference(b.x, d.x), bdy = difference(b.y, d.y);
    const auto cdx = difference(c.x, d.x), cdy = difference(c.y, d.y);
    // lift(p) = |p - d|^2 as x*x - (-y)*y, so crossTerm serves both.
    const auto negate = [](Expansion<kDifference> e) {
        for (std::size_t k = 0; k < e.size; ++k) e.component[k] = -e.component[k];
        return e;
    };
    const auto lift = [&](const Expansion<kDifference>& x, const Expansion<kDifference>& y) {
        return crossTerm(x, x, negate(y), y);
    };
    Expansion<kLiftTimesCross> termA, termB, termC;
    multiply(lift(adx, ady), crossTerm(bdx, cdy, cdx, bdy), termA);
    multiply(lift(bdx, bdy), crossTerm(cdx, ady, adx, cdy), termB);
    multiply(lift(cdx, cdy), crossTerm(adx, bdy, bdx, ady), termC);
    Expansion<2 * kLiftTimesCross> partial;
    sum(termA, termB, partial);
    Expansion<kIncircleTerms> total;
    sum(partial, termC, total);
    return total.sign();
}

int orient2dAdaptive(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
    if (onOneAxisLine(a, b, c)) return 0;
    return orient2dExact(a, b, c);
}

int incircleAdaptive(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c, const glm::dvec2& d,
                     double permanent) {
    if (pairedCoordinates(a.x, b.x, c.x, d.x) && pairedCoordinates(a.y, b.y, c.y, d.y)) return 0;
    if (exactDifference(a.x, d.x) && exactDifference(a.y, d.y) && exactDifference(b.x, d.x) &&
        exactDifference(b.y, d.y) && exactDifference(c.x, d.x) && exactDifference(c.y, d.y)) {
        const int sign = incircleDoubleDouble(a.x - d.x, a.y - d.y, b.x - d.x, b.y - d.y, c.x - d.x, c.y - d.y, permanent);
        if (sign != 2) return sign;
    }
    return incircleExact(a, b, c, d);
}

}  // namespace freecut::detail
