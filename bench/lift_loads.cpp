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
    for (const auto* set : {&lift.chains, &lift.stageChains})
        for (const auto& c : *set) h.add(c.spec->name + "_T", "N");
    const std::vector<ModelSlide>& slides = lift.slides;
    for (const ModelSlide& s : slides) h.add(std::string(s.name) + "_slide_m", "m");
    h.add("carriage_lift_m", "m");
    for (const ModelSlide& s : slides) h.add(std::string(s.name) + "_stop_F", "N");
    h.add("lift_stops_absorbed_J", "J");
    for (const ModelSlide& s : slides)
        for (const char* pair : {"lower", "upper"})
            for (const char* axis : {"Fx", "Fy"}) h.add(std::string(s.name) + "_rollers_" + pair + "_" + axis, "N");
    if (lift.hasFriction()) {
        for (const ModelSlide& s : slides) h.add(std::string(s.name) + "_friction_F", "N");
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
    for (const auto* set : {&lift.chains, &lift.stageChains})
        for (const auto& c : *set) put(c.force->read(s).tension_N);
    const SimbodyMatterSubsystem& matter = model.matter();
    const std::vector<ModelSlide>& slides = lift.slides;
    double height = 0;
    for (const ModelSlide& slide : slides) {
        const double q = matter.getMobilizedBody(slide.body).getOneQ(s, MobilizerQIndex(0));
        put(q);
        height += q;
    }
    put(height);
    double absorbed = 0;
    for (const ModelSlide& slide : slides) {
        const EndStop::Reading r = slide.stops->read(s);
        put(r.force_N);
        absorbed += r.absorbed_J;
    }
    put(absorbed);
    for (const ModelSlide& slide : slides) {
        const RollerLoads r =
            shareOverRollers(matter.getMobilizedBody(slide.body), s, slide.jointZ_m, *slide.rollers, reactions[slide.body]);
        for (double v : {r.lowerFx, r.lowerFy, r.upperFx, r.upperFy}) put(v);
    }
    if (lift.hasFriction()) {
        double dissipated = 0;
        for (const ModelSlide& slide : slides) {
            const RollerFriction::Reading r = slide.friction->read(s);
            put(r.force_N);
            dissipated += r.dissipated_J;
        }
        put(dissipated);
    }
}

}  // namespace forkbench
