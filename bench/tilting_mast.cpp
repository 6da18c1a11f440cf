#include "bench/tilting_mast.h"

namespace forkbench {

using namespace SimTK;

std::vector<ModelCylinder> addTiltCylinders(const VehicleSpec& spec, const SimbodyMatterSubsystem& matter,
                                            GeneralForceSubsystem& forces,
                                            const std::map<std::string, MobilizedBodyIndex>& bodies,
                                            const std::map<std::string, Vec3d>& origins) {
    std::vector<ModelCylinder> out;
    if (spec.mast.model != MastModel::Tilting) return out;
    const JointSpec& joint = findMastJoint(spec);
    const std::vector<TiltCylinderReference> refs = calcTiltCylinderReferences(spec);
    auto inBody = [&](const std::string& body, const Vec3d& p) { return toBodyStation(origins, body, p); };
    for (std::size_t i = 0; i < spec.mast.tilt_cylinders.size(); ++i) {
        const TiltCylinderSpec& t = spec.mast.tilt_cylinders[i];
        auto* impl = new HeldCylinder(matter.getMobilizedBody(bodies.at(joint.parent)), inBody(joint.parent, t.parent_point_m),
                                      matter.getMobilizedBody(bodies.at(spec.mast.body)), inBody(spec.mast.body, t.mast_point_m),
                                      spec.mast.cylinder, refs[i].extension_m, refs[i].push_N);
        Force::Custom(forces, impl);  // the force subsystem owns impl
        out.push_back({&t, impl});
    }
    if (spec.mast.sways()) {
        const MobilizedBody& mast = matter.getMobilizedBody(bodies.at(spec.mast.body));
        Force::MobilityLinearSpring(forces, mast, MobilizerQIndex(0), spec.mast.lateral.stiffness_N_m_per_rad, 0.0);
        if (spec.mast.lateral.damping_N_m_s_per_rad > 0)
            Force::MobilityLinearDamper(forces, mast, MobilizerUIndex(0), spec.mast.lateral.damping_N_m_s_per_rad);
    }
    return out;
}

}  // namespace forkbench
