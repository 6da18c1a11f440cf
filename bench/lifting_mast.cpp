#include "bench/lifting_mast.h"

#include "bench/mast_lift_spec.h"

namespace forkbench {

using namespace SimTK;

ModelLift addLiftMechanism(const VehicleSpec& spec, const SimbodyMatterSubsystem& matter, GeneralForceSubsystem& forces,
                           const std::map<std::string, MobilizedBodyIndex>& bodies,
                           const std::map<std::string, Vec3d>& origins) {
    ModelLift lift;
    const MastLiftSpec& l = spec.mast.lift;
    if (!l.runs()) return lift;
    lift.runs = true;
    lift.stage = bodies.at(l.stage);
    lift.carriage = bodies.at(l.carriage);
    lift.stageJointZ_m = origins.at(l.stage)[2];
    lift.carriageJointZ_m = origins.at(l.carriage)[2];
    auto body = [&](const std::string& name) -> const MobilizedBody& { return matter.getMobilizedBody(bodies.at(name)); };
    auto inBody = [&](const std::string& name, const Vec3d& p) { return toBodyStation(origins, name, p); };
    const std::string& mast = spec.mast.body;
    std::vector<CylinderMount> mounts;
    for (const LiftCylinderSpec& c : l.cylinders)
        mounts.push_back({&body(mast), inBody(mast, c.base_point_m), &body(l.stage), inBody(l.stage, c.rod_point_m)});
    auto* circuit = new HydraulicCircuit(forces, std::move(mounts), l.cylinder, l.valve);
    Force::Custom(forces, circuit);  // the force subsystem owns it
    lift.circuit = circuit;
    for (std::size_t i = 0; i < l.cylinders.size(); ++i) lift.cylinders.push_back({&l.cylinders[i], circuit, i});
    for (const LiftChainSpec& c : l.chains) {
        auto* impl = new LiftChain(body(mast), inBody(mast, c.anchor_m), body(l.stage), inBody(l.stage, c.sheave_m),
                                   body(l.carriage), inBody(l.carriage, c.carriage_m), calcChainDesignLength_m(c),
                                   l.chain_axial_stiffness_N, l.chain_damping_N_s_per_m);
        Force::Custom(forces, impl);
        lift.chains.push_back({&c, impl});
    }
    auto* stageStops = new EndStop(forces, body(l.stage), l.stage_bottom_m, l.stage_travel_m, l.end_stop);
    Force::Custom(forces, stageStops);
    lift.stageStops = stageStops;
    auto* carriageStops = new EndStop(forces, body(l.carriage), l.carriage_bottom_m, l.carriage_travel_m, l.end_stop);
    Force::Custom(forces, carriageStops);
    lift.carriageStops = carriageStops;
    if (l.roller_friction.present()) {
        auto addFriction = [&](const std::string& slide, double jointZ_m, const std::array<GuideRollerSpec, 2>& rollers) {
            auto* impl = new RollerFriction(forces, body(slide), jointZ_m, rollers, l.roller_friction);
            Force::Custom(forces, impl);
            return impl;
        };
        lift.stageFriction = addFriction(l.stage, lift.stageJointZ_m, l.stage_rollers);
        lift.carriageFriction = addFriction(l.carriage, lift.carriageJointZ_m, l.carriage_rollers);
    }
    return lift;
}

void setLiftStart(const ModelLift& lift, const VehicleSpec& spec, const SimbodyMatterSubsystem& matter, State& state) {
    if (!lift.runs) return;
    const LiftSlides slides = calcStartSlides(spec);
    matter.getMobilizedBody(lift.stage).setOneQ(state, MobilizerQIndex(0), slides.stage_m);
    matter.getMobilizedBody(lift.carriage).setOneQ(state, MobilizerQIndex(0), slides.carriage_m);
    const double p = calcLiftStatics(spec).pressure_Pa;
    lift.circuit->setPressure(state, p);
}

}  // namespace forkbench
