#pragma once
// Ear clipping of one simple polygon in the plane, preferring well-shaped ears
// (used for the pieces of a crossed triangle, which are small polygons).

#include <array>
#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>

namespace freecut::detail {

/// `polygon` lists indices into `points`, counter-clockwise. Appends
/// polygon.size() - 2 triangles (counter-clockwise). An ear whose new
/// diagonal joins two vertices marked in `avoid` (empty: none) is taken only
/// when no other ear is possible. Returns false for fewer than 3 distinct vertices or
/// a clockwise polygon.
bool triangulatePolygon(const std::vector<glm::dvec2>& points, const std::vector<int>& polygon,
                        std::vector<std::array<int, 3>>& triangles, const std::vector<bool>& avoid = {});

/// The same for the `count` indices at `polygon`, with `avoid` one flag per
/// point (nullptr: none) and `ring` as working memory (its contents are
/// replaced): a caller that keeps `ring` from call to call allocates nothing
/// once it has grown.
bool triangulatePolygon(const glm::dvec2* points, const int* polygon, std::size_t count,
                        std::vector<std::array<int, 3>>& triangles, std::vector<int>& ring,
                        const std::uint8_t* avoid = nullptr);

}  // namespace freecut::detail
