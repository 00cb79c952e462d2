#pragma once
// freecut — cut a triangle mesh along a stroke, exactly.
//
// Usage:
//
//   #include <freecut/cut.h>
//
//   freecut::Stroke stroke;                       // what the player drew
//   stroke.kind = freecut::Stroke::Kind::Screen;
//   stroke.screen.camera = {eye, target, up, freecut::Projection::Perspective, 45.0, {1280, 720}};
//   stroke.screen.points = {{120, 400}, {640, 300}, {1100, 330}};
//
//   freecut::CutResult result = freecut::cutMesh(mesh, stroke);   // all-default options
//   if (result.status == freecut::CutStatus::Cut) {
//       for (const freecut::Piece& piece : result.pieces) spawn(piece.mesh, piece.centroid);
//   } else {
//       log(result.message);                      // why nothing was cut; `mesh` is untouched
//   }
//
// The pipeline, one header per stage (each a free function from plain structs
// to a plain result, callable and timed alone):
//   stroke_fit.h      points -> cubic B-spline within a tolerance
//   ruled_surface.h   B-spline -> cylinder (orthographic/world) or cone (perspective)
//   candidates.h      triangles the surface can touch (exact superset)
//   intersect.h       PCI + LLI per edge line (and the Newton reference)
//   cut_paths.h       crossings per mesh edge, the cut inside each triangle, loops
//   split.h           re-triangulation, vertex duplication per side, pieces
//   caps.h            constrained Delaunay caps in the surface's (u, v) domain
//   merge.h           caps attached to the pieces on each side
//   repair.h          safe input repairs (doubled faces)
//   cut.h             all of the above in order, with CutStats and CutStatus
// cutMesh shares its work with one helper thread for the process (CutOptions::parallel).
// Validators (closed, manifold, oriented, volume, degenerate count, ...) are in validate.h.
// Every tolerance is in tolerances.h (and kDegenerateAreaRelative in validate.h).

#include "freecut/cut/bspline.h"
#include "freecut/cut/caps.h"
#include "freecut/cut/candidates.h"
#include "freecut/cut/cut.h"
#include "freecut/cut/cut_paths.h"
#include "freecut/cut/intersect.h"
#include "freecut/cut/merge.h"
#include "freecut/cut/mesh.h"
#include "freecut/cut/repair.h"
#include "freecut/cut/ruled_surface.h"
#include "freecut/cut/split.h"
#include "freecut/cut/stroke.h"
#include "freecut/cut/stroke_fit.h"
#include "freecut/cut/tolerances.h"
#include "freecut/cut/validate.h"
