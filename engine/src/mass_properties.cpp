#include "freecut/engine/mass_properties.h"

#include <array>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

namespace freecut::engine {

namespace {

/// Eberly's per-axis subexpressions of one triangle's coordinates w0, w1, w2.
struct Subexpressions {
    double f1, f2, f3, g0, g1, g2;
};

Subexpressions subexpressions(double w0, double w1, double w2) {
    const double temp0 = w0 + w1;
    const double f1 = temp0 + w2;
    const double temp1 = w0 * w0;
    const double temp2 = temp1 + w1 * temp0;
    const double f2 = temp2 + w2 * f1;
    const double f3 = w0 * temp1 + w1 * temp2 + w2 * f2;
    return {f1, f2, f3, f2 + w0 * (f1 + w0), f2 + w1 * (f1 + w1), f2 + w2 * (f1 + w2)};
}

/// The ten volume integrals: 1, x, y, z, x^2, y^2, z^2, xy, yz, zx.
using Integrals = std::array<double, 10>;

void accumulateTriangle(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2, Integrals& sum) {
    const glm::dvec3 d = glm::cross(p1 - p0, p2 - p0);
    const Subexpressions x = subexpressions(p0.x, p1.x, p2.x);
    const Subexpressions y = subexpressions(p0.y, p1.y, p2.y);
    const Subexpressions z = subexpressions(p0.z, p1.z, p2.z);
    sum[0] += d.x * x.f1;
    sum[1] += d.x * x.f2;
    sum[2] += d.y * y.f2;
    sum[3] += d.z * z.f2;
    sum[4] += d.x * x.f3;
    sum[5] += d.y * y.f3;
    sum[6] += d.z * z.f3;
    sum[7] += d.x * (p0.y * x.g0 + p1.y * x.g1 + p2.y * x.g2);
    sum[8] += d.y * (p0.z * y.g0 + p1.z * y.g1 + p2.z * y.g2);
    sum[9] += d.z * (p0.x * z.g0 + p1.x * z.g1 + p2.x * z.g2);
}

}  // namespace

MassProperties computeMassProperties(const Mesh& mesh, double density) {
    MassProperties result;
    if (mesh.empty()) return result;
    const glm::dvec3 origin = mesh.positions.front();
    Integrals sum{};
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
        accumulateTriangle(mesh.positions[mesh.indices[3 * t]] - origin,
                           mesh.positions[mesh.indices[3 * t + 1]] - origin,
                           mesh.positions[mesh.indices[3 * t + 2]] - origin, sum);
    }
    constexpr Integrals kWeights = {1.0 / 6,  1.0 / 24, 1.0 / 24,  1.0 / 24,  1.0 / 60,
                                    1.0 / 60, 1.0 / 60, 1.0 / 120, 1.0 / 120, 1.0 / 120};
    for (std::size_t i = 0; i < sum.size(); ++i) sum[i] *= kWeights[i];
    result.volume = sum[0];
    if (result.volume == 0.0) return result;
    const glm::dvec3 c = glm::dvec3(sum[1], sum[2], sum[3]) / result.volume;  // relative to origin
    const double v = result.volume;
    // About the centroid (parallel axis theorem), per unit density.
    const double xx = sum[5] + sum[6] - v * (c.y * c.y + c.z * c.z);
    const double yy = sum[4] + sum[6] - v * (c.z * c.z + c.x * c.x);
    const double zz = sum[4] + sum[5] - v * (c.x * c.x + c.y * c.y);
    const double xy = -(sum[7] - v * c.x * c.y);
    const double yz = -(sum[8] - v * c.y * c.z);
    const double zx = -(sum[9] - v * c.z * c.x);
    result.mass = density * v;
    result.centroid = origin + c;
    result.inertia = density * glm::dmat3(xx, xy, zx, xy, yy, yz, zx, yz, zz);
    return result;
}

PrincipalAxes principalAxes(const glm::dmat3& symmetric) {
    // Cyclic Jacobi: each rotation zeroes one off-diagonal entry; a few sweeps reach rounding.
    constexpr int kMaxSweeps = 32;
    // Stop once the off-diagonal entries are ~1e-15 of the diagonal (squared: 1e-30): double rounding.
    constexpr double kConvergedSquaredRatio = 1e-30;
    glm::dmat3 a = symmetric;
    glm::dmat3 v(1.0);
    for (int sweep = 0; sweep < kMaxSweeps; ++sweep) {
        const double off = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
        const double diagonal = a[0][0] * a[0][0] + a[1][1] * a[1][1] + a[2][2] * a[2][2];
        if (off <= kConvergedSquaredRatio * diagonal) break;
        for (int p = 0; p < 2; ++p) {
            for (int q = p + 1; q < 3; ++q) {
                if (a[p][q] == 0.0) continue;
                const double theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
                const double t = (theta >= 0.0 ? 1.0 : -1.0) / (std::abs(theta) + std::sqrt(theta * theta + 1.0));
                const double c = 1.0 / std::sqrt(t * t + 1.0);
                const double s = t * c;
                glm::dmat3 rotation(1.0);  // columns: J with J[p][p] = c, J[q][p] = -s (column q, row p), ...
                rotation[p][p] = c;
                rotation[q][q] = c;
                rotation[q][p] = s;   // row p, column q
                rotation[p][q] = -s;  // row q, column p
                a = glm::transpose(rotation) * a * rotation;
                v = v * rotation;
            }
        }
    }
    PrincipalAxes result;
    result.moments = {a[0][0], a[1][1], a[2][2]};
    result.axes = v;
    if (glm::determinant(result.axes) < 0.0) result.axes[2] = -result.axes[2];
    return result;
}

}  // namespace freecut::engine
