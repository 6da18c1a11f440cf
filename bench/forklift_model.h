#pragma once
/// The Simbody system of a truck, built from a VehicleSpec: one mobilized body per spec
/// body (its frame at its joint location, axes aligned with the vehicle frame), gravity,
/// the bushings, the tyre contacts and the drive. The model knows its parts by the names
/// of the spec, so sensors, loads and analyses address them by name.
#include "bench/brake_torque.h"
#include "bench/bushing.h"
#include "bench/drive_motion.h"
#include "bench/drive_torque.h"
#include "bench/lifting_mast.h"
#include "bench/simbody.h"
#include "bench/tilting_mast.h"
#include "bench/tyre_contact_force.h"
#include "bench/vehicle_spec.h"
#include "common/test_definition.h"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace forkbench {

struct ModelBushing {
    const BushingSpec* spec = nullptr;
    const BushingForce* force = nullptr;
    SimTK::MobilizedBodyIndex parent, child;
};

struct ModelJoint {
    const JointSpec* spec = nullptr;
    SimTK::MobilizedBodyIndex child;
};

struct ModelSensor {
    const SensorSpec* spec = nullptr;
    SimTK::MobilizedBodyIndex body;
    SimTK::Vec3 station_B{0};
    SimTK::Vec3 x_B{1, 0, 0}, z_B{0, 0, 1};  ///< measuring axes in the body frame
};

struct ModelStation {
    const WheelStationSpec* spec = nullptr;
    SimTK::MobilizedBodyIndex hub, wheel;
    std::vector<int> tyreIndices;     ///< into TyreContactForce::tyres()
    const DriveMotion* drive = nullptr;   ///< set when the spin is prescribed
};

class ForkliftModel {
public:
    /// Builds the system; `obstacle` gives the obstacle's shape (placed later). A running lift
    /// (spec.mast.lift) turns its joints into slides (withLiftSlides) and starts at its start
    /// height.
    /// @throws InputError for a spec the model cannot represent.
    ForkliftModel(VehicleSpec spec, const ObstacleDefinition& obstacle);
    ForkliftModel(const ForkliftModel&) = delete;
    ForkliftModel& operator=(const ForkliftModel&) = delete;

    const VehicleSpec& spec() const { return spec_; }
    const SimTK::MultibodySystem& system() const { return system_; }
    const SimTK::SimbodyMatterSubsystem& matter() const { return matter_; }
    const SimTK::State& defaultState() const { return defaultState_; }

    const SimTK::MobilizedBody& body(const std::string& name) const;
    SimTK::MobilizedBodyIndex bodyIndex(const std::string& name) const;
    const TyreContactForce& contacts() const { return *contacts_; }
    /// The speed-controller drive, or nullptr when the spin is prescribed.
    const DriveTorque* driveTorque() const { return driveTorque_; }
    const std::vector<ModelBushing>& bushings() const { return bushings_; }
    const std::vector<ModelJoint>& joints() const { return joints_; }
    const std::vector<ModelSensor>& sensors() const { return sensors_; }
    const std::vector<ModelStation>& stations() const { return stations_; }
    /// The tilt cylinders of a tilting mast (empty for a rigid one).
    const std::vector<ModelCylinder>& cylinders() const { return cylinders_; }
    /// The mast's lift: its cylinders, chains and end stops when it runs.
    const ModelLift& lift() const { return lift_; }
    const ModelSensor& sensor(const std::string& name) const;

    /// The root body (the one on a free joint to ground): the chassis.
    SimTK::MobilizedBodyIndex rootBody() const { return root_; }
    /// The service brakes, or nullptr when the vehicle has none.
    const BrakeTorque* brakes() const { return brakes_; }
    /// Sets the drive target of every driven station.
    void setDriveTarget(SimTK::State& state, double speed_mps, double rollingRadius_m) const;
    /// Whether a mobilizer's u is prescribed (the driven wheels' spin).
    bool isPrescribed(SimTK::MobilizedBodyIndex index) const;
    /// Whether a wheel's spin angle has a restoring force (a driven wheel of a speed
    /// controller with a torsional stiffness), so the analyses must keep it.
    bool holdsSpinAngle(SimTK::MobilizedBodyIndex index) const;
    /// Mean loaded radius of the driven tyres (unloaded radius less the ground
    /// penetration) in `state`, realized to Velocity: the rolling radius the drive's spin
    /// law uses. 0 when no tyre is driven.
    double calcRollingRadius(const SimTK::State& state) const;

private:
    VehicleSpec spec_;
    SimTK::MultibodySystem system_;
    SimTK::SimbodyMatterSubsystem matter_;
    SimTK::GeneralForceSubsystem forces_;
    std::map<std::string, SimTK::MobilizedBodyIndex> bodies_;
    std::vector<ModelBushing> bushings_;
    std::vector<ModelJoint> joints_;
    std::vector<ModelSensor> sensors_;
    std::vector<ModelStation> stations_;
    std::vector<ModelCylinder> cylinders_;
    ModelLift lift_;
    const TyreContactForce* contacts_ = nullptr;
    const DriveTorque* driveTorque_ = nullptr;
    const BrakeTorque* brakes_ = nullptr;
    SimTK::MobilizedBodyIndex root_;
    SimTK::State defaultState_;
};

}  // namespace forkbench
