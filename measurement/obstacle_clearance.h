#pragma once
/// Where a vehicle file meets a test.json: a tyre climbs an obstacle only if the obstacle
/// is lower than its radius (at or above the wheel centre the contact force points back,
/// never up, and the wheel is stopped).
#include "bench/vehicle_spec.h"
#include "common/test_definition.h"

namespace forkbench {

/// @throws InputError naming test.json's obstacle.height_m, the value, the smallest tyre and
/// its radius, if the obstacle is not lower than every tyre's radius.
void checkObstacleBelowTyreRadii(const VehicleSpec& vehicle, const TestDefinition& test);

}  // namespace forkbench
