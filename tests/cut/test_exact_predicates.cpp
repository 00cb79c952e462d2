// The exact predicates (exact_predicates.h) against determinants computed exactly in 128-bit integers,
// on near-degenerate and exactly degenerate inputs: collinear triples and cocircular fours on lattices at
// large offsets, where the plain floating-point determinant rounds to the wrong sign or to nonzero.

#include <cstdint>
#include <random>

#include <gtest/gtest.h>

#include "../../modules/cut/src/exact_predicates.h"

namespace freecut::detail {
namespace {

// __extension__: a GCC and Clang builtin, outside ISO C++ (-Wpedantic).
__extension__ typedef __int128 Wide;

/// Coordinates are kOffset + k * kStep for integers k, every one exact in double: kOffset = 2^22 has
/// an ulp of 2^-30 = kStep, so the 2^21 integers either side keep the 52-bit significand.
constexpr double kOffset = 0x1p22;
constexpr double kStep = 0x1p-30;
/// Lattice indices stay within +-2^20: differences below 2^21, so lifts below 2^43, crosses below
/// 2^43 and the incircle determinant below 3 * 2^86, inside a 128-bit integer.
constexpr std::int64_t kIndexRange = std::int64_t{1} << 20;

struct LatticePoint {
    std::int64_t i, j;
    [[nodiscard]] glm::dvec2 position() const {
        return {kOffset + static_cast<double>(i) * kStep, kOffset + static_cast<double>(j) * kStep};
    }
};

int sign(Wide value) {
    return value > 0 ? 1 : (value < 0 ? -1 : 0);
}

int orientByIntegers(LatticePoint a, LatticePoint b, LatticePoint c) {
    const Wide acx = a.i - c.i, acy = a.j - c.j, bcx = b.i - c.i, bcy = b.j - c.j;
    return sign(acx * bcy - acy * bcx);
}

int incircleByIntegers(LatticePoint a, LatticePoint b, LatticePoint c, LatticePoint d) {
    const Wide adx = a.i - d.i, ady = a.j - d.j, bdx = b.i - d.i, bdy = b.j - d.j, cdx = c.i - d.i, cdy = c.j - d.j;
    const Wide liftA = adx * adx + ady * ady, liftB = bdx * bdx + bdy * bdy, liftC = cdx * cdx + cdy * cdy;
    return sign(liftA * (bdx * cdy - cdx * bdy) + liftB * (cdx * ady - adx * cdy) + liftC * (adx * bdy - bdx * ady));
}

/// The floating-point determinant with no filter: what the predicates must beat.
double naiveIncircle(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c, glm::dvec2 d) {
    const glm::dvec2 ad = a - d, bd = b - d, cd = c - d;
    return (ad.x * ad.x + ad.y * ad.y) * (bd.x * cd.y - cd.x * bd.y) +
           (bd.x * bd.x + bd.y * bd.y) * (cd.x * ad.y - ad.x * cd.y) +
           (cd.x * cd.x + cd.y * cd.y) * (ad.x * bd.y - bd.x * ad.y);
}

TEST(ExactPredicates, OrientationOfTriplesOnAndNearALineMatchesIntegers) {
    std::mt19937_64 rng(7);
    std::uniform_int_distribution<std::int64_t> index(-kIndexRange / 4, kIndexRange / 4);
    std::uniform_int_distribution<std::int64_t> nudge(-1, 1);
    int zeros = 0;
    for (int trial = 0; trial < 20000; ++trial) {
        // c = a + t (b - a) + a nudge of at most one lattice step: exactly collinear a third of the time.
        const LatticePoint a{index(rng), index(rng)};
        const LatticePoint direction{index(rng) / 4, index(rng) / 4};
        const LatticePoint b{a.i + direction.i, a.j + direction.j};
        const std::int64_t t = trial % 5 - 1;
        const LatticePoint c{a.i + t * direction.i + nudge(rng), a.j + t * direction.j + nudge(rng)};
        const int expected = orientByIntegers(a, b, c);
        zeros += expected == 0 ? 1 : 0;
        ASSERT_EQ(orient2d(a.position(), b.position(), c.position()), expected) << "trial " << trial;
        ASSERT_EQ(orient2dExact(a.position(), b.position(), c.position()), expected) << "trial " << trial;
        ASSERT_EQ(orient2d(b.position(), a.position(), c.position()), -expected) << "trial " << trial;
    }
    EXPECT_GT(zeros, 1000) << "the test must exercise exact collinearity";
}

TEST(ExactPredicates, IncircleOfLatticeRectanglesIsExactlyZeroAndNudgesAreSigned) {
    std::mt19937_64 rng(11);
    std::uniform_int_distribution<std::int64_t> index(-kIndexRange / 2, kIndexRange / 2);
    std::uniform_int_distribution<std::int64_t> nudge(-1, 1);
    int zeros = 0, naiveWrong = 0;
    for (int trial = 0; trial < 20000; ++trial) {
        // The corners of an axis-aligned rectangle are concyclic whatever its sides: the fourth corner,
        // nudged by at most one lattice step, sits on, just inside or just outside the circle.
        const std::int64_t x0 = index(rng), y0 = index(rng);
        const std::int64_t x1 = x0 + 1 + index(rng) / 2 + kIndexRange / 2, y1 = y0 + 1 + index(rng) / 2 + kIndexRange / 2;
        const LatticePoint a{x0, y0}, b{x1, y0}, c{x1, y1};
        const LatticePoint d{x0 + nudge(rng), y1 + nudge(rng)};
        const int expected = incircleByIntegers(a, b, c, d);
        zeros += expected == 0 ? 1 : 0;
        const double naive = naiveIncircle(a.position(), b.position(), c.position(), d.position());
        naiveWrong += (naive > 0 ? 1 : (naive < 0 ? -1 : 0)) != expected ? 1 : 0;
        ASSERT_EQ(incircle(a.position(), b.position(), c.position(), d.position()), expected) << "trial " << trial;
        ASSERT_EQ(incircleExact(a.position(), b.position(), c.position(), d.position()), expected) << "trial " << trial;
        // Swapping two of the circle's points reverses its orientation and the sign.
        ASSERT_EQ(incircle(b.position(), a.position(), c.position(), d.position()), -expected) << "trial " << trial;
    }
    EXPECT_GT(zeros, 1000) << "the test must exercise exact cocircularity";
    EXPECT_GT(naiveWrong, 0) << "the inputs must be hard enough to defeat plain doubles";
}

TEST(ExactPredicates, SquareLatticeCellCentresAtLargeOffsetsAreCocircular) {
    // Cell centres of a square grid, as the caps' Steiner points are, far from the origin and with a
    // spacing that is no power of two: every unit square's four centres are exactly cocircular.
    for (const double offset : {0.0, 1.0e3, 1.0e6, 3.0e7}) {
        constexpr double kSpacing = 0.1;
        for (int i = 0; i < 20; ++i) {
            for (int j = 0; j < 20; ++j) {
                const double x0 = offset + (i + 0.5) * kSpacing, x1 = offset + (i + 1.5) * kSpacing;
                const double y0 = offset + (j + 0.5) * kSpacing, y1 = offset + (j + 1.5) * kSpacing;
                ASSERT_EQ(incircle({x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}), 0) << offset << " " << i << " " << j;
                // The diagonal's midpoint is not a grid point, but a 2-by-2 lattice step along the diagonal is
                // exactly collinear only where the doubles are: check the filter against the exact path.
                const glm::dvec2 far{offset + (i + 2.5) * kSpacing, offset + (j + 2.5) * kSpacing};
                ASSERT_EQ(orient2d({x0, y0}, {x1, y1}, far), orient2dExact({x0, y0}, {x1, y1}, far));
                ASSERT_EQ(incircle({x0, y0}, {x1, y0}, {x1, y1}, far), incircleExact({x0, y0}, {x1, y0}, {x1, y1}, far));
            }
        }
    }
}

TEST(ExactPredicates, FilterAgreesWithExactOnRandomPoints) {
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> coordinate(-1.0, 1.0);
    for (int trial = 0; trial < 20000; ++trial) {
        const glm::dvec2 a{coordinate(rng), coordinate(rng)}, b{coordinate(rng), coordinate(rng)};
        const glm::dvec2 c{coordinate(rng), coordinate(rng)}, d{coordinate(rng), coordinate(rng)};
        ASSERT_EQ(orient2d(a, b, c), orient2dExact(a, b, c));
        ASSERT_EQ(incircle(a, b, c, d), incircleExact(a, b, c, d));
    }
}

TEST(ExactPredicates, TinyAndHugeMagnitudesKeepTheirSign) {
    // Products far below the smallest normal double's square root and far above 1e150 stay exact as long
    // as nothing underflows or overflows: the unit square's circle scaled by 2^-200 and 2^200.
    for (const double scale : {0x1p-200, 1.0, 0x1p200}) {
        const glm::dvec2 a{0, 0}, b{scale, 0}, c{scale, scale}, d{0, scale};
        EXPECT_EQ(incircle(a, b, c, d), 0);
        EXPECT_EQ(incircle(a, b, c, d * 0.5), 1);
        EXPECT_EQ(incircle(a, b, c, d * 2.0), -1);
        EXPECT_EQ(orient2d(a, b, c), 1);
        EXPECT_EQ(orient2d(a, c, c * 3.0), 0);
    }
}

}  // namespace
}  // namespace freecut::detail
