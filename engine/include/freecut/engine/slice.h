#pragma once
// The slice system: a finished stroke cuts every Sliceable entity it reaches
// and replaces each cut entity by one entity per piece.

#include <cstddef>
#include <string>
#include <vector>

#include "freecut/cut/cut.h"
#include "freecut/cut/ruled_surface.h"
#include "freecut/cut/stroke.h"
#include "freecut/engine/physical_mesh.h"
#include "freecut/engine/registry.h"
#include "freecut/engine/slice_history.h"

namespace freecut::engine {

class PhysicsWorld;

struct SliceOptions {
    /// Each piece's velocity change along the cut surface's normal at the
    /// piece, away from the surface (m/s); 0 keeps the inherited velocities.
    double separationSpeed = 0.5;
    FitOptions fit;  ///< stroke fitting limits (buildRuledSurface)
};

/// What happened to one entity the surface's bounds reached.
struct SliceCut {
    Entity original;   ///< stale once cut
    bool cut = false;  ///< true: original destroyed, pieces spawned
    CutStatus cutStatus = CutStatus::MissesMesh;
    PhysicalMeshStatus pieceStatus = PhysicalMeshStatus::Ok;  ///< a piece that could not get a body blocks the cut
    std::string message;                                      ///< why nothing was cut (the entity is untouched)
    std::vector<Entity> pieces;                               ///< the spawned entities (cut only)
    std::vector<std::size_t> hullPoints;                      ///< collider points per piece (all its hulls)
    std::vector<std::size_t> hulls;  ///< convex hulls per piece (more than 1: a compound collider)
    CutStats stats;                  ///< the cutter's counts and stage timings
    double prepareMs = 0.0;          ///< prepareMesh of a piece cut for the first time (0 when prepared before)
    double cutMs = 0.0;              ///< surface transform + cutMesh
    double spawnMs = 0.0;            ///< pieces' recentring, closedness check, mass properties, hulls, entities
    double bodyMs = 0.0;             ///< Bullet bodies (when sliceSystem got a PhysicsWorld)
    double totalMs = 0.0;            ///< the whole step for this entity
};

struct SliceReport {
    StrokeStatus strokeStatus = StrokeStatus::Ok;  ///< not Ok: no surface, nothing tried
    std::string message;                           ///< for a bad stroke
    std::size_t sliceables = 0;                    ///< Sliceable entities seen
    std::size_t outsideBounds = 0;                 ///< skipped by the bounds test
    std::size_t missed = 0;                        ///< reached by the bounds but not crossed (MissesMesh)
    std::vector<SliceCut> cuts;                    ///< every entity crossed: cut or failed
    double surfaceMs = 0.0;                        ///< building the world surface once
    double totalMs = 0.0;
    [[nodiscard]] std::size_t cutCount() const;
};

/// buildRuledSurface(stroke) once, then sliceSurface with it.
SliceReport sliceSystem(Registry& registry, const Stroke& stroke, const SliceOptions& options = {},
                        SliceHistory* history = nullptr, PhysicsWorld* physics = nullptr);

/// For each alive entity with Transform + MeshData + Sliceable whose world
/// bounds the surface can touch (a conservative test on the convex hull of
/// the directrix' control points), the surface is carried into the entity's
/// local space (inverse world matrix, non-uniform scale allowed) and the
/// mesh cut with the Sliceable's options. On a cut the entity is destroyed
/// (deferred) and each piece spawned: Transform (the parent's, origin at the
/// piece's centre of mass), MeshData (new version), MeshRenderer (the
/// parent's, interior look from Sliceable), RigidBody + Collider (when the
/// parent had a body: velocity of the parent's motion at the piece's centroid,
/// v + w x (c - c_parent), plus options.separationSpeed along the surface
/// normal on the piece's side), Piece {parent, generation + 1}, and Sliceable
/// again, or FadeOut instead when its world volume is below minPieceVolume.
/// A failed cut (any status but Cut, or a piece without a valid volume)
/// leaves the entity untouched and says why in its SliceCut. With a history
/// the step is recorded for undo; with a physics world the bodies are made
/// at once (and timed). transformSystem runs first so world matrices are current.
SliceReport sliceSurface(Registry& registry, const RuledSurface& worldSurface, const SliceOptions& options = {},
                         SliceHistory* history = nullptr, PhysicsWorld* physics = nullptr);

/// The conservative bounds test: false only when the surface cannot meet the box.
[[nodiscard]] bool surfaceMayTouchBox(const RuledSurface& surface, const glm::dvec3& boxMin, const glm::dvec3& boxMax);

}  // namespace freecut::engine
