#pragma once
/// A test's payload on the truck: the load's mass properties added to those of the body
/// that carries it (the forks by default). The weighed axle loads belong to the empty
/// truck, so the mass balance is not solved again: the payload adds to the axle loads as
/// on a real truck.
#include "bench/vehicle_spec.h"
#include "common/test_definition.h"

namespace forkbench {

/// `vehicle` with `payload` on its carrying body; the vehicle itself when the mass is 0.
/// @throws InputError quoting `where` (test.json's payload) when the vehicle has no body
/// of that name.
VehicleSpec withPayload(const VehicleSpec& vehicle, const PayloadDefinition& payload, const std::string& where);

}  // namespace forkbench
