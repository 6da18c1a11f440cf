#pragma once
/// The vehicle file's "mast" section and the statics of a tilting mast (MastModel::Tilting,
/// vehicle_spec.h): the mast pinned about y at its pivot on the mast joint's parent (the
/// drive-axle housing on the chassis) and held by the tilt cylinders, whose closed valves
/// hold the static load.
///
/// The static push each cylinder was closed on comes from the moment balance about the pivot
/// at the design position: the weight of the mast and of everything it carries (the subtree of
/// bodies jointed to it, a test's payload included), shared evenly by the cylinders,
///   F0 = -M_y / sum_i ((r_i x e_i) . y),
/// M_y the weight's moment about the pivot, r_i the mast attachment from the pivot and e_i the
/// cylinder's direction from its parent end to its mast end.
#include "bench/vehicle_spec.h"
#include "common/json_input.h"

#include <set>
#include <string>
#include <vector>

namespace forkbench {

/// Reads the vehicle file's "mast" section into spec.mast; a tilting mast turns the joint that
/// hangs spec.mast.body into a pin about y at the pivot. Needs the joints read.
/// @throws InputError naming the field for a mast body without a joint, a cylinder whose
///         design length lies outside its stroke, or a rod not thinner than its bore.
void readMastSpec(const JsonObject& mast, VehicleSpec& spec);

/// The joint that hangs the mast body (a pin once the mast tilts).
/// @throws InputError if there is none.
const JointSpec& findMastJoint(const VehicleSpec& spec);

/// The distance between two points [m].
double calcDistance_m(const Vec3d& a, const Vec3d& b);

/// The joint that hangs `child` (nullptr: none).
const JointSpec* findJointHanging(const VehicleSpec& spec, const std::string& child);
JointSpec* findJointHanging(VehicleSpec& spec, const std::string& child);

/// `body` and every body below it in the joint tree.
std::set<std::string> findCarriedBodies(const VehicleSpec& spec, const std::string& body);

/// The weight moment about the pivot's y axis of the mast and of the bodies it carries, at the
/// design position [N m] (positive: tips the mast forward, nose down).
double calcMastWeightMoment_N_m(const VehicleSpec& spec);

/// A tilt cylinder's extension at the design position and the push it holds there.
struct TiltCylinderReference {
    double extension_m = 0, push_N = 0;
};
std::vector<TiltCylinderReference> calcTiltCylinderReferences(const VehicleSpec& spec);

}  // namespace forkbench
