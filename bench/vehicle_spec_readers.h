#pragma once
/// The readers of the vehicle file's array entries, one per concept, shared by the entry
/// reader (vehicle_spec.cpp): bodies, their mass parts and joints
/// (vehicle_spec_bodies.cpp); bushings and tyre contact laws (vehicle_spec_force_laws.cpp);
/// the mass balance (mass_balance.cpp).
/// Each reads one JSON object, validates it and throws InputError naming file and field.
/// Internal to the vehicle reader; everyone else reads a whole vehicle (vehicle_spec.h).
#include "bench/vehicle_spec.h"
#include "common/json_input.h"

namespace forkbench {

BodySpec readBody(const JsonObject& o);
JointSpec readJoint(const JsonObject& o);
BushingSpec readBushing(const JsonObject& o);
ContactLawSpec readContactLaw(const JsonObject& o);
MassBalanceSpec readMassBalance(const JsonObject& o);

}  // namespace forkbench
