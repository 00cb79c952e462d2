// Mass properties against closed forms: exact polyhedra to 1e-9 relative, the
// tessellated sphere and torus within bounds that follow from their geometry.

#include <gtest/gtest.h>

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <numbers>

#include "freecut/engine/mass_properties.h"
#include "primitives.h"

namespace freecut::engine {
namespace {

constexpr double kExactRelative = 1e-9;
constexpr double kPi = std::numbers::pi;

void expectNear(double actual, double expected, double relative, const char* what) {
    EXPECT_NEAR(actual, expected, relative * std::abs(expected)) << what;
}

Mesh transformed(Mesh mesh, const glm::dmat4& affine) {
    for (glm::dvec3& p : mesh.positions) p = glm::dvec3(affine * glm::dvec4(p, 1.0));
    return mesh;
}

TEST(MassProperties, UnitCubeIsExact) {
    const MassProperties m = computeMassProperties(test::makeBox({0, 0, 0}, {1, 1, 1}, 3), 2.0);
    expectNear(m.volume, 1.0, kExactRelative, "volume");
    expectNear(m.mass, 2.0, kExactRelative, "mass");
    for (int axis = 0; axis < 3; ++axis) {
        expectNear(m.centroid[axis], 0.5, kExactRelative, "centroid");
        expectNear(m.inertia[axis][axis], 2.0 / 6.0, kExactRelative, "moment (m (a^2 + b^2) / 12)");
        EXPECT_NEAR(m.inertia[axis][(axis + 1) % 3], 0.0, 1e-12) << "product of inertia";
    }
}

TEST(MassProperties, RotatedFarAwayBoxHasItsPrincipalMoments) {
    const glm::dvec3 size(3.0, 1.0, 0.5);
    const glm::dmat4 pose = glm::translate(glm::dmat4(1.0), glm::dvec3(1000.0, -250.0, 40.0)) *
                            glm::mat4_cast(glm::angleAxis(0.9, glm::normalize(glm::dvec3(1.0, -2.0, 0.5))));
    const MassProperties m = computeMassProperties(transformed(test::makeBox(-0.5 * size, 0.5 * size, 2), pose));
    const double volume = size.x * size.y * size.z;
    expectNear(m.volume, volume, kExactRelative, "volume");
    EXPECT_LE(glm::length(m.centroid - glm::dvec3(pose[3])), 1e-9 * 1000.0) << "centroid far from the origin";
    const PrincipalAxes axes = principalAxes(m.inertia);
    const glm::dvec3 expected = volume / 12.0 *
                                glm::dvec3(size.y * size.y + size.z * size.z, size.x * size.x + size.z * size.z,
                                           size.x * size.x + size.y * size.y);
    // Moments come out in some order; match each expected one to the closest.
    for (int i = 0; i < 3; ++i) {
        double best = 1e300;
        for (int j = 0; j < 3; ++j) best = std::min(best, std::abs(axes.moments[j] - expected[i]));
        EXPECT_LE(best, kExactRelative * expected[i]) << "moment " << i;
    }
    const glm::dmat3 rebuilt = axes.axes *
                               glm::dmat3(glm::dvec3(axes.moments.x, 0, 0), glm::dvec3(0, axes.moments.y, 0),
                                          glm::dvec3(0, 0, axes.moments.z)) *
                               glm::transpose(axes.axes);
    for (int c = 0; c < 3; ++c) {
        for (int r = 0; r < 3; ++r) EXPECT_NEAR(rebuilt[c][r], m.inertia[c][r], 1e-12 * expected.x);
    }
    EXPECT_NEAR(glm::determinant(axes.axes), 1.0, 1e-12) << "the axes are a rotation";
}

TEST(MassProperties, IcosphereLiesBetweenItsInscribedAndCircumscribedBalls) {
    const double radius = 1.5;
    const Mesh sphere = test::makeIcosphere(radius, 4);
    // The polyhedron contains the ball through its face planes' nearest points and lies in the ball
    // through its vertices; volume and moments (integrals of non-negative functions) are bracketed.
    double inner = radius;
    for (std::size_t t = 0; t < sphere.triangleCount(); ++t) {
        const glm::dvec3 a = sphere.positions[sphere.indices[3 * t]];
        const glm::dvec3 n = glm::normalize(glm::cross(sphere.positions[sphere.indices[3 * t + 1]] - a,
                                                       sphere.positions[sphere.indices[3 * t + 2]] - a));
        inner = std::min(inner, glm::dot(a, n));
    }
    const MassProperties m = computeMassProperties(sphere);
    auto ballVolume = [](double r) { return 4.0 / 3.0 * kPi * r * r * r; };
    auto ballMoment = [](double r) { return 8.0 / 15.0 * kPi * std::pow(r, 5.0); };
    EXPECT_GT(m.volume, ballVolume(inner));
    EXPECT_LT(m.volume, ballVolume(radius));
    EXPECT_LE(glm::length(m.centroid), 1e-12);
    for (int axis = 0; axis < 3; ++axis) {
        EXPECT_GT(m.inertia[axis][axis], ballMoment(inner));
        EXPECT_LT(m.inertia[axis][axis], ballMoment(radius));
        EXPECT_NEAR(m.inertia[axis][(axis + 1) % 3], 0.0, 1e-3 * ballMoment(radius)) << "near-isotropic";
    }
}

TEST(MassProperties, TorusMatchesTheTessellatedAndTheSmoothClosedForms) {
    const double major = 2.0, minor = 0.5;
    const int nu = 96, nv = 48;
    const MassProperties m = computeMassProperties(test::makeTorus(major, minor, nu, nv), 3.0);
    // Each of the nu wedges is {(u, w, z): (u / cos a, z) in P, |w| <= u tan a}, a = pi / nu, with P
    // the regular nv-gon cross-section: volume sin(2a) * area(P) * R exactly.
    const double polygonArea = 0.5 * nv * minor * minor * std::sin(2.0 * kPi / nv);
    const double tessellatedVolume = nu * std::sin(2.0 * kPi / nu) * polygonArea * major;
    expectNear(m.volume, tessellatedVolume, kExactRelative, "volume of the tessellated torus");
    EXPECT_LE(glm::length(m.centroid), 1e-12);
    // Moments: the smooth torus's, within the tessellation's relative error (chord sagitta, ~(2 pi / n)^2 / 8).
    const double smoothMass = 3.0 * 2.0 * kPi * kPi * major * minor * minor;
    const double izz = smoothMass * (major * major + 0.75 * minor * minor);
    const double ixx = smoothMass * (0.5 * major * major + 0.625 * minor * minor);
    const double tessellationError = std::pow(2.0 * kPi / nv, 2.0) / 2.0 + std::pow(2.0 * kPi / nu, 2.0) / 2.0;
    expectNear(m.inertia[2][2], izz, tessellationError, "Izz");
    expectNear(m.inertia[0][0], ixx, tessellationError, "Ixx");
    expectNear(m.inertia[1][1], ixx, tessellationError, "Iyy");
    EXPECT_NEAR(m.inertia[0][1], 0.0, 1e-9 * izz);
}

TEST(MassProperties, EmptyMeshIsAllZero) {
    const MassProperties m = computeMassProperties(Mesh{});
    EXPECT_EQ(m.volume, 0.0);
    EXPECT_EQ(m.mass, 0.0);
}

TEST(MassProperties, PrincipalAxesOfADiagonalTensorAreTheCoordinateAxes) {
    const PrincipalAxes axes = principalAxes(glm::dmat3(glm::dvec3(3, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(0, 0, 2)));
    EXPECT_EQ(axes.moments, glm::dvec3(3, 1, 2));
    EXPECT_EQ(axes.axes, glm::dmat3(1.0));
}

}  // namespace
}  // namespace freecut::engine
