#pragma once
// freecut engine — the headless entity-component runtime that cuts during play.
//
// Usage:
//
//   #include <freecut/engine.h>
//   using namespace freecut::engine;
//
//   Registry registry;
//   PhysicsWorld physics;                                   // gravity, ground plane at y = 0
//   Entity box = spawnSliceable(registry, mesh, {.position = {0, 1, 0}});
//   SliceHistory history;
//   StrokeRecorder recorder;
//   // every frame:
//   if (std::optional<Stroke> stroke = recordStroke(recorder, input, camera)) {
//       SliceReport report = sliceSystem(registry, *stroke, {}, &history);
//   }
//   physicsSystem(registry, physics, frameSeconds);         // fixed steps inside
//   lifetimeSystem(registry, frameSeconds);
//   transformSystem(registry);
//   registry.flush();                                       // destroyed entities go here
//
// Components (components.h) are plain data; systems are free functions over
// the registry. Rendering is the separate freecut_render library
// (freecut/engine/render.h).

#include "freecut/engine/components.h"
#include "freecut/engine/entity.h"
#include "freecut/engine/registry.h"
