#pragma once
/// The tilt cylinders of a tilting mast in the Simbody model (mast_spec.h has the statics).
#include "bench/held_cylinder.h"
#include "bench/mast_spec.h"

#include <map>
#include <string>
#include <vector>

namespace forkbench {

struct ModelCylinder {
    const TiltCylinderSpec* spec = nullptr;
    const HeldCylinder* force = nullptr;
};

/// The tilt cylinders of a tilting mast as forces (none for a rigid one). `bodies` and
/// `origins` are the model's bodies by name and their frame origins in the vehicle frame.
std::vector<ModelCylinder> addTiltCylinders(const VehicleSpec& spec, const SimTK::SimbodyMatterSubsystem& matter,
                                            SimTK::GeneralForceSubsystem& forces,
                                            const std::map<std::string, SimTK::MobilizedBodyIndex>& bodies,
                                            const std::map<std::string, Vec3d>& origins);

}  // namespace forkbench
