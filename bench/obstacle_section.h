#pragma once
/// The obstacle's section in the x-z plane from its test definition: the analytic trapezoid,
/// a measured section (points), or the section of a CAD mesh of the obstacle.
///
/// A mesh is in the obstacle's own frame (x along the travel, y across, z up, the ground at
/// z = 0, any unit assimp reads with mesh_unit). It is cut by the plane y = mid-width, where
/// the tyres cross it, and the upper envelope of the cut is the section; x is measured from
/// the mesh's leading (smallest-x) bottom edge.
#include "bench/mesh_mass_properties.h"
#include "bench/road_profile.h"
#include "common/test_definition.h"

namespace forkbench {

/// The obstacle profile with its leading bottom edge at x = `x0_m`.
/// @throws InputError for a mesh that cannot be read, is open, or whose section does not
///         match the declared height_m within 1 mm.
ObstacleProfile makeObstacleProfile(const ObstacleDefinition& obstacle, double x0_m);

/// The upper envelope of the mesh's cut by the plane y = `y_m`, as (x, z) points with x
/// increasing, from the cut's smallest to its largest x. Empty if the plane misses the mesh.
std::vector<Point2> calcUpperSection(const TriangleMesh& mesh, double y_m);

}  // namespace forkbench
