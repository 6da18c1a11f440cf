// obstacle_edge: a refined tyre-obstacle contact on the obstacle's edge. The sharp
// trapezoid makes the contact normal jump as the tyre rolls over an edge; the study could
// not reproduce the first phase of the front impact and suggested a better contact model.
// Here the edges are rounded (the tyre wraps a finite radius) and the obstacle contact's
// damping builds over a deeper penetration, so the force turns smoothly.
#include "bench/extensions/catalogue.h"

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
    void apply(VehicleSpec& spec, const std::map<std::string, double>& v) const override {
        spec.obstacle_edge_radius_m = v.at("edge_radius_m");
        for (auto& [axle, laws] : spec.contacts) laws.obstacle.full_damping_depth_m = v.at("full_damping_depth_m");
    }
};

}  // namespace
std::unique_ptr<ModelExtension> makeObstacleEdge() { return std::make_unique<ObstacleEdge>(); }
}  // namespace forkbench::extensions
