// The record's states between integrator steps against closed forms: a mass on a linear
// spring, x = A cos(w t), sampled at 2 kHz while the integrator takes its own, longer
// steps. The samples' position, speed and (realized, not interpolated) acceleration stray
// from the cosine no more than the integrator's own step-end states do, they differ from
// the integrator's own report-time states by less than either strays from the cosine, and
// a prescribed speed holds exactly in every sample; a time beyond the horizon or before
// the last step is refused.
#include "bench/step_interpolation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

using namespace forkbench;
using namespace SimTK;

namespace {

constexpr double kMass = 50.0, kStiffness = 2.0e5, kAmplitude = 0.01;  // 10 Hz: a tyre's order
constexpr double kBeltSpeed = 0.7;

struct SpringMass {
    MultibodySystem system;
    SimbodyMatterSubsystem matter{system};
    GeneralForceSubsystem forces{system};
    MobilizedBody::Slider mass{matter.Ground(), Body::Rigid(MassProperties(kMass, Vec3(0), UnitInertia(1)))};
    MobilizedBody::Slider belt{matter.Ground(), Body::Rigid(MassProperties(1.0, Vec3(0), UnitInertia(1)))};
    State start;

    SpringMass() {
        Force::MobilityLinearSpring(forces, mass, MobilizerQIndex(0), kStiffness, 0.0);
        Motion::Steady(belt, kBeltSpeed);  // a prescribed speed, as the driven wheels' is
        start = system.realizeTopology();
        mass.setOneQ(start, MobilizerQIndex(0), kAmplitude);
        system.realize(start, Stage::Acceleration);
    }
    double w() const { return std::sqrt(kStiffness / kMass); }
    /// |x - A cos|, |v + A w sin|, |a + A w^2 cos|, each over its amplitude.
    Vec3 errors(const State& s) const {
        const double t = s.getTime(), w2 = w() * w();
        return {std::abs(mass.getOneQ(s, MobilizerQIndex(0)) / kAmplitude - std::cos(w() * t)),
                std::abs(mass.getOneU(s, MobilizerUIndex(0)) / (kAmplitude * w()) + std::sin(w() * t)),
                std::abs(mass.getOneUDot(s, MobilizerUIndex(0)) / (kAmplitude * w2) + std::cos(w() * t))};
    }
};

std::unique_ptr<Integrator> cpodes(const MultibodySystem& system) {
    auto integ = std::make_unique<CPodesIntegrator>(system, CPodes::BDF, CPodes::Newton);
    integ->setAccuracy(1e-5);
    return integ;
}

Vec3 elementMax(const Vec3& a, const Vec3& b) { return {std::max(a[0], b[0]), std::max(a[1], b[1]), std::max(a[2], b[2])}; }

}  // namespace

TEST(StepInterpolation, SamplesBetweenStepsAreAsGoodAsTheStepEnds) {
    SpringMass rig;
    auto integ = cpodes(rig.system);
    TimeStepper stepper(rig.system, *integ);
    stepper.initialize(rig.start);
    const double fs = 2000, last = 1.0;
    StepInterpolation steps(rig.system, stepper, *integ, last, 0);
    Vec3 samples(0), stepEnds(0);
    long count = 0;
    for (long k = 0; k <= std::lround(last * fs); ++k, ++count) {
        const double t = static_cast<double>(k) / fs;
        const State& s = steps.stateAt(t);
        ASSERT_NEAR(s.getTime(), t, 1e-12);
        samples = elementMax(samples, rig.errors(s));
        stepEnds = elementMax(stepEnds, rig.errors(integ->getState()));
        ASSERT_DOUBLE_EQ(rig.belt.getOneU(s, MobilizerUIndex(0)), kBeltSpeed);
    }
    // The samples really lie between the steps.
    EXPECT_LT(integ->getNumStepsTaken(), count / 2);
    // The integrator's error grows over the 10 periods; the interpolation adds at most a
    // quarter of it (a cubic's error inside a step against the drift of many steps).
    for (int i = 0; i < 3; ++i) {
        EXPECT_GT(stepEnds[i], 0.0);
        EXPECT_LT(samples[i], 1.25 * stepEnds[i]) << "component " << i;
    }
}

TEST(StepInterpolation, AgreesWithTheIntegratorsOwnReportStates) {
    SpringMass a, b;
    auto integA = cpodes(a.system), integB = cpodes(b.system);
    TimeStepper stepperA(a.system, *integA), stepperB(b.system, *integB);
    stepperA.initialize(a.start);
    stepperB.initialize(b.start);
    StepInterpolation steps(a.system, stepperA, *integA, 0.5, 0);
    double difference = 0, ownError = 0;
    for (long k = 1; k <= 1000; ++k) {
        const double t = static_cast<double>(k) / 2000;
        const State& s = steps.stateAt(t);
        stepperB.stepTo(t);
        const State& own = integB->getState();
        difference = std::max(difference, std::abs(a.mass.getOneQ(s, MobilizerQIndex(0)) -
                                                   b.mass.getOneQ(own, MobilizerQIndex(0))) / kAmplitude);
        ownError = std::max(ownError, b.errors(own)[0]);
    }
    EXPECT_LT(difference, ownError);
    // Neither beyond the horizon nor back before the last step.
    EXPECT_THROW(steps.stateAt(0.6), std::logic_error);
    EXPECT_THROW(steps.stateAt(0.1), std::logic_error);
}
