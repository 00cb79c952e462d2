#pragma once
// Validators are API: every stage's output is checked with these in tests,
// and tools report them. All work on welded positions (see mesh.h).

#include <array>
#include <cstddef>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "freecut/cut/mesh.h"

namespace freecut {

struct BoundingBox {
    glm::dvec3 min{0.0};
    glm::dvec3 max{0.0};
    bool valid = false;  ///< false for a mesh without triangles
    [[nodiscard]] glm::dvec3 size() const { return max - min; }
    [[nodiscard]] double diagonal() const;
    void expand(const glm::dvec3& p);
};

/// Relative area threshold below which a triangle counts as degenerate:
/// area < kDegenerateAreaRelative * diagonal(bbox)^2. 1e-16 of the squared
/// diagonal is a triangle whose sides are about 1e-8 of the diagonal: below
/// the float32 resolution (6e-8 relative) a mesh is rendered with, where its
/// normal and shape are no longer meaningful, yet far above the rounding
/// noise of double-precision coordinates.
inline constexpr double kDegenerateAreaRelative = 1e-16;

struct MeshReport {
    std::size_t vertices = 0;          ///< welded positions referenced by triangles
    std::size_t storedVertices = 0;    ///< vertices as stored
    std::size_t triangles = 0;
    std::size_t edges = 0;             ///< undirected welded edges
    std::size_t boundaryEdges = 0;     ///< edges with one triangle
    std::size_t nonManifoldEdges = 0;  ///< edges with three or more triangles
    std::size_t nonManifoldVertices = 0;  ///< vertices whose triangle fan is not one disc/half-disc
    std::size_t misorientedEdges = 0;  ///< two-triangle edges used twice in the same direction
    std::size_t degenerateTriangles = 0;
    std::size_t unreferencedVertices = 0;
    std::size_t components = 0;        ///< connected through shared welded edges
    bool closed = false;               ///< every edge has exactly two triangles (and mesh not empty)
    bool manifold = false;             ///< closed-or-not, no non-manifold edge or vertex
    bool oriented = false;             ///< every interior edge used once in each direction
    double volume = 0.0;               ///< signed, by the divergence theorem (meaningful when closed)
    double area = 0.0;
    long eulerCharacteristic = 0;      ///< V - E + F
    long genus = 0;                    ///< (2*components - chi) / 2 when closed, else 0
    BoundingBox bbox;
};

/// Full report. Empty mesh: all counts 0, closed/manifold/oriented false.
/// Precondition: checkMeshData(mesh) == None.
[[nodiscard]] MeshReport analyzeMesh(const Mesh& mesh);

// Individual validators (each recomputes what it needs; use analyzeMesh for several).
[[nodiscard]] BoundingBox boundingBox(const Mesh& mesh);
[[nodiscard]] double signedVolume(const Mesh& mesh);
[[nodiscard]] double surfaceArea(const Mesh& mesh);
[[nodiscard]] glm::dvec3 volumeCentroid(const Mesh& mesh);  ///< of a closed mesh; bbox centre if volume is 0
struct VolumeProperties {
    double volume = 0.0;          ///< signed
    glm::dvec3 centroid{0.0};     ///< bbox centre if volume is 0
};
/// Signed volume and first moment of a set of triangles about `reference`,
/// by the divergence theorem (each triangle's tetrahedron with the reference
/// point): for a closed mesh, centroid = reference + firstMoment / volume.
/// Moments about one reference add up, so a mesh's are the sum of its
/// parts' (the split gives each piece its moments this way, split.h). A
/// reference near the triangles keeps the sums well conditioned.
struct VolumeMoments {
    double volume = 0.0;          ///< signed (units^3)
    glm::dvec3 firstMoment{0.0};  ///< integral of (x - reference) over the volume (units^4)
    glm::dvec3 reference{0.0};
    /// Adds the moments of other triangles about the same reference.
    VolumeMoments& operator+=(const VolumeMoments& other) {
        volume += other.volume;
        firstMoment += other.firstMoment;
        return *this;
    }
};
[[nodiscard]] VolumeMoments volumeMoments(const Mesh& mesh, const glm::dvec3& reference);
/// Six times the signed volume of the tetrahedron (origin, a, b, c).
[[nodiscard]] inline double sixVolume(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
    return glm::dot(a, glm::cross(b, c));
}
/// One triangle a, b, c (counter-clockwise seen from outside). Inline: the
/// split and the merge call it for every triangle they make.
[[nodiscard]] inline VolumeMoments triangleMoments(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c,
                                                   const glm::dvec3& reference) {
    const glm::dvec3 ra = a - reference, rb = b - reference, rc = c - reference;
    const double six = sixVolume(ra, rb, rc);
    return {six / 6.0, six * (ra + rb + rc) / 24.0, reference};
}
/// Volume and centroid from moments (centroid = reference if the volume is 0).
[[nodiscard]] VolumeProperties volumeProperties(const VolumeMoments& moments);

/// Volume and centroid in one pass (both of the above).
[[nodiscard]] VolumeProperties volumeProperties(const Mesh& mesh);
/// The same, summed about `reference` instead of the bbox centre (saves the
/// bbox pass): any point near the mesh keeps the sums well conditioned.
/// Centroid = reference if the volume is 0.
[[nodiscard]] VolumeProperties volumeProperties(const Mesh& mesh, const glm::dvec3& reference);
[[nodiscard]] double triangleArea(const Mesh& mesh, std::size_t triangle);
[[nodiscard]] std::size_t degenerateTriangleCount(const Mesh& mesh, double areaThreshold);
/// The absolute threshold for `mesh`: kDegenerateAreaRelative * diagonal^2.
[[nodiscard]] double degenerateAreaThreshold(const BoundingBox& bbox);
[[nodiscard]] bool isClosed(const Mesh& mesh);
[[nodiscard]] bool isManifold(const Mesh& mesh);
[[nodiscard]] bool isOriented(const Mesh& mesh);
[[nodiscard]] std::size_t componentCount(const Mesh& mesh);

/// The seam check for a cut: over `triangles` (indices into mesh, e.g. the
/// triangles one cut made on a piece), the edges, welded by position among
/// those triangles, that they use more than once in one direction. A closed,
/// oriented, edge-manifold piece has none; as every triangle on an edge with
/// a new vertex is new, this finds every such defect a cut makes in time
/// proportional to the seam, not the piece. Empty list: 0.
[[nodiscard]] std::size_t countOverusedEdges(const Mesh& mesh, const std::vector<std::uint32_t>& triangles);

/// The seam check of countOverusedEdges plus the points of `triangles`
/// where they close more than one fan (two parts of a piece touching at a
/// point: not a 2-manifold vertex, which no edge count shows). A point where
/// the triangles do not close every fan (some of its triangles are not in
/// the list) is not counted. Welds `triangles` by position once for both.
struct SeamReport {
    std::size_t overusedEdges = 0;
    std::size_t pinchedVertices = 0;
    [[nodiscard]] bool clean() const { return overusedEdges == 0 && pinchedVertices == 0; }
};
[[nodiscard]] SeamReport checkSeam(const Mesh& mesh, const std::vector<std::uint32_t>& triangles);

/// Fast edge check for cutting: every welded edge is used exactly twice, once
/// in each direction (closed, edge-manifold, oriented). Does not look at
/// vertex fans; analyzeMesh does. Precondition: welding = weldByPosition(mesh.positions).
[[nodiscard]] bool hasClosedOrientedEdges(const Mesh& mesh, const Welding& welding);

/// closed && manifold && oriented && volume > 0 && no degenerate triangle.
[[nodiscard]] bool isValidSolid(const MeshReport& report);

}  // namespace freecut
