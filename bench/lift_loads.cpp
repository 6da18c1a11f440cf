#include "bench/lift_loads.h"

namespace forkbench {

using namespace SimTK;

namespace {

/// The two roller pairs' loads across a slide (x fore-aft, y lateral of the guiding body).
struct RollerLoads {
    double lowerFx = 0, lowerFy = 0, upperFx = 0, upperFy = 0;
};

/// `slide`'s reaction on the body it runs in, shared by its rollers: with the force F and
/// moment M about the mobilizer point in the guiding body's frame and the rollers d_l, d_u
/// above that point, N_l + N_u = F_x and d_l N_l + d_u N_u = M_y (and -M_x for y).
RollerLoads shareOverRollers(const ForkliftModel& model, const State& s, MobilizedBodyIndex slide, double jointZ_m,
                             const std::array<GuideRollerSpec, 2>& rollers, const Vector_<SpatialVec>& reactions) {
    const MobilizedBody& mb = model.matter().getMobilizedBody(slide);
    const Rotation& R_GP = mb.getParentMobilizedBody().getBodyRotation(s);
    // Simbody gives the parent's reaction on the child at the child's mobilizer point.
    const Vec3 F = ~R_GP * -reactions[slide][1], M = ~R_GP * -reactions[slide][0];
    const double q = mb.getOneQ(s, MobilizerQIndex(0)), pointZ = jointZ_m + q;
    const double dl = rollers[0].z_m + (rollers[0].onSlidingBody ? q : 0.0) - pointZ;
    const double du = rollers[1].z_m + (rollers[1].onSlidingBody ? q : 0.0) - pointZ;
    RollerLoads r;
    r.upperFx = (M[1] - dl * F[0]) / (du - dl);
    r.lowerFx = F[0] - r.upperFx;
    r.upperFy = (-M[0] - dl * F[1]) / (du - dl);
    r.lowerFy = F[1] - r.upperFy;
    return r;
}

}  // namespace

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
}

void appendLiftSample(const ForkliftModel& model, const State& s, const Vector_<SpatialVec>& reactions,
                      const std::function<void(double)>& put) {
    const ModelLift& lift = model.lift();
    if (!lift.runs) return;
    for (const auto& c : lift.cylinders) {
        const HydraulicCylinder::Reading r = c.force->read(s);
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
         {shareOverRollers(model, s, lift.stage, lift.stageJointZ_m, l.stage_rollers, reactions),
          shareOverRollers(model, s, lift.carriage, lift.carriageJointZ_m, l.carriage_rollers, reactions)})
        for (double v : {r.lowerFx, r.lowerFy, r.upperFx, r.upperFy}) put(v);
}

}  // namespace forkbench
