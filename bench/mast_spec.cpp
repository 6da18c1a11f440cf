#include "bench/mast_spec.h"

#include "bench/mast_lift_spec.h"

#include "common/errors.h"
#include "common/message_text.h"
#include "common/number_format.h"

#include <cmath>
#include <set>

namespace forkbench {

namespace {

/// The joint that hangs the mast body, const or not as the spec; `where` names the field.
template <class Spec>
auto& mastJointOf(Spec& spec, const std::string& where) {
    if (auto* j = findJointHanging(spec, spec.mast.body)) return *j;
    throw InputError(where + ": no joint hangs the body " + quoteForMessage(spec.mast.body));
}

}  // namespace

void readMastSpec(const JsonObject& o, VehicleSpec& spec) {
    MastSpec& m = spec.mast;
    m.model = o.getChoice("model", {"rigid", "tilting"}, "rigid") == "tilting" ? MastModel::Tilting : MastModel::Rigid;
    m.body = o.getString("body", "mast");
    m.pivot_m = o.getVec3("pivot_m");
    for (const JsonObject& c : o.getObjectArray("tilt_cylinders", true)) {
        TiltCylinderSpec t;
        t.name = c.getString("name");
        t.parent_point_m = c.getVec3("parent_point_m");
        t.mast_point_m = c.getVec3("mast_point_m");
        c.rejectUnknownKeys();
        m.tilt_cylinders.push_back(t);
    }
    const JsonObject cyl = o.getObject("tilt_cylinder");
    HeldCylinderSpec& h = m.cylinder;
    h.bore_m = cyl.getNumber("bore_m", 0.01, 1.0);
    h.rod_m = cyl.getNumber("rod_m", 0.005, 1.0);
    if (!(h.rod_m < h.bore_m))
        throw InputError(cyl.where("rod_m") + ": " + formatNumber(h.rod_m) + " m must be less than the bore " +
                         formatNumber(h.bore_m) + " m");
    h.stroke_m = cyl.getNumber("stroke_m", 0.01, 5.0);
    h.retracted_length_m = cyl.getNumber("retracted_length_m", 0.05, 10.0);
    h.dead_volume_m3 = cyl.getNumber("dead_volume_m3", 1e-6, 0.1);
    h.bulk_modulus_Pa = cyl.getNumber("bulk_modulus_Pa", 1e7, 3e9);
    h.precharge_Pa = cyl.getNumber("precharge_Pa", 0.0, 5e7);
    h.seal_damping_N_s_per_m = cyl.getNumber("seal_damping_N_s_per_m", 0.0, 1e8);
    cyl.allow("source");
    cyl.rejectUnknownKeys();
    if (const auto lateral = o.findObject("lateral")) {
        m.lateral.stiffness_N_m_per_rad = lateral->getNumber("stiffness_N_m_per_rad", 1e4, 1e11);
        m.lateral.damping_N_m_s_per_rad = lateral->getNumber("damping_N_m_s_per_rad", 0.0, 0.0, 1e9);
        lateral->allow("source");
        lateral->rejectUnknownKeys();
    }
    if (const auto lift = o.findObject("lift")) readMastLiftSpec(*lift, spec);
    o.allow("source");
    o.allow("description");
    o.rejectUnknownKeys();

    JointSpec& joint = mastJointOf(spec, o.where("body"));
    for (std::size_t i = 0; i < m.tilt_cylinders.size(); ++i) {
        const TiltCylinderSpec& t = m.tilt_cylinders[i];
        const double x = calcDistance_m(t.parent_point_m, t.mast_point_m) - h.retracted_length_m;
        if (x < 0 || x > h.stroke_m)
            throw InputError(o.where("tilt_cylinders") + "[" + std::to_string(i) + "] " + quoteForMessage(t.name) +
                             ": its attachments are " + formatSignificant(x + h.retracted_length_m, 4) +
                             " m apart, outside the cylinder's " + formatSignificant(h.retracted_length_m, 4) +
                             " to " + formatSignificant(h.retracted_length_m + h.stroke_m, 4) +
                             " m (retracted_length_m + stroke_m)");
    }
    if (m.model == MastModel::Tilting) {
        if (m.tilt_cylinders.empty())
            throw InputError(o.where("tilt_cylinders") + ": a tilting mast needs its tilt cylinders");
        joint.type = m.sways() ? JointType::Universal : JointType::Pin;
        joint.location_m = m.pivot_m;
        joint.axis = {0, 1, 0};
    }
}

double calcDistance_m(const Vec3d& a, const Vec3d& b) {
    double s = 0;
    for (int i = 0; i < 3; ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
    return std::sqrt(s);
}

const JointSpec* findJointHanging(const VehicleSpec& spec, const std::string& child) {
    for (const JointSpec& j : spec.joints)
        if (j.child == child) return &j;
    return nullptr;
}

JointSpec* findJointHanging(VehicleSpec& spec, const std::string& child) {
    return const_cast<JointSpec*>(findJointHanging(static_cast<const VehicleSpec&>(spec), child));
}

std::set<std::string> findCarriedBodies(const VehicleSpec& spec, const std::string& body) {
    std::set<std::string> carried{body};
    for (bool grew = true; grew;) {
        grew = false;
        for (const JointSpec& j : spec.joints)
            if (carried.count(j.parent) && carried.insert(j.child).second) grew = true;
    }
    return carried;
}

const JointSpec& findMastJoint(const VehicleSpec& spec) { return mastJointOf(spec, spec.file + ": mast.body"); }

double calcMastWeightMoment_N_m(const VehicleSpec& spec) {
    const std::set<std::string> carried = findCarriedBodies(spec, spec.mast.body);
    double moment = 0;
    for (const BodySpec& b : spec.bodies)
        if (carried.count(b.name)) moment += b.mass.mass_kg * spec.gravity_mps2 * (b.mass.com_m[0] - spec.mast.pivot_m[0]);
    return moment;
}

std::vector<TiltCylinderReference> calcTiltCylinderReferences(const VehicleSpec& spec) {
    const MastSpec& m = spec.mast;
    // Each cylinder's lever: the y moment about the pivot of a unit push on the mast end.
    double levers = 0;
    std::vector<TiltCylinderReference> refs;
    for (const TiltCylinderSpec& t : m.tilt_cylinders) {
        const double L = calcDistance_m(t.parent_point_m, t.mast_point_m);
        const double ex = (t.mast_point_m[0] - t.parent_point_m[0]) / L, ez = (t.mast_point_m[2] - t.parent_point_m[2]) / L;
        const double rx = t.mast_point_m[0] - m.pivot_m[0], rz = t.mast_point_m[2] - m.pivot_m[2];
        levers += rz * ex - rx * ez;
        refs.push_back({L - m.cylinder.retracted_length_m, 0.0});
    }
    if (std::abs(levers) < 1e-6)
        throw InputError(spec.file + ": mast.tilt_cylinders: their lines pass through the pivot: they cannot hold the mast");
    const double push = -calcMastWeightMoment_N_m(spec) / levers;
    for (auto& r : refs) r.push_N = push;
    return refs;
}

}  // namespace forkbench
