#pragma once
// Every tolerance of the cutting core, in one place, with the reason for its value.

namespace freecut {

/// A crossing closer than this (relative to the mesh's bounding-box diagonal)
/// to an edge's end vertex snaps to that vertex. 1e-7 of the diagonal is
/// about the resolution of the float32 positions a mesh is rendered and
/// exported with, so a snapped cut vertex (within 1e-7 of the ruled surface)
/// is indistinguishable from the exact crossing, while the smallest triangle a
/// split can create near a vertex (two sides of at least 1e-7 diag) stays
/// above kDegenerateAreaRelative for corner angles above about one degree.
/// Crossings that are not snapped lie on the surface to rounding.
inline constexpr double kSnapRelative = 1e-7;

/// Default bound on the distance between the cut polyline inside one triangle
/// and the true triangle/surface intersection curve, relative to the mesh's
/// bounding-box diagonal (issue: the cut follows the surface, not a chord).
inline constexpr double kDefaultChordToleranceRelative = 1e-3;

/// The generator at a parameter counts as inside a triangle when every edge
/// orientation is at least -kInsideRelative times the scale of the products.
/// A small positive slack makes a curve running exactly along a mesh edge
/// count as inside both neighbours (the edge becomes a cut edge) instead of
/// inside neither (which would break the loop).
inline constexpr double kInsideRelative = 1e-12;

/// Newton/bisection on a span's cubic stops when the bracket is this small
/// in the span's local parameter: about 8 ulps of a double on [0, 1].
inline constexpr double kRootParameterTolerance = 1e-15;

/// A cap triangle whose corners lie this close to the plane of one of the
/// piece's triangles (relative to the diagonal) lies in that plane (merge.h):
/// loop points on one mesh face are in its plane to rounding (1e-16 of the
/// coordinates, 1e-10 of the diagonal at an offset of 1e6), while a cap
/// triangle leaving the face is off it by far more than this.
inline constexpr double kCoplanarRelative = 1e-9;

/// A cut loop whose every segment meets the mesh at a cosine below this
/// (between the mesh's normal there and the cap's direction into its region)
/// lies in the planes of the mesh's faces: a surface crossing one edge twice
/// with the cut curved in one of the edge's triangles and straight along the
/// edge in the other makes a lens in that one face. Its cap is flat in the
/// face, so the mesh says nothing about which side it is on (the cosines are
/// rounding: 1e-16 of the coordinates over the cap triangle's size, 5e-15 on
/// bob-small, about 1e-7 at an offset of 1e6 with triangles 1e-3 of the
/// diagonal), and the loop has no vote on the caps' inside (caps.cpp). A real
/// crossing at an angle of 1e-6 rad all along its loop is beyond what the
/// intersection stage resolves anyway.
inline constexpr double kFlatLoopCosine = 1e-6;

/// The stroke fit looks for crossings of its curve with itself on a polyline
/// of the curve with points this far apart, as a fraction of the fit's
/// sample spacing (about the tolerance): the fit resolves no detail finer
/// than its samples, the loops it makes at sharp corners (soak: 2-30 sample
/// spacings across) are wider than one, and pieces that turn sharply are
/// halved further (stroke_fit.cpp), which finds the rare loop at a near-cusp
/// far smaller than a spacing.
inline constexpr double kFitCrossingCheckSpacing = 1.0;

/// A crossing of the fitted curve with itself within this many sample
/// spacings of a crossing of the stroke's own polyline is that crossing, not
/// a loop of the fit: the fit stays within about 1.5 tolerances of the
/// points, so where the stroke crosses itself at an angle above about 20
/// degrees the curve crosses within 8 spacings of the same place. A real
/// crossing taken for a loop only costs the curve a needless corner.
inline constexpr double kFitCrossingMatchSpacings = 8.0;

/// Upper bound on extra points inserted along one chord inside a triangle.
inline constexpr int kMaxChordPointsPerTriangle = 256;

}  // namespace freecut
