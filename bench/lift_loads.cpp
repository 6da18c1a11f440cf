#include "bench/lift_loads.h"

#include "bench/guide_rollers.h"

namespace forkbench {

using namespace SimTK;

void addLiftChannels(const ForkliftModel& model, TimeHistory& h) {
    const ModelLift& lift = model.lift();
    if (!lift.runs) return;
    for (const auto& c : lift.cylinders) {
        h.add(c.spec->name + "_F", "N");
        h.add(c.spec->name + "_p", "Pa");
        h.add(c.spec->name + "_x", "m");
    }
    for (const auto& c : lift.chains) h.add(c.spec->name + "_T", "N");
    for (const char* n : {"stage_slide_m", "carriage_slide_m", "carriage_lift_m"}) h.add(n, "m");
    h.add("stage_stop_F", "N");
    h.add("carriage_stop_F", "N");
    h.add("lift_stops_absorbed_J", "J");
    for (const char* slide : {"stage", "carriage"})
        for (const char* pair : {"lower", "upper"})
            for (const char* axis : {"Fx", "Fy"}) h.add(std::string(slide) + "_rollers_" + pair + "_" + axis, "N");
    if (lift.stageFriction) {
        h.add("stage_friction_F", "N");
        h.add("carriage_friction_F", "N");
        h.add("lift_friction_dissipated_J", "J");
    }
}

void appendLiftSample(const ForkliftModel& model, const State& s, const Vector_<SpatialVec>& reactions,
                      const std::function<void(double)>& put) {
    const ModelLift& lift = model.lift();
    if (!lift.runs) return;
    for (const auto& c : lift.cylinders) {
        const HydraulicCircuit::Reading r = c.read(s);
        put(r.force_N);
        put(r.pressure_Pa);
        put(r.extension_m);
    }
    for (const auto& c : lift.chains) put(c.force->read(s).tension_N);
    const SimbodyMatterSubsystem& matter = model.matter();
    const double stage = matter.getMobilizedBody(lift.stage).getOneQ(s, MobilizerQIndex(0));
    const double carriage = matter.getMobilizedBody(lift.carriage).getOneQ(s, MobilizerQIndex(0));
    put(stage);
    put(carriage);
    put(stage + carriage);
    const EndStop::Reading stageStop = lift.stageStops->read(s), carriageStop = lift.carriageStops->read(s);
    put(stageStop.force_N);
    put(carriageStop.force_N);
    put(stageStop.absorbed_J + carriageStop.absorbed_J);
    const MastLiftSpec& l = model.spec().mast.lift;
    for (const RollerLoads& r :
         {shareOverRollers(matter.getMobilizedBody(lift.stage), s, lift.stageJointZ_m, l.stage_rollers,
                           reactions[lift.stage]),
          shareOverRollers(matter.getMobilizedBody(lift.carriage), s, lift.carriageJointZ_m, l.carriage_rollers,
                           reactions[lift.carriage])})
        for (double v : {r.lowerFx, r.lowerFy, r.upperFx, r.upperFy}) put(v);
    if (lift.stageFriction) {
        const RollerFriction::Reading stageRollers = lift.stageFriction->read(s);
        const RollerFriction::Reading carriageRollers = lift.carriageFriction->read(s);
        put(stageRollers.force_N);
        put(carriageRollers.force_N);
        put(stageRollers.dissipated_J + carriageRollers.dissipated_J);
    }
}

}  // namespace forkbench
