#pragma once
/// The lift of a duplex or triplex mast in the Simbody model (mast_lift_spec.h has the data
/// and the statics): the lift cylinders from the mast to the driven stage on one hydraulic
/// circuit, the chains (the carriage's over the inner stage's sheaves, a triplex's inner stage
/// on chains over the middle stage's), and the end stops of every slide. The slides
/// themselves are the Slider joints withLiftSlides made.
#include "bench/end_stop.h"
#include "bench/hydraulic_circuit.h"
#include "bench/lift_chain.h"
#include "bench/roller_friction.h"
#include "bench/vehicle_spec.h"

#include <map>
#include <string>
#include <vector>

namespace forkbench {

/// A lift cylinder: the `index`-th of the lift's circuit.
struct ModelLiftCylinder {
    const LiftCylinderSpec* spec = nullptr;
    const HydraulicCircuit* circuit = nullptr;
    std::size_t index = 0;
    /// Needs Stage::Velocity.
    HydraulicCircuit::Reading read(const SimTK::State& state) const { return circuit->read(state, index); }
};

struct ModelLiftChain {
    const LiftChainSpec* spec = nullptr;
    const LiftChain* force = nullptr;
};

/// One slide of the lift: the sliding body, its guide rollers, end stops and friction.
struct ModelSlide {
    const char* name = "";                  ///< its loads.csv prefix: "stage", "carriage", "middle"
    SimTK::MobilizedBodyIndex body;
    double jointZ_m = 0;                    ///< its joint's height at the design position (vehicle frame)
    const std::array<GuideRollerSpec, 2>* rollers = nullptr;
    const EndStop* stops = nullptr;
    const RollerFriction* friction = nullptr;  ///< null without mast.lift.roller_friction
};

struct ModelLift {
    bool runs = false;                  ///< false: no lift or a fixed one (nothing below is set)
    bool triplex = false;               ///< with a middle stage
    SimTK::MobilizedBodyIndex stage, carriage, middle;  ///< middle: a triplex's
    /// Every slide, in the channels' and the modes' order: the inner stage, the carriage, a
    /// triplex's middle stage.
    std::vector<ModelSlide> slides;
    const HydraulicCircuit* circuit = nullptr;  ///< the lift cylinders on their one hose
    std::vector<ModelLiftCylinder> cylinders;
    std::vector<ModelLiftChain> chains;       ///< the carriage's
    std::vector<ModelLiftChain> stageChains;  ///< a triplex's inner stage's
    bool hasFriction() const { return !slides.empty() && slides.front().friction; }
};

/// The lift's forces when it runs. `bodies` and `origins` are the model's bodies by name and
/// their frame origins in the vehicle frame. The rollers' friction is added when the lift
/// section has it.
ModelLift addLiftMechanism(const VehicleSpec& spec, const SimTK::SimbodyMatterSubsystem& matter,
                           SimTK::GeneralForceSubsystem& forces,
                           const std::map<std::string, SimTK::MobilizedBodyIndex>& bodies,
                           const std::map<std::string, Vec3d>& origins);

/// Puts the slides at the spec's start height, the chains at their static stretch, and fills
/// the cylinders for the static pressure there (the static equilibrium starts from it).
void setLiftStart(const ModelLift& lift, const VehicleSpec& spec, const SimTK::SimbodyMatterSubsystem& matter,
                  SimTK::State& state);

}  // namespace forkbench
