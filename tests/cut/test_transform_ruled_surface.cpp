// transformRuledSurface: the mapped surface is the map of the surface, point
// for point at the same (u, v), for cones and cylinders under an affine map
// with non-uniform scale, rotation and translation.

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "freecut/cut/ruled_surface.h"

namespace freecut {
namespace {

/// Points of magnitude ~10 computed by two formulas agree to ~100 ulps.
constexpr double kRelativeTolerance = 1e-12;

glm::dmat4 nonUniformAffine() {
    const glm::dmat4 translate = glm::translate(glm::dmat4(1.0), glm::dvec3(1.5, -2.0, 0.75));
    const glm::dmat4 rotate = glm::mat4_cast(glm::angleAxis(0.7, glm::normalize(glm::dvec3(1.0, 2.0, -0.5))));
    const glm::dmat4 scale = glm::scale(glm::dmat4(1.0), glm::dvec3(2.5, 0.4, 1.3));
    return translate * rotate * scale;
}

BSpline wavyCurve() {
    return makeUniformBSpline(
        {{-1.0, 0.2, 0.0}, {-0.4, 0.6, 0.1}, {0.1, -0.3, -0.2}, {0.6, 0.4, 0.0}, {1.1, 0.0, 0.3}});
}

glm::dvec3 apply(const glm::dmat4& affine, const glm::dvec3& p) {
    return glm::dvec3(affine * glm::dvec4(p, 1.0));
}

void expectMappedPointwise(const RuledSurface& surface, const glm::dmat4& affine) {
    const RuledSurface mapped = transformRuledSurface(surface, affine);
    ASSERT_EQ(mapped.kind, surface.kind);
    const glm::dmat3 normalMap = glm::transpose(glm::inverse(glm::dmat3(affine)));
    for (int i = 0; i <= 20; ++i) {
        for (int j = 0; j <= 8; ++j) {
            const double u = i / 20.0;
            const double v = surface.kind == SurfaceKind::Cone ? 0.25 + 0.5 * j : -2.0 + 0.5 * j;
            const glm::dvec3 expected = apply(affine, surface.point(u, v));
            const glm::dvec3 actual = mapped.point(u, v);
            EXPECT_LE(glm::length(actual - expected), kRelativeTolerance * (1.0 + glm::length(expected)))
                << "u=" << u << " v=" << v;
            // Normals map by the inverse transpose (up to length).
            const glm::dvec3 expectedNormal = glm::normalize(normalMap * surface.normal(u, v));
            const glm::dvec3 actualNormal = glm::normalize(mapped.normal(u, v));
            EXPECT_GT(glm::dot(expectedNormal, actualNormal), 1.0 - 1e-9) << "u=" << u << " v=" << v;
        }
    }
}

TEST(TransformRuledSurface, ConeUnderNonUniformScaleMapsPointwise) {
    expectMappedPointwise(makeCone(wavyCurve(), {0.2, 0.1, 3.0}), nonUniformAffine());
}

TEST(TransformRuledSurface, CylinderUnderNonUniformScaleMapsPointwise) {
    expectMappedPointwise(makeCylinder(wavyCurve(), {0.1, -0.2, -1.0}), nonUniformAffine());
}

TEST(TransformRuledSurface, InverseMapRestoresTheSurface) {
    const RuledSurface cone = makeCone(wavyCurve(), {0.2, 0.1, 3.0});
    const glm::dmat4 affine = nonUniformAffine();
    const RuledSurface back = transformRuledSurface(transformRuledSurface(cone, affine), glm::inverse(affine));
    ASSERT_EQ(back.curve.control.size(), cone.curve.control.size());
    for (std::size_t i = 0; i < cone.curve.control.size(); ++i) {
        EXPECT_LE(glm::length(back.curve.control[i] - cone.curve.control[i]), 1e-12);
    }
    EXPECT_LE(glm::length(back.apex - cone.apex), 1e-12);
    EXPECT_EQ(back.spans.size(), cone.spans.size());
}

}  // namespace
}  // namespace freecut
