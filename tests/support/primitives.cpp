#include "primitives.h"

#include <cmath>
#include <algorithm>
#include <array>
#include <map>
#include <numbers>

#include <glm/geometric.hpp>

namespace freecut::test {

namespace {

void addQuad(Mesh& mesh, std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
    mesh.indices.insert(mesh.indices.end(), {a, b, c, a, c, d});
}

}  // namespace

Mesh makeBox(const glm::dvec3& min, const glm::dvec3& max, int n) {
    Mesh mesh;
    std::map<std::array<int, 3>, std::uint32_t> ids;  // lattice point -> vertex, so faces share their rims
    auto vertex = [&](int i, int j, int k) {
        const std::array<int, 3> key{i, j, k};
        auto it = ids.find(key);
        if (it != ids.end()) return it->second;
        const glm::dvec3 f(i / double(n), j / double(n), k / double(n));
        mesh.positions.push_back(min + f * (max - min));
        return ids[key] = static_cast<std::uint32_t>(mesh.positions.size() - 1);
    };
    // For each axis and side, walk the face grid so that the quad normal points outward.
    for (int axis = 0; axis < 3; ++axis) {
        const int u = (axis + 1) % 3, v = (axis + 2) % 3;
        for (int side = 0; side < 2; ++side) {
            for (int a = 0; a < n; ++a) {
                for (int b = 0; b < n; ++b) {
                    auto at = [&](int da, int db) {
                        std::array<int, 3> p{};
                        p[axis] = side * n;
                        p[u] = a + da;
                        p[v] = b + db;
                        return vertex(p[0], p[1], p[2]);
                    };
                    if (side == 1) {
                        addQuad(mesh, at(0, 0), at(1, 0), at(1, 1), at(0, 1));
                    } else {
                        addQuad(mesh, at(0, 0), at(0, 1), at(1, 1), at(1, 0));
                    }
                }
            }
        }
    }
    return mesh;
}

Mesh makeUVSphere(double radius, int rings, int segments, const glm::dvec3& centre) {
    Mesh mesh;
    const double pi = std::numbers::pi;
    mesh.positions.push_back(centre + glm::dvec3(0, 0, radius));
    for (int r = 1; r < rings; ++r) {
        const double theta = pi * r / rings;
        for (int s = 0; s < segments; ++s) {
            const double phi = 2.0 * pi * s / segments;
            mesh.positions.push_back(centre + radius * glm::dvec3(std::sin(theta) * std::cos(phi),
                                                                  std::sin(theta) * std::sin(phi), std::cos(theta)));
        }
    }
    mesh.positions.push_back(centre + glm::dvec3(0, 0, -radius));
    const auto south = static_cast<std::uint32_t>(mesh.positions.size() - 1);
    auto ringVertex = [&](int r, int s) { return static_cast<std::uint32_t>(1 + (r - 1) * segments + (s % segments)); };
    for (int s = 0; s < segments; ++s) {
        mesh.indices.insert(mesh.indices.end(), {0u, ringVertex(1, s), ringVertex(1, s + 1)});
        mesh.indices.insert(mesh.indices.end(), {south, ringVertex(rings - 1, s + 1), ringVertex(rings - 1, s)});
    }
    for (int r = 1; r + 1 < rings; ++r) {
        for (int s = 0; s < segments; ++s) {
            addQuad(mesh, ringVertex(r, s), ringVertex(r + 1, s), ringVertex(r + 1, s + 1), ringVertex(r, s + 1));
        }
    }
    return mesh;
}

Mesh makeIcosphere(double radius, int level) {
    Mesh mesh;
    const double t = (1.0 + std::sqrt(5.0)) / 2.0;
    std::vector<glm::dvec3> p = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                                 {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
    std::vector<std::uint32_t> f = {0, 11, 5, 0, 5, 1, 0, 1, 7, 0, 7, 10, 0, 10, 11, 1, 5, 9, 5, 11, 4, 11, 10, 2, 10, 7, 6, 7, 1, 8,
                                    3, 9, 4, 3, 4, 2, 3, 2, 6, 3, 6, 8, 3, 8, 9, 4, 9, 5, 2, 4, 11, 6, 2, 10, 8, 6, 7, 9, 8, 1};
    for (glm::dvec3& q : p) q = glm::normalize(q);
    for (int l = 0; l < level; ++l) {
        std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> mid;
        auto middle = [&](std::uint32_t a, std::uint32_t b) {
            const auto key = std::minmax(a, b);
            auto it = mid.find(key);
            if (it != mid.end()) return it->second;
            p.push_back(glm::normalize(p[a] + p[b]));
            return mid[key] = static_cast<std::uint32_t>(p.size() - 1);
        };
        std::vector<std::uint32_t> next;
        for (std::size_t i = 0; i < f.size(); i += 3) {
            const std::uint32_t a = f[i], b = f[i + 1], c = f[i + 2];
            const std::uint32_t ab = middle(a, b), bc = middle(b, c), ca = middle(c, a);
            next.insert(next.end(), {a, ab, ca, b, bc, ab, c, ca, bc, ab, bc, ca});
        }
        f = std::move(next);
    }
    for (const glm::dvec3& q : p) mesh.positions.push_back(radius * q);
    mesh.indices = std::move(f);
    return mesh;
}

Mesh makeTorus(double majorRadius, double minorRadius, int nu, int nv) {
    Mesh mesh;
    const double pi = std::numbers::pi;
    for (int i = 0; i < nu; ++i) {
        const double a = 2.0 * pi * i / nu;
        for (int j = 0; j < nv; ++j) {
            const double b = 2.0 * pi * j / nv;
            const double rho = majorRadius + minorRadius * std::cos(b);
            mesh.positions.emplace_back(rho * std::cos(a), rho * std::sin(a), minorRadius * std::sin(b));
        }
    }
    auto at = [&](int i, int j) { return static_cast<std::uint32_t>((i % nu) * nv + (j % nv)); };
    for (int i = 0; i < nu; ++i) {
        for (int j = 0; j < nv; ++j) addQuad(mesh, at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
    }
    return mesh;
}

}  // namespace freecut::test
