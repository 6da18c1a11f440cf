#include "bench/interface_loads.h"

#include "bench/lift_loads.h"

#include <set>

namespace forkbench {

using namespace SimTK;

namespace {
const char* kComponents[6] = {"Fx", "Fy", "Fz", "Mx", "My", "Mz"};

void addSix(TimeHistory& h, const std::string& name) {
    for (int i = 0; i < 6; ++i) h.add(name + "_" + kComponents[i], i < 3 ? "N" : "N m");
}

/// The reaction of a child's mobilizer on its parent, about the mobilizer point, in G.
/// Simbody gives the reaction applied by the parent on the child at the child's M origin.
InterfaceLoad jointReactionOnParent(const SimbodyMatterSubsystem& matter, const State& s, MobilizedBodyIndex child,
                                    const Vector_<SpatialVec>& reactions) {
    const MobilizedBody& mb = matter.getMobilizedBody(child);
    InterfaceLoad l;
    l.parent = mb.getParentMobilizedBody().getMobilizedBodyIndex();
    l.child = child;
    l.point_G = mb.getBodyTransform(s) * mb.getOutboardFrame(s).p();
    l.force_G = -reactions[child][1];
    l.moment_G = -reactions[child][0];
    return l;
}
}  // namespace

InterfaceLoads::InterfaceLoads(const ForkliftModel& model) : model_(model) {
    std::set<std::pair<int, int>> taken;
    for (const auto& b : model_.bushings()) {
        bool adds = false;
        for (const auto& j : model_.joints())
            if (j.child == b.child && j.spec->parent == b.spec->parent && j.spec->type != JointType::Free &&
                taken.insert({int(b.parent), int(b.child)}).second)
                adds = true;
        addsJointReaction_.push_back(adds);
    }
}

std::vector<InterfaceLoad> InterfaceLoads::calcLoads(const State& s) const {
    Vector_<SpatialVec> reactions;
    model_.matter().calcMobilizerReactionForces(s, reactions);
    return calcLoads(s, reactions);
}

std::vector<InterfaceLoad> InterfaceLoads::calcLoads(const State& s, const Vector_<SpatialVec>& reactions) const {
    std::vector<InterfaceLoad> out;
    out.reserve(model_.bushings().size() + model_.joints().size());
    for (std::size_t i = 0; i < model_.bushings().size(); ++i) {
        const ModelBushing& b = model_.bushings()[i];
        if (b.spec->load_name.empty() && b.spec->child_frame_load_name.empty()) continue;
        const BushingSample sample = b.force->calcSample(s);
        InterfaceLoad l{b.spec->load_name, b.spec->child_frame_load_name, b.parent, b.child, sample.point_G,
                        -(sample.R_GA * sample.load.force_A), -(sample.R_GA * sample.load.moment_A)};
        if (addsJointReaction_[i]) {
            const InterfaceLoad r = jointReactionOnParent(model_.matter(), s, b.child, reactions);
            l.force_G += r.force_G;
            l.moment_G += r.moment_G + cross(r.point_G - l.point_G, r.force_G);
        }
        out.push_back(l);
    }
    for (const auto& j : model_.joints()) {
        if (j.spec->load_name.empty()) continue;
        InterfaceLoad l = jointReactionOnParent(model_.matter(), s, j.child, reactions);
        l.name = j.spec->load_name;
        out.push_back(l);
    }
    return out;
}

InterfaceLoad InterfaceLoads::calcHubLoad(const State& s, const ModelStation& station) const {
    for (const InterfaceLoad& l : calcLoads(s))
        if (l.child == station.hub) return l;
    return {};
}

void InterfaceLoads::addChannels(TimeHistory& h) const {
    for (const auto& b : model_.bushings())
        if (!b.spec->child_frame_load_name.empty()) {
            addSix(h, b.spec->child_frame_load_name);
            h.add(b.spec->child_frame_load_name + "_Fmag", "N");
        }
    for (const auto& b : model_.bushings())
        if (!b.spec->load_name.empty()) addSix(h, b.spec->load_name);
    for (const auto& j : model_.joints())
        if (!j.spec->load_name.empty()) addSix(h, j.spec->load_name);
    for (const auto& c : model_.cylinders()) {
        h.add(c.spec->name + "_F", "N");
        h.add(c.spec->name + "_p_cap", "Pa");
        h.add(c.spec->name + "_p_rod", "Pa");
        h.add(c.spec->name + "_x", "m");
    }
    addLiftChannels(model_, h);
    for (const auto& t : model_.contacts().tyres())
        for (const char* surface : {"ground", "obstacle"}) {
            h.add("tyre_" + t.name + "_" + surface + "_Fn", "N");
            h.add("tyre_" + t.name + "_" + surface + "_Ft", "N");
        }
}

void InterfaceLoads::appendSample(const State& s, TimeHistory& h) const {
    appendSample(s, model_.contacts().calcContacts(s), h);
}

void InterfaceLoads::appendSample(const State& s, const std::vector<TyreContactSample>& contacts,
                                  TimeHistory& h) const {
    Vector_<SpatialVec> reactions;
    model_.matter().calcMobilizerReactionForces(s, reactions);
    const std::vector<InterfaceLoad> loads = calcLoads(s, reactions);
    std::size_t column = 0;
    auto put = [&](double v) { h.channels[column++].values.push_back(v); };
    auto putIn = [&](MobilizedBodyIndex frame, const InterfaceLoad& l) {
        const Rotation& R = model_.matter().getMobilizedBody(frame).getBodyRotation(s);
        const Vec3 f = ~R * l.force_G, m = ~R * l.moment_G;
        for (int i = 0; i < 3; ++i) put(f[i]);
        for (int i = 0; i < 3; ++i) put(m[i]);
        return f.norm();
    };
    // The same order as addChannels: hub loads in the child frame, then parent-frame
    // bushing loads, then joints (the bushing entries of `loads` come first, in order),
    // then the tilt cylinders, the lift.
    for (const auto& l : loads)
        if (!l.childFrameName.empty()) put(putIn(l.child, l));
    for (const auto& l : loads)
        if (!l.name.empty()) putIn(l.parent, l);
    for (const auto& c : model_.cylinders()) {
        const HeldCylinder::Reading r = c.force->read(s);
        put(r.force_N);
        put(r.column.capPressure_Pa);
        put(r.column.rodPressure_Pa);
        put(r.extension_m);
    }
    appendLiftSample(model_, s, reactions, put);
    for (const auto& c : contacts)
        for (const ContactSample* k : {&c.ground, &c.obstacle}) {
            put(k->normalForce_N);
            put(k->tangentialForce_N);
        }
}

}  // namespace forkbench
