// battery_rattle: the battery is not bolted; it rests on a flat flange at the bottom of
// its bay (the study, section 1). It can slide within its play to the bay walls against
// friction, knock on the walls, lift under -1 g and slam back.
#include "bench/extensions/catalogue.h"

namespace forkbench::extensions {
namespace {

class BatteryRattle : public ModelExtension {
public:
    std::string id() const override { return "battery_rattle"; }
    std::string description() const override {
        return "the battery only rests on its flange: it slides, knocks on its bay walls, lifts and slams back";
    }
    std::vector<ExtensionParameter> parameters() const override {
        return {{"gap_m", 0.004, 0.0, 0.02, false, "play to the bay walls, each side (x and y)"},
                {"support_stiffness_N_per_m", 5e7, 1e6, 1e9, true, "flange contact stiffness (vertical)"},
                {"support_damping_N_s_per_m", 5e4, 1e2, 1e6, true, "flange contact damping (vertical)"},
                {"friction_mu", 0.3, 0.0, 1.0, false, "sliding friction battery tray on steel flange"}};
    }
    std::map<std::string, double> neutralValues(const VehicleSpec&) const override {
        // No play, a stiff and well-damped flange that holds by friction: the welded battery
        // (67 Hz, 40 % damped on 5e8 N/m). Not the bound 1e9: there the static solve stalls
        // (finite-difference Newton on a contact 3e5 s^-2 stiff with the flange's kink), so a
        // candidate's neutral start would fail and its screening begin elsewhere.
        return {{"gap_m", 0.0}, {"support_stiffness_N_per_m", 5e8}, {"support_damping_N_s_per_m", 1e6}, {"friction_mu", 1.0}};
    }
    ExtensionSignature signature(const VehicleSpec& base, const TestDefinition& test) const override {
        // The battery knocks on its flange and its bay walls: the chassis and the cabin
        // floor above the bay are the sensors nearest it.
        const ExtensionParameter k = parameters()[1];
        std::vector<std::string> channels = sensorChannels(test.chassis_sensor, true, true);
        for (const std::string& c : sensorChannels(test.cabin_sensor, true, true)) channels.push_back(c);
        return knockSignature(channels, k.lower, k.upper, base.body("battery").mass.mass_kg,
                              {"gap_m", "support_stiffness_N_per_m"}, "the battery on its flange");
    }
    void apply(VehicleSpec& spec, const std::map<std::string, double>& v) const override {
        JointSpec& seat = jointOf(spec, "battery", id());
        const BodySpec& battery = spec.body("battery");
        BushingLawSpec law;
        law.law = BushingLawType::Support;
        const double k = v.at("support_stiffness_N_per_m"), c = v.at("support_damping_N_s_per_m");
        // The walls are steel like the flange; resting flat: rocking stiffness of the
        // flange contact spread over the battery's footprint (about k l^2 / 12).
        law.stiffness_translation_N_per_m = {k, k, k};
        law.damping_translation_N_s_per_m = {c, c, c};
        const double I = battery.mass.inertia_kgm2[0][0] + battery.mass.inertia_kgm2[1][1];
        const double l2 = 12.0 * I / (2.0 * battery.mass.mass_kg);  // about the footprint's size squared
        law.stiffness_rotation_N_m_per_rad = {k * l2 / 12, k * l2 / 12, k * l2 / 12};
        law.damping_rotation_N_m_s_per_rad = {c * l2 / 12, c * l2 / 12, c * l2 / 12};
        law.gap_translation_m = {v.at("gap_m"), v.at("gap_m"), 0.0};
        law.friction_mu = v.at("friction_mu");
        freeJointWithBushing(spec, seat, law);
    }
};

}  // namespace
std::unique_ptr<ModelExtension> makeBatteryRattle() { return std::make_unique<BatteryRattle>(); }
}  // namespace forkbench::extensions
