// Extensions in the bump run change the response the way their physics says.
#include "bench/extensions/model_extension.h"
#include "bench/interface_loads.h"
#include "bench/static_equilibrium.h"
#include "measurement/simulation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

using namespace forkbench;

namespace {
const std::string kData = FORKBENCH_DATA_DIR;

SimulationOutcome run(VehicleSpec spec) {
    TestDefinition test = readTestDefinition(kData + "/tests/traigo80-bump-11kmh");
    test.record_length_s = 2.6;  // front impact, flight, landing and rear impact
    SimulationOptions options;
    options.computeModes = false;
    return simulateBumpTest(spec, test, options);
}

VehicleSpec vehicleWith(const std::string& setting) {
    VehicleSpec spec = readVehicleSpec(kData + "/vehicles/traigo80/vehicle.json");
    if (!setting.empty()) applyExtensions(spec, {parseExtensionSetting(setting)}, "test");
    return spec;
}

double minimum(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }
}  // namespace

TEST(ExtensionRuns, FreeBatteryLosesContactInFreeFallAndSlamsBack) {
    // The whole truck dropped 0.15 m from its static pose: during the fall the flange
    // carries (almost) nothing; the landing presses the battery in with more than its weight.
    const ForkliftModel model(vehicleWith("battery_rattle"), ObstacleDefinition{});
    const EquilibriumResult eq = calcStaticEquilibrium(model);
    SimTK::State s = eq.state;
    const SimTK::MobilizedBody& chassis = model.matter().getMobilizedBody(model.rootBody());
    s.updQ()[SimTK::QIndex(chassis.getFirstQIndex(s) + 5)] += 0.15;  // every body rides on the chassis
    const InterfaceLoads loads(model);
    SimTK::CPodesIntegrator integ(model.system(), SimTK::CPodes::BDF, SimTK::CPodes::Newton);
    integ.setAccuracy(1e-4);
    integ.setMaximumStepSize(1e-3);
    SimTK::TimeStepper ts(model.system(), integ);
    ts.initialize(s);
    const double weight = 2824 * 9.81;
    double minFalling = 1e300, maxLanding = 0;
    for (double t = 0.005; t < 0.6; t += 0.005) {
        ts.stepTo(t);
        const SimTK::State& st = integ.getState();
        model.system().realize(st, SimTK::Stage::Acceleration);
        double fz = 0;
        for (const InterfaceLoad& l : loads.calcLoads(st))
            if (l.name == "battery") fz = -l.force_G[2];  // what the flange carries
        if (t < 0.12) minFalling = std::min(minFalling, std::abs(fz));  // sqrt(2 h / g) = 0.175 s of fall
        maxLanding = std::max(maxLanding, fz);
    }
    EXPECT_LT(minFalling, 0.02 * weight);
    EXPECT_GT(maxLanding, 1.5 * weight);
}

TEST(ExtensionRuns, ImposedExcitationCannotLiftOffAndTyreLiftoffCan) {
    VehicleSpec imposed = vehicleWith("");
    imposed.excitation = Excitation::Imposed;
    const SimulationOutcome held = run(imposed);
    // The imposed road pulls the wheel down where a tyre would have left the ground.
    EXPECT_LT(minimum(held.run.loads.get("tyre_FL1_ground_Fn").values), 0.0);
    const SimulationOutcome free = run(vehicleWith(""));
    EXPECT_GE(minimum(free.run.loads.get("tyre_FL1_ground_Fn").values), 0.0);
    EXPECT_FALSE(findLiftoffIntervals(free.run.loads, free.run.statics.empty() ? WheelStationSpec{} : vehicleWith("").stations[0]).empty());
}

// Play and unilateral supports make the static problem non-smooth: a joint inside its dead
// band has (almost) no stiffness until the play is taken up. The equilibrium must still be
// be found (these values made a plain damped Newton stall at a kink) and the tyres carry
// the whole weight.
TEST(ExtensionRuns, EquilibriumTakesUpThePlayOfDeadBandsAndSupports) {
    for (const std::string setting :
         {"rear_backlash:gap_m=0.0016,stiffness_N_per_m=1.3e8,damping_N_s_per_m=5e3",
          "battery_rattle:gap_m=0.0032,support_stiffness_N_per_m=8e7,support_damping_N_s_per_m=6e3,friction_mu=0.6"}) {
        const VehicleSpec spec = vehicleWith(setting);
        const ForkliftModel model(spec, ObstacleDefinition{});
        EquilibriumResult eq = calcStaticEquilibrium(model);
        EXPECT_LT(eq.maxResidual, 1e-7) << setting;
        model.system().realize(eq.state, SimTK::Stage::Acceleration);
        const auto contacts = model.contacts().calcContacts(eq.state);
        double load = 0;
        for (const auto& c : contacts) load += c.ground.normalForce_N;
        const double weight = spec.totalMass_kg() * spec.gravity_mps2;
        EXPECT_NEAR(load, weight, 1e-5 * weight) << setting;
    }
}

TEST(ExtensionRuns, NeutralValuesReproduceTheBaseModel) {
    // The diagnosis starts every candidate at its neutral values so that it never fits worse
    // than the model it extends: there each extension must give the base model's record.
    // A joint made stiff must also be damped, or it rings inside the record's band; a
    // carriage stop must also be strapped, or it lets go when the mast falls faster than g.
    const SimulationOutcome base = run(vehicleWith(""));
    for (const auto& e : extensionCatalogue()) {
        if (e->id() == "tyre_liftoff") continue;  // extends the imposed-road model, not this one
        const VehicleSpec spec0 = vehicleWith("");
        ExtensionSetting setting{e->id(), {}};
        for (const ExtensionParameter& p : e->parameters()) setting.values[p.name] = p.defaultValue;
        for (const auto& [key, value] : e->neutralValues(spec0)) setting.values[key] = value;
        VehicleSpec spec = spec0;
        applyExtensions(spec, {setting}, "test");
        SimulationOutcome o;
        try {
            o = run(spec);
        } catch (const std::exception& x) {
            ADD_FAILURE() << e->id() << " at its neutral values: " << x.what();
            continue;
        }
        double sum = 0, ref = 0;
        std::size_t n = 0;
        for (const Channel& c : base.run.channels.channels) {
            const auto& a = c.values;
            const auto& b = o.run.channels.get(c.name).values;
            for (std::size_t k = 0; k < a.size(); ++k) {
                sum += (a[k] - b[k]) * (a[k] - b[k]);
                ref += a[k] * a[k];
                ++n;
            }
        }
        const double diff = std::sqrt(sum / static_cast<double>(n)), level = std::sqrt(ref / static_cast<double>(n));
        std::cout << e->id() << ": neutral differs from the base by " << diff << " m/s^2 RMS (record " << level << ")\n";
        EXPECT_LT(diff, 0.02 * level) << e->id();
    }
}
