#include "bench/run_integration.h"

#include "common/errors.h"

#include <cmath>
#include <sstream>

namespace forkbench {

using namespace SimTK;

std::unique_ptr<Integrator> makeIntegrator(const MultibodySystem& system, const SolverSpec& solver) {
    std::unique_ptr<Integrator> integ;
    if (solver.integrator == "cpodes") integ = std::make_unique<CPodesIntegrator>(system, CPodes::BDF, CPodes::Newton);
    else if (solver.integrator == "rkmerson") integ = std::make_unique<RungeKuttaMersonIntegrator>(system);
    else integ = std::make_unique<RungeKutta3Integrator>(system);
    integ->setAccuracy(solver.accuracy);
    integ->setMaximumStepSize(solver.max_step_s);
    integ->setReturnEveryInternalStep(false);
    integ->setAllowInterpolation(true);
    return integ;
}

void advanceTo(TimeStepper& stepper, Integrator& integ, double t, long maxSteps) {
    Integrator::SuccessfulStepStatus status;
    try {
        status = stepper.stepTo(t);
    } catch (const std::exception& e) {
        std::ostringstream msg;
        msg << "integration failed at t = " << integ.getTime() << " s: " << e.what();
        throw ComputationError(msg.str());
    }
    if (status == Integrator::EndOfSimulation || integ.isSimulationOver()) {
        std::ostringstream msg;
        msg << "integration stopped at t = " << integ.getTime() << " s: "
            << Integrator::getTerminationReasonString(integ.getTerminationReason());
        throw ComputationError(msg.str());
    }
    if (maxSteps > 0 && integ.getNumStepsTaken() > maxSteps) {
        std::ostringstream msg;
        msg << "step budget exhausted at t = " << integ.getTime() << " s: " << integ.getNumStepsTaken()
            << " integrator steps, the budget is " << maxSteps;
        throw ComputationError(msg.str());
    }
}

void checkSane(const ForkliftModel& model, const State& s, const std::vector<TyreContactSample>& contacts) {
    for (int i = 0; i < s.getNY(); ++i)
        if (!std::isfinite(s.getY()[i])) {
            std::ostringstream msg;
            msg << "simulation diverged at t = " << s.getTime() << " s: state entry " << i << " is not finite";
            throw ComputationError(msg.str());
        }
    for (std::size_t i = 0; i < contacts.size(); ++i) {
        const TyreGeometry& tyre = model.contacts().tyres()[i];
        for (const ContactSample* c : {&contacts[i].ground, &contacts[i].obstacle})
            if (c->penetration_m > tyre.radius_m / 3) {
                std::ostringstream msg;
                msg << "simulation diverged at t = " << s.getTime() << " s: tyre " << tyre.name << " penetrates "
                    << c->penetration_m * 1000 << " mm (more than a third of its radius)";
                throw ComputationError(msg.str());
            }
    }
}

TimeHistory window(const TimeHistory& full, std::size_t first, std::size_t count, double fs) {
    TimeHistory out;
    for (std::size_t k = 0; k < count; ++k) out.time_s.push_back(static_cast<double>(k) / fs);
    for (const auto& c : full.channels) {
        Channel w{c.name, c.unit, {}};
        w.values.assign(c.values.begin() + first, c.values.begin() + first + count);
        out.channels.push_back(std::move(w));
    }
    return out;
}

}  // namespace forkbench
