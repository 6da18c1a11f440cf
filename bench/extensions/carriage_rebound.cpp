// carriage_rebound: the fork carriage sits on its mast stops and can bounce off them
// (in earlier tests it rebounded and excited local mast modes, so it was strapped).
#include "bench/extensions/catalogue.h"

namespace forkbench::extensions {
namespace {

class CarriageRebound : public ModelExtension {
public:
    std::string id() const override { return "carriage_rebound"; }
    std::string description() const override {
        return "the fork carriage rests on a unilateral support on the mast and can bounce off it";
    }
    std::vector<ExtensionParameter> parameters() const override {
        return {{"support_stiffness_N_per_m", 2e7, 1e5, 1e9, true, "carriage stop stiffness (vertical)"},
                {"support_damping_N_s_per_m", 2e4, 1e2, 1e6, true, "carriage stop damping"},
                {"strap_preload_N", 1e2, 1e2, 1e5, true,
                 "force holding the carriage on its stop beyond its weight (straps, chain tension; 100 N: free)"}};
    }
    std::map<std::string, double> neutralValues(const VehicleSpec&) const override {
        // A stiff stop, damped near critically so that it does not ring inside the record's
        // band, strapped down with 100 kN (about 20 g for a carriage of half a tonne): the
        // rigid carriage of the base model. Without the strap even an infinitely stiff stop
        // lets the carriage go when the mast falls faster than g. (300 kN stalls the static
        // solve: the stop must be compressed 0.3 mm from a start where it has no stiffness.)
        return {{"support_stiffness_N_per_m", 1e9}, {"support_damping_N_s_per_m", 1e6}, {"strap_preload_N", 1e5}};
    }
    ExtensionSignature signature(const VehicleSpec& base, const TestDefinition& test) const override {
        // The carriage with its forks bounces on the mast over the front axle: the front
        // hubs carry the mast, the chassis the rest.
        const ExtensionParameter k = parameters()[0];
        std::vector<std::string> channels = hubChannels(test, HubAxle::Front, true, true);
        for (const std::string& c : sensorChannels(test.chassis_sensor, true, false)) channels.push_back(c);
        // The strap's lower bound is the free carriage, the effect itself, not an absorbing
        // end: only the stop's soft end (a carriage on a 1.5 Hz spring) is watched.
        return knockSignature(channels, k.lower, k.upper, assemblyMass_kg(base, "carriage"),
                              {"support_stiffness_N_per_m"}, "the carriage and forks on the mast stop");
    }
    void apply(VehicleSpec& spec, const std::map<std::string, double>& v) const override {
        JointSpec& mount = jointOf(spec, "carriage", id());
        const double k = v.at("support_stiffness_N_per_m"), c = v.at("support_damping_N_s_per_m");
        BushingLawSpec law;
        law.law = BushingLawType::Support;
        // Guided by the mast's rollers in x and y (stiff, no play); free to lift in z.
        law.stiffness_translation_N_per_m = {50 * k, 50 * k, k};
        law.damping_translation_N_s_per_m = {10 * c, 10 * c, c};
        law.stiffness_rotation_N_m_per_rad = {50 * k, 50 * k, 50 * k};
        law.damping_rotation_N_m_s_per_rad = {10 * c, 10 * c, 10 * c};
        law.support_preload_N = v.at("strap_preload_N");
        mount.type = JointType::Translation;
        BushingSpec b;
        b.name = "carriage_support";
        b.parent = mount.parent;
        b.child = mount.child;
        b.location_m = mount.location_m;
        b.law = law;
        b.load_name = mount.load_name;
        mount.load_name.clear();
        spec.bushings.push_back(b);
    }
};

}  // namespace
std::unique_ptr<ModelExtension> makeCarriageRebound() { return std::make_unique<CarriageRebound>(); }
}  // namespace forkbench::extensions
