#include "bench/run_start.h"

#include "bench/interface_loads.h"
#include "bench/rolling_start.h"
#include "bench/run_integration.h"
#include "bench/static_equilibrium.h"
#include "common/errors.h"

#include <sstream>

namespace forkbench {

using namespace SimTK;

void requireSettleCoversPadding(const VehicleSpec& spec, double padding_s, const std::string& record) {
    if (spec.drive.settle_s >= padding_s) return;
    std::ostringstream msg;
    msg << spec.file << ": drive.settle_s: value " << spec.drive.settle_s << " s is shorter than the " << padding_s
        << " s simulated before " << record << " (expected at least that)";
    throw InputError(msg.str());
}

RunStart startRunAtSpeed(const ForkliftModel& model, double V, double until_s, long maxSteps,
                         const std::function<void(const std::string&)>& say) {
    const VehicleSpec& spec = model.spec();
    RunStart run;
    say("static equilibrium");
    const EquilibriumResult eq = calcStaticEquilibrium(model);
    State rest = eq.state;
    model.system().realize(rest, Stage::Acceleration);
    run.equilibrium = rest;
    const InterfaceLoads loads(model);
    const std::vector<TyreContactSample> restContacts = model.contacts().calcContacts(rest);
    for (const auto& st : model.stations()) {
        StationStatics st0{st.spec->name, loads.calcHubLoad(rest, st).force_G.norm(), 0.0};
        for (int i : st.tyreIndices) st0.tyreLoad_N += restContacts[i].ground.normalForce_N;
        run.statics.push_back(st0);
    }
    run.rollingRadius_m = model.calcRollingRadius(rest);
    if (run.rollingRadius_m == 0) throw InputError(spec.file + ": wheel_stations: no station is driven");

    State s = rest;
    model.setDriveTarget(s, V, run.rollingRadius_m);
    s.setTime(0);
    if (spec.drive.start == DriveStart::Rolling) setRollingStart(model, s, V, run.rollingRadius_m, spec.drive.ramp_s);
    run.start_s = s.getTime();
    run.integrator = makeIntegrator(model.system(), spec.solver);
    run.stepper = std::make_unique<TimeStepper>(model.system(), *run.integrator);
    run.stepper->initialize(s);
    const std::string kmh = std::to_string(V * 3.6).substr(0, 5) + " km/h";
    say(spec.drive.start == DriveStart::Rolling ? "rolling at " + kmh : "run-up to " + kmh);
    // In chunks: CPodes gives up on one report interval after 500 internal steps.
    for (double t = s.getTime() + 0.1; t < until_s; t += 0.1) advanceTo(*run.stepper, *run.integrator, t, maxSteps);
    advanceTo(*run.stepper, *run.integrator, until_s, maxSteps);
    return run;
}

}  // namespace forkbench
