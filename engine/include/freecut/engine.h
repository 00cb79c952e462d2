#pragma once
// freecut engine — the headless entity-component runtime that cuts during play.
//
// Usage:
//
//   #include <freecut/engine.h>
//   using namespace freecut::engine;
//
//   Registry registry;
//   PhysicsWorld physics;                         // gravity, ground plane y = 0, fixed 1/120 s steps
//   SpawnDesc desc;
//   desc.transform.position = {0.0f, 1.0f, 0.0f};
//   SpawnResult knot = spawnSliceableFile(registry, "assets/knot.glb", desc);   // or spawnSliceable(mesh)
//   if (knot.status != PhysicalMeshStatus::Ok) log(knot.message);
//   SliceHistory history;                         // undoLastSlice(registry, history) restores a cut
//   StrokeRecorder recorder;
//   InputState input;                             // filled by the window layer (freecut_render)
//   CameraView camera;                            // the renderer draws with the same camera
//   // every frame:
//   if (std::optional<freecut::Stroke> stroke = recordStroke(recorder, input, camera)) {
//       SliceReport report = sliceSystem(registry, *stroke, {}, &history, &physics);
//       for (const SliceCut& cut : report.cuts) if (!cut.cut) log(cut.message);   // untouched entity
//   }
//   physicsSystem(registry, physics, frameSeconds);   // whole fixed steps inside
//   lifetimeSystem(registry, frameSeconds);           // tiny pieces fade out and despawn
//   transformSystem(registry);                        // world matrices, parents first
//   registry.flush();                                 // destroyed entities go here
//
// Components (components.h) are plain data; systems are free functions over
// the registry. One concern per header:
//   entity.h, registry.h    generational ids, sparse-set pools, views, deferred destruction, snapshots
//   components.h            Transform, MeshData, MeshRenderer, RigidBody, Collider, Sliceable, Piece, FadeOut
//   transform.h, camera.h   TRS and world matrices; the shared camera's matrices and pixel rays
//   mass_properties.h       exact volume integrals: mass, centroid, inertia, principal axes
//   collider.h              hulls of at most 64 points; compounds for strongly concave pieces
//   physical_mesh.h         a closed mesh recentred on its centre of mass with body and collider
//   physics.h               Bullet world, registry <-> Bullet sync, fixed steps
//   scene.h                 spawn sliceable objects from meshes or glTF files
//   slice.h, slice_history.h  the slice system and its undo
//   lifetime.h, input.h     fade-out of tiny pieces; input as data and the stroke recorder
// Rendering is the separate freecut_render library (freecut/engine/render.h).

#include "freecut/engine/camera.h"
#include "freecut/engine/collider.h"
#include "freecut/engine/components.h"
#include "freecut/engine/entity.h"
#include "freecut/engine/input.h"
#include "freecut/engine/lifetime.h"
#include "freecut/engine/mass_properties.h"
#include "freecut/engine/physical_mesh.h"
#include "freecut/engine/physics.h"
#include "freecut/engine/registry.h"
#include "freecut/engine/scene.h"
#include "freecut/engine/slice.h"
#include "freecut/engine/slice_history.h"
#include "freecut/engine/transform.h"
