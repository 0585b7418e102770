#pragma once
// Exact separation of two vehicle rectangles (convex quadrilaterals), for the
// independent check of plans (planning::PlanChecker), which must see what the
// product-form constraints cannot: crossing and full overlaps.
//
//   signed distance > 0   the rectangles are apart by that Euclidean distance
//                   = 0   they touch
//                   < 0   they overlap; −(penetration depth): the shortest
//                         translation that separates them
//
// Separated: the distance is the smallest vertex-to-edge distance either way (in
// 2-D the closest points of two convex polygons are a vertex of one and a point
// of an edge of the other). Overlapping: by the separating-axis theorem the
// shortest separating translation is along an edge normal of one of them, so the
// depth is the smallest overlap of their projections on the four edge normals.
#include "gpgstack/game/geometry.hpp"

#include <array>

namespace gpgstack::game {

using Quad = std::array<Point<double>, 4>;

/// Signed distance of two convex quadrilaterals, vertices in order (either sense).
double signed_distance(const Quad& a, const Quad& b);

/// A separating line of two convex quadrilaterals: n·v ≤ offset − gap/2 for every
/// vertex v of a and n·w ≥ offset + gap/2 for every vertex w of b.
struct SeparatingAxis {
  Point<double> normal{1.0, 0.0};  ///< unit, from a towards b
  double offset = 0.0;             ///< the middle of the gap along normal
  double gap = 0.0;                ///< negative where they overlap along every axis
};

/// Of the edge normals of both, the one along which b lies farthest beyond a
/// (where they overlap: the one of least overlap). It starts the exact collision
/// model's separators (GpgProblem::initialize_separators).
SeparatingAxis best_separating_axis(const Quad& a, const Quad& b);

/// Whether the convex quadrilaterals overlap (share interior points), by the
/// separating-axis theorem alone (for tests of signed_distance).
bool overlap(const Quad& a, const Quad& b);

}  // namespace gpgstack::game
