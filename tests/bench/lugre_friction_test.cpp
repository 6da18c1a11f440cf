// LuGre tyre friction: the pure law against its steady-state closed form, and the classic
// stick-slip experiment (a block dragged through a spring at constant speed) simulated by
// Simbody through TyreContactForce, with the bristle deflection as a continuous state,
// against an independent fixed-step RK4 integration of the LuGre ODE written out here.
#include "bench/lugre_friction.h"
#include "bench/tyre_contact_force.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace forkbench;
using namespace SimTK;

namespace {

// Canudas de Wit et al. (1995)'s stick-slip example, normalised by a 10 N load:
// sigma0 = 1e5 N/m, sigma1 = sqrt(1e5) N s/m, sigma2 = 0.4 N s/m, Fc = 1 N, Fs = 1.5 N,
// v_s = 1 mm/s; block 1 kg on a 2 N/m spring pulled at 0.1 m/s.
const double kLoad = 10.0, kMass = 1.0, kSpring = 2.0, kPull = 0.1;

ContactLawSpec lugreLaw(double exponent) {
    ContactLawSpec c;
    c.stiffness_N_per_m_pow = 1e7;  // a stiff normal law: the block sits 1 um deep
    c.exponent = 1.0;
    c.full_damping_depth_m = 1e-3;
    c.mu_static = 0.15;
    c.mu_dynamic = 0.10;
    c.friction_law = FrictionLaw::Lugre;
    c.lugre.sigma0_per_m = 1e5 / kLoad;
    c.lugre.sigma1_s_per_m = std::sqrt(1e5) / kLoad;
    c.lugre.sigma2_s_per_m = 0.4 / kLoad;
    c.lugre.stribeck_velocity_mps = 1e-3;
    c.lugre.stribeck_exponent = exponent;
    return c;
}

TEST(LugreFriction, SteadySlidingFollowsTheStribeckCurve) {
    const ContactLawSpec law = lugreLaw(2.0);
    for (double v : {1e-4, 1e-3, 3e-3, 0.1, 2.0}) {
        const double g = 0.10 + 0.05 * std::exp(-(v / 1e-3) * (v / 1e-3));
        const Vec2 slip(v, 0);
        const Vec2 z(g / law.lugre.sigma0_per_m, 0);  // steady deflection g / sigma0
        const Vec2 rate = calcLugreBristleRate(law, z, slip);
        EXPECT_NEAR(rate.norm(), 0.0, 1e-12 * std::max(1.0, v));
        EXPECT_NEAR(calcLugreForcePerLoad(law, z, rate, slip)[0], -(g + law.lugre.sigma2_s_per_m * v), 1e-12);
    }
    // The study's curve, exp(-sqrt(v / v_s)): mu_s at rest, mu_c far beyond v_s.
    const ContactLawSpec study = lugreLaw(0.5);
    EXPECT_NEAR(calcLugreStribeckCoefficient(study, 0.0), 0.15, 1e-15);
    EXPECT_NEAR(calcLugreStribeckCoefficient(study, 4e-3), 0.10 + 0.05 * std::exp(-2.0), 1e-15);
    EXPECT_NEAR(calcLugreStribeckCoefficient(study, 10.0), 0.10, 1e-4);
}

TEST(LugreFriction, TwoDimensionalBristlesOpposeTheSlipDirection) {
    const ContactLawSpec law = lugreLaw(2.0);
    const Vec2 slip(0.3, -0.4);  // 0.5 m/s at an angle
    const double g = calcLugreStribeckCoefficient(law, 0.5);
    const Vec2 z = (g / law.lugre.sigma0_per_m / 0.5) * slip;
    const Vec2 f = calcLugreForcePerLoad(law, z, calcLugreBristleRate(law, z, slip), slip);
    EXPECT_NEAR(f[0] / f[1], 0.3 / -0.4, 1e-12);
    EXPECT_LT(f[0], 0.0);
    EXPECT_NEAR(f.norm(), g + law.lugre.sigma2_s_per_m * 0.5, 1e-12);
}

/// Pulls the block's slider coordinate towards an anchor moving at kPull.
class DraggingSpring : public Force::Custom::Implementation {
public:
    explicit DraggingSpring(const MobilizedBody& block) : block_(block) {}
    void calcForce(const State& s, Vector_<SpatialVec>&, Vector_<Vec3>&, Vector& mobility) const override {
        block_.applyOneMobilityForce(s, 0, kSpring * (kPull * s.getTime() - block_.getOneQ(s, 0)), mobility);
    }
    Real calcPotentialEnergy(const State&) const override { return 0; }
    bool dependsOnlyOnPositions() const override { return false; }

private:
    const MobilizedBody& block_;
};

struct Trajectory {
    std::vector<double> t, x, v;
};

/// The block is the "wheel" of one tyre, held at a fixed depth (normal load kLoad) on a
/// slider along x: its tread slips with the block's speed.
Trajectory dragWithSimbody(double duration, double dt) {
    MultibodySystem system;
    SimbodyMatterSubsystem matter(system);
    GeneralForceSubsystem forces(system);
    const ContactLawSpec law = lugreLaw(2.0);
    const double radius = 0.2, depth = kLoad / law.stiffness_N_per_m_pow;
    MobilizedBody::Slider block(matter.Ground(), Transform(Vec3(0, 0, radius - depth)),
                                Body::Rigid(SimTK::MassProperties(kMass, Vec3(0), UnitInertia(0.1))), Transform());
    TyreGeometry tyre;
    tyre.name = "T";
    tyre.station = "S";
    tyre.wheel = block.getMobilizedBodyIndex();
    tyre.radius_m = radius;
    tyre.ground = law;
    tyre.obstacle = law;
    ObstacleDefinition far;
    far.height_m = 0.03;
    far.ramp_width_m = 0.05;
    far.top_width_m = 0.2;
    Force::Custom(forces, new TyreContactForce(matter, forces, {tyre}, ObstacleProfile::trapezoid(far, 1e3)));
    Force::Custom(forces, new DraggingSpring(block));
    system.realizeTopology();
    State state = system.getDefaultState();
    EXPECT_EQ(state.getNZ(), 4);  // two bristle states for each of the tyre's two contact functions
    RungeKuttaMersonIntegrator integrator(system);
    integrator.setAccuracy(1e-9);
    integrator.setMaximumStepSize(1e-3);
    TimeStepper stepper(system, integrator);
    stepper.initialize(state);
    Trajectory out;
    for (double t = dt; t <= duration + 1e-12; t += dt) {
        stepper.stepTo(t);
        const State& s = integrator.getState();
        out.t.push_back(s.getTime());
        out.x.push_back(block.getOneQ(s, 0));
        out.v.push_back(block.getOneU(s, 0));
    }
    return out;
}

/// The same experiment in the published form of the equations, fixed-step RK4.
Trajectory dragWithRk4(double duration, double dt) {
    const double s0 = 1e5, s1 = std::sqrt(1e5), s2 = 0.4, fc = 1.0, fs = 1.5, vs = 1e-3;
    auto g = [&](double v) { return fc + (fs - fc) * std::exp(-(v / vs) * (v / vs)); };
    auto rates = [&](double t, const std::array<double, 3>& y) {  // y = (x, v, z)
        const double zdot = y[1] - s0 * std::abs(y[1]) * y[2] / g(y[1]);
        const double friction = s0 * y[2] + s1 * zdot + s2 * y[1];
        return std::array<double, 3>{y[1], (kSpring * (kPull * t - y[0]) - friction) / kMass, zdot};
    };
    const double h = 1e-5;
    std::array<double, 3> y{0, 0, 0};
    Trajectory out;
    const long perSample = std::lround(dt / h);
    double t = 0;
    for (long n = 1; n * dt <= duration + 1e-12; ++n) {
        for (long k = 0; k < perSample; ++k) {
            auto add = [](const std::array<double, 3>& a, const std::array<double, 3>& b, double f) {
                return std::array<double, 3>{a[0] + f * b[0], a[1] + f * b[1], a[2] + f * b[2]};
            };
            const auto k1 = rates(t, y), k2 = rates(t + h / 2, add(y, k1, h / 2)), k3 = rates(t + h / 2, add(y, k2, h / 2)),
                       k4 = rates(t + h, add(y, k3, h));
            for (int i = 0; i < 3; ++i) y[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
            t += h;
        }
        out.t.push_back(t);
        out.x.push_back(y[0]);
        out.v.push_back(y[1]);
    }
    return out;
}

TEST(LugreFriction, StickSlipOfADraggedBlockMatchesTheOde) {
    const double duration = 20.0, dt = 0.01;
    const Trajectory sim = dragWithSimbody(duration, dt);
    const Trajectory ode = dragWithRk4(duration, dt);
    ASSERT_EQ(sim.x.size(), ode.x.size());
    double maxDx = 0, maxV = 0, peakSpring = 0;
    int stuck = 0, slipping = 0;
    for (std::size_t i = 0; i < sim.x.size(); ++i) {
        maxDx = std::max(maxDx, std::abs(sim.x[i] - ode.x[i]));
        maxV = std::max(maxV, std::abs(ode.v[i]));
        peakSpring = std::max(peakSpring, kSpring * (kPull * ode.t[i] - ode.x[i]));
        if (std::abs(sim.v[i]) < 1e-3 * kPull) ++stuck;
        if (sim.v[i] > kPull) ++slipping;
    }
    // Stick-slip: the block stands still while the spring winds up to about the static
    // friction force Fs = 1.5 N, then slides faster than the anchor.
    EXPECT_GT(stuck, 200);
    EXPECT_GT(slipping, 100);
    EXPECT_GT(peakSpring, 1.4);
    EXPECT_LT(peakSpring, 1.55);
    EXPECT_GT(maxV, 2 * kPull);
    // The whole trajectory agrees with the ODE (the block travels 2 m).
    EXPECT_LT(maxDx, 2e-3) << "largest position difference [m]";
}

}  // namespace
