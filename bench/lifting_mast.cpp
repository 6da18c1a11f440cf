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
    lift.triplex = l.triplex();
    lift.stage = bodies.at(l.stage);
    lift.carriage = bodies.at(l.carriage);
    if (lift.triplex) lift.middle = bodies.at(l.middle.body);
    auto body = [&](const std::string& name) -> const MobilizedBody& { return matter.getMobilizedBody(bodies.at(name)); };
    auto inBody = [&](const std::string& name, const Vec3d& p) { return toBodyStation(origins, name, p); };
    const std::string& mast = spec.mast.body;
    std::vector<CylinderMount> mounts;
    for (const LiftCylinderSpec& c : l.cylinders)
        mounts.push_back({&body(mast), inBody(mast, c.base_point_m), &body(l.driven()), inBody(l.driven(), c.rod_point_m)});
    auto* circuit = new HydraulicCircuit(forces, std::move(mounts), l.cylinder, l.valve);
    Force::Custom(forces, circuit);  // the force subsystem owns it
    lift.circuit = circuit;
    for (std::size_t i = 0; i < l.cylinders.size(); ++i) lift.cylinders.push_back({&l.cylinders[i], circuit, i});
    // A chain set: anchored on the guide of the sheave's stage, over the sheave, to the body
    // hung in that stage.
    auto addChains = [&](const std::vector<LiftChainSpec>& set, const std::string& anchor, const std::string& sheave,
                         const std::string& end, std::vector<ModelLiftChain>& out) {
        for (const LiftChainSpec& c : set) {
            auto* impl = new LiftChain(body(anchor), inBody(anchor, c.anchor_m), body(sheave), inBody(sheave, c.sheave_m),
                                       body(end), inBody(end, c.end_m), calcChainDesignLength_m(c),
                                       l.chain_axial_stiffness_N, l.chain_damping_N_s_per_m);
            Force::Custom(forces, impl);
            out.push_back({&c, impl});
        }
    };
    addChains(l.chains, l.stageGuide(mast), l.stage, l.carriage, lift.chains);
    if (lift.triplex) addChains(l.middle.chains, mast, l.middle.body, l.stage, lift.stageChains);
    // Each slide's end stops, then (with the section) every slide's rollers' friction.
    auto addSlide = [&](const char* name, const std::string& slide, double bottom, double travel,
                        const std::array<GuideRollerSpec, 2>& rollers) {
        auto* stops = new EndStop(forces, body(slide), bottom, travel, l.end_stop);
        Force::Custom(forces, stops);
        lift.slides.push_back({name, bodies.at(slide), origins.at(slide)[2], &rollers, stops, nullptr});
    };
    addSlide("stage", l.stage, l.stage_bottom_m, l.stage_travel_m, l.stage_rollers);
    addSlide("carriage", l.carriage, l.carriage_bottom_m, l.carriage_travel_m, l.carriage_rollers);
    if (lift.triplex) addSlide("middle", l.middle.body, l.middle.bottom_m, l.middle.travel_m, l.middle.rollers);
    if (l.roller_friction.present())
        for (ModelSlide& s : lift.slides) {
            auto* friction = new RollerFriction(forces, matter.getMobilizedBody(s.body), s.jointZ_m, *s.rollers,
                                                l.roller_friction);
            Force::Custom(forces, friction);
            s.friction = friction;
        }
    return lift;
}

void setLiftStart(const ModelLift& lift, const VehicleSpec& spec, const SimbodyMatterSubsystem& matter, State& state) {
    if (!lift.runs) return;
    const LiftSlides slides = calcStartSlides(spec);
    matter.getMobilizedBody(lift.stage).setOneQ(state, MobilizerQIndex(0), slides.stage_m);
    matter.getMobilizedBody(lift.carriage).setOneQ(state, MobilizerQIndex(0), slides.carriage_m);
    if (lift.triplex) matter.getMobilizedBody(lift.middle).setOneQ(state, MobilizerQIndex(0), slides.middle_m);
    const double p = calcLiftStatics(spec).pressure_Pa;
    lift.circuit->setPressure(state, p);
}

}  // namespace forkbench
