#pragma once
/// Which state entries the static and modal analyses work on.
///
/// The truck's free directions (chassis x, y and yaw; wheel spin angles) have no restoring
/// force: an equilibrium is neutral in them, and the forces do not depend on them. They are
/// left out of the position unknowns, or the truck drifts sideways in a Newton solve and
/// the linearisation carries spurious zero modes. A driven wheel's spin angle is kept when
/// the drive holds it (a torsional stiffness). Velocities are all kept except the
/// prescribed ones (the driven wheels' spin).
#include "bench/forklift_model.h"

#include <string>
#include <vector>

namespace forkbench {

struct ElasticCoordinates {
    std::vector<int> q;              ///< state q indices with a restoring force
    std::vector<int> uMatchingQ;     ///< the u index of the same mobility as q[i]
    std::vector<std::string> names;  ///< "chassis.q1", ... for messages
    std::vector<int> uFree;          ///< every u that is not prescribed
};

/// Needs the state realized to Model (Euler angles chosen).
ElasticCoordinates findElasticCoordinates(const ForkliftModel& model, const SimTK::State& state);

}  // namespace forkbench
