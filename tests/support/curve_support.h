#pragma once
// Small helpers shared by the curve tests.

#include <vector>

#include <glm/geometric.hpp>

namespace freecut::test {

/// Normalised cumulative chord length of a polyline: 0 at the first point, 1 at the last.
template <typename Point>
std::vector<double> chordLengthParameters(const std::vector<Point>& points) {
    std::vector<double> t(points.size(), 0.0);
    for (std::size_t i = 1; i < points.size(); ++i) t[i] = t[i - 1] + glm::distance(points[i - 1], points[i]);
    for (double& x : t) x /= t.back();
    return t;
}

}  // namespace freecut::test
