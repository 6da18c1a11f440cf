// rear_backlash: play in the rear swing-axle pivot and the steering joints (the study
// names it as the likely reason the rear channels repeat worse than the fronts).
#include "bench/extensions/catalogue.h"

namespace forkbench::extensions {
namespace {

class RearBacklash : public ModelExtension {
public:
    std::string id() const override { return "rear_backlash"; }
    std::string description() const override {
        return "play (dead band) in the rear swing-axle pivot and steering joints";
    }
    std::vector<ExtensionParameter> parameters() const override {
        return {{"gap_m", 0.002, 0.0, 0.01, false, "play at the pivot in every direction"},
                {"stiffness_N_per_m", 3e8, 1e6, 1e10, true, "contact stiffness once the play is taken up"},
                {"damping_N_s_per_m", 2e5, 1e2, 1e7, true, "contact damping once engaged"}};
    }
    std::map<std::string, double> neutralValues(const VehicleSpec&) const override {
        return {{"gap_m", 0.0}, {"stiffness_N_per_m", 1e10}};  // no play, a rigid pin
    }
    ExtensionSignature signature(const VehicleSpec& base, const TestDefinition& test) const override {
        // The swing axle with its knuckles, hubs and wheels knocks in the pivot: the rear
        // hubs are the sensors on it, the chassis the one across the pin.
        const ExtensionParameter k = parameters()[1];
        std::vector<std::string> channels = hubChannels(test, HubAxle::Rear, true, true);
        for (const std::string& c : sensorChannels(test.chassis_sensor, true, false)) channels.push_back(c);
        return knockSignature(channels, k.lower, k.upper, assemblyMass_kg(base, "rear_axle"), {"gap_m", "stiffness_N_per_m"},
                              "the rear axle assembly in its pivot");
    }
    void apply(VehicleSpec& spec, const std::map<std::string, double>& v) const override {
        JointSpec& pivot = jointOf(spec, "rear_axle", id());
        const double k = v.at("stiffness_N_per_m"), c = v.at("damping_N_s_per_m"), gap = v.at("gap_m");
        // The pin's swing axis stays free; the other rotations bear on the pivot's two
        // bushes about half a metre apart, so their play and stiffness follow from the
        // translational ones over that lever.
        const double lever = 0.5;
        BushingLawSpec law;
        law.law = BushingLawType::DeadBand;
        law.stiffness_translation_N_per_m = {k, k, k};
        law.damping_translation_N_s_per_m = {c, c, c};
        Vec3d kr{k * lever * lever, k * lever * lever, k * lever * lever};
        Vec3d cr{c * lever * lever, c * lever * lever, c * lever * lever};
        Vec3d gr{gap / lever, gap / lever, gap / lever};
        for (int i = 0; i < 3; ++i)
            if (std::abs(pivot.axis[i]) > 0.9) kr[i] = cr[i] = gr[i] = 0.0;  // the swing axis
        law.stiffness_rotation_N_m_per_rad = kr;
        law.damping_rotation_N_m_s_per_rad = cr;
        law.gap_translation_m = {gap, gap, gap};
        law.gap_rotation_rad = gr;
        freeJointWithBushing(spec, pivot, law);
    }
};

}  // namespace
std::unique_ptr<ModelExtension> makeRearBacklash() { return std::make_unique<RearBacklash>(); }
}  // namespace forkbench::extensions
