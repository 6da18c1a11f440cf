// obstacle_edge: a refined tyre-obstacle contact on the obstacle's edge. The sharp
// trapezoid makes the contact normal jump as the tyre rolls over an edge; the study could
// not reproduce the first phase of the front impact and suggested a better contact model.
// Here the edges are rounded (the tyre wraps a finite radius) and the obstacle contact's
// damping builds over a deeper penetration, so the force turns smoothly.
#include "bench/extensions/catalogue.h"
#include "common/number_format.h"

#include <algorithm>
#include <cmath>

namespace forkbench::extensions {
namespace {

class ObstacleEdge : public ModelExtension {
public:
    std::string id() const override { return "obstacle_edge"; }
    std::string description() const override {
        return "a refined tyre-obstacle contact on the obstacle's edges (rounded edge, gradual damping)";
    }
    std::vector<ExtensionParameter> parameters() const override {
        return {{"edge_radius_m", 0.01, 0.0, 0.03, false, "effective rounding radius of the obstacle's edges"},
                {"full_damping_depth_m", 0.005, 1e-4, 0.02, true, "obstacle contact's full-damping penetration"}};
    }
    std::map<std::string, double> neutralValues(const VehicleSpec& base) const override {
        std::map<std::string, double> v = {{"edge_radius_m", 0.0}};  // the sharp trapezoid
        if (!base.contacts.empty()) v["full_damping_depth_m"] = base.contacts.begin()->second.obstacle.full_damping_depth_m;
        return v;
    }
    ExtensionSignature signature(const VehicleSpec&, const TestDefinition& test) const override {
        // The edge shapes the impact pulse itself, its height (low band) and its rise (high
        // band): every hub, from just before each tyre meets the obstacle until it has rolled
        // over it (the obstacle's length plus a tyre's contact patch, about its height's
        // chord, at the test's speed), in the whole band.
        const ObstacleDefinition& o = test.obstacle;
        const double length_m = o.shape == ObstacleShape::Trapezoid ? o.top_width_m + 2 * o.ramp_width_m : 0.3;
        const double crossing_s = (length_m + 0.1) / std::max(test.speed_mps(), 0.1);
        ExtensionSignature s;
        s.channels = hubChannels(test, HubAxle::Both, true, true);
        s.windows = {{SignatureAnchor::FrontImpact, 0.05, 0.0, false, crossing_s},
                     {SignatureAnchor::RearImpact, 0.05, 0.0, false, crossing_s}};
        s.low_hz = 0;
        s.high_hz = 0;
        s.effectParameters = {"edge_radius_m", "full_damping_depth_m"};
        s.why = "the edge rounding and the contact's damping depth shape each impact pulse: every hub during the " +
                formatSignificant(crossing_s, 3) + " s a tyre takes to roll over the obstacle, whole band";
        return s;
    }
    void apply(VehicleSpec& spec, const std::map<std::string, double>& v) const override {
        spec.obstacle_edge_radius_m = v.at("edge_radius_m");
        for (auto& [axle, laws] : spec.contacts) laws.obstacle.full_damping_depth_m = v.at("full_damping_depth_m");
    }
};

}  // namespace
std::unique_ptr<ModelExtension> makeObstacleEdge() { return std::make_unique<ObstacleEdge>(); }
}  // namespace forkbench::extensions
