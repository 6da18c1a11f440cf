// The hydraulic circuit against closed forms: the valve's orifice law, the static
// pressure m g / A of a held load, the column's frequency sqrt(A^2 beta / (V m)) / (2 pi),
// the lifting speed Q / A at the orifice flow for the load's pressure, the relief valve
// letting an overload down at K_r (p - p_relief) / A, and two cylinders on one hose sharing
// their oil.
#include "bench/hydraulic_circuit.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace forkbench;
using namespace SimTK;

namespace {

constexpr double kG = 9.81;

/// A lift cylinder of 100 mm bore (chosen for the tests, of a forklift's size).
HydraulicCylinderSpec liftCylinder() {
    HydraulicCylinderSpec s;
    s.piston_area_m2 = M_PI * 0.05 * 0.05;
    s.bulk_modulus_Pa = 1.2e9;
    s.dead_volume_m3 = 2e-3;
    s.retracted_length_m = 1.0;
    s.seal_damping_N_s_per_m = 0.0;
    s.valve_flow_m3_per_s = 1.5e-3;
    s.valve_nominal_drop_Pa = 5e6;
    s.supply_pressure_Pa = 20e6;
    s.relief_pressure_Pa = 22e6;
    s.relief_gain_m3_per_s_Pa = 1e-10;
    return s;
}

/// A mass on a vertical slider, lifted by the cylinder from the ground: the extension is
/// the height above L_0.
/// The slider moves along its frames' x: this turns x onto ground z.
const Transform kXToZ(Rotation(-Pi / 2, YAxis), Vec3(0));

struct LiftRig {
    MultibodySystem system;
    SimbodyMatterSubsystem matter{system};
    GeneralForceSubsystem forces{system};
    MobilizedBody::Slider load;
    const HydraulicCircuit* cylinder = nullptr;

    LiftRig(double mass_kg, const HydraulicCylinderSpec& spec, ValveCommand command)
        : load(matter.Ground(), kXToZ, Body::Rigid(MassProperties(mass_kg, Vec3(0), UnitInertia(1))), kXToZ) {
        Force::UniformGravity(forces, matter, Vec3(0, 0, -kG));
        auto* impl = new HydraulicCircuit(forces, {{&matter.Ground(), Vec3(0), &load, Vec3(0)}}, spec, std::move(command));
        Force::Custom(forces, impl);
        cylinder = impl;
        system.realizeTopology();
    }

    /// At height `z_m` (extension z - L_0), pressure `p`, upward speed `v`.
    State stateAt(double z_m, double p_Pa, double v_mps) const {
        State s = system.getDefaultState();
        load.setOneQ(s, MobilizerQIndex(0), z_m);
        load.setOneU(s, MobilizerUIndex(0), v_mps);
        cylinder->setPressure(s, p_Pa);
        system.realize(s, Stage::Acceleration);
        return s;
    }
};

double heightOf(const LiftRig& rig, const State& s) { return rig.load.getOneQ(s, MobilizerQIndex(0)); }

/// The load's mean speed over [0.5, 1] s from `start` (the transients of the valve's
/// opening and of the column gone).
double settledSpeed(const LiftRig& rig, const State& start) {
    RungeKuttaMersonIntegrator integ(rig.system);
    integ.setAccuracy(1e-8);
    TimeStepper stepper(rig.system, integ);
    stepper.initialize(start);
    stepper.stepTo(0.5);
    const double z1 = heightOf(rig, integ.getState());
    stepper.stepTo(1.0);
    return (heightOf(rig, integ.getState()) - z1) / 0.5;
}
double speedOf(const LiftRig& rig, const State& s) { return rig.load.getOneU(s, MobilizerUIndex(0)); }

}  // namespace

TEST(HydraulicCircuit, ValveCommandIsLinearBetweenItsPoints) {
    const ValveCommand u{{1.0, 2.0, 4.0}, {0.0, 1.0, -0.5}};
    EXPECT_EQ(u.at(0.5), 0.0);
    EXPECT_DOUBLE_EQ(u.at(1.5), 0.5);
    EXPECT_DOUBLE_EQ(u.at(3.0), 0.25);
    EXPECT_DOUBLE_EQ(u.at(9.0), -0.5);
}

TEST(HydraulicCircuit, ValveFlowFollowsTheOrificeLaw) {
    const HydraulicCylinderSpec s = liftCylinder();
    EXPECT_NEAR(calcValveFlow(s, 1.0, 15e6), 1.5e-3, 1e-15);          // p_s - p = dp_N
    EXPECT_NEAR(calcValveFlow(s, 0.5, 0.0), 0.5 * 1.5e-3 * 2.0, 1e-15);  // sqrt(20 / 5)
    EXPECT_NEAR(calcValveFlow(s, -1.0, 5e6), -1.5e-3, 1e-15);
    EXPECT_EQ(calcValveFlow(s, 0.0, 10e6), 0.0);                      // held: leak-free
    EXPECT_NEAR(calcValveFlow(s, 0.0, 23e6), -1e-4, 1e-15);           // relief, 1 MPa over
}

TEST(HydraulicCircuit, AHeldLoadRestsAtItsStaticPressure) {
    const double m = 2000;
    const HydraulicCylinderSpec spec = liftCylinder();
    const LiftRig rig(m, spec, {});
    const State s = rig.stateAt(1.5, m * kG / spec.piston_area_m2, 0.0);
    EXPECT_NEAR(rig.load.getOneUDot(s, MobilizerUIndex(0)), 0.0, 1e-9);
    EXPECT_NEAR(rig.cylinder->read(s, 0).force_N, m * kG, 1e-6);
}

TEST(HydraulicCircuit, AHeldColumnRingsAtItsHydraulicFrequency) {
    const double m = 2000, z0 = 1.5;
    const HydraulicCylinderSpec spec = liftCylinder();
    const LiftRig rig(m, spec, {});
    State s = rig.stateAt(z0, m * kG / spec.piston_area_m2, 1e-3);  // a small kick
    RungeKuttaMersonIntegrator integ(rig.system);
    integ.setAccuracy(1e-9);
    TimeStepper stepper(rig.system, integ);
    stepper.initialize(s);
    // Upward zero crossings of the speed over 1 s, interpolated linearly.
    std::vector<double> crossings;
    double previous = speedOf(rig, integ.getState()), tPrevious = 0;
    for (double t = 1e-4; t <= 1.0; t += 1e-4) {
        stepper.stepTo(t);
        const double v = speedOf(rig, integ.getState());
        if (previous < 0 && v >= 0) crossings.push_back(tPrevious + (t - tPrevious) * (-previous) / (v - previous));
        previous = v;
        tPrevious = t;
    }
    ASSERT_GE(crossings.size(), 5u);
    const double period = (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
    const double A = spec.piston_area_m2;
    const double volume = spec.dead_volume_m3 + A * (z0 - spec.retracted_length_m);
    const double expected_hz = std::sqrt(A * A * spec.bulk_modulus_Pa / (volume * m)) / (2 * Pi);
    EXPECT_NEAR(1 / period, expected_hz, 0.002 * expected_hz);
}

TEST(HydraulicCircuit, FullCommandLiftsAtTheOrificeFlowForTheLoad) {
    const double m = 2000;
    HydraulicCylinderSpec spec = liftCylinder();
    spec.seal_damping_N_s_per_m = 2e4;
    const LiftRig rig(m, spec, ValveCommand{{0.0, 0.05}, {0.0, 1.0}});
    const double speed = settledSpeed(rig, rig.stateAt(1.2, m * kG / spec.piston_area_m2, 0.0));
    // Steady: A p = m g + c v and A v = Q_max sqrt((p_s - p) / dp_N); solved for v by
    // fixed-point iteration (it converges: the damping term is small).
    const double A = spec.piston_area_m2;
    double v = 0;
    for (int i = 0; i < 50; ++i) {
        const double p = (m * kG + spec.seal_damping_N_s_per_m * v) / A;
        v = calcValveFlow(spec, 1.0, p) / A;
    }
    EXPECT_NEAR(speed, v, 0.005 * v);
    EXPECT_GT(v, 0.1);  // a real lifting speed, not a crawl
}

TEST(HydraulicCircuit, TheReliefValveLetsAnOverloadDown) {
    const HydraulicCylinderSpec spec = liftCylinder();
    const double A = spec.piston_area_m2;
    const double m = 1.1 * spec.relief_pressure_Pa * A / kG;  // 10 % above what relief holds
    const LiftRig rig(m, spec, {});
    const double speed = settledSpeed(rig, rig.stateAt(1.5, m * kG / A, 0.0));
    // Sinking steadily, the column carries the load: p = m g / A, so Q_r = K_r (m g / A - p_relief).
    const double expected = -spec.relief_gain_m3_per_s_Pa * (m * kG / A - spec.relief_pressure_Pa) / A;
    EXPECT_NEAR(speed, expected, 0.01 * std::abs(expected));
}

TEST(HydraulicCircuit, TwoCylindersOnOneHoseShareTheirOilAndTheirPressure) {
    // Two loads, each on its own vertical cylinder, the cylinders teed to one closed valve:
    // the heavier load sinks and pushes its oil into the lighter's cylinder, which rises (an
    // Atwood machine with oil for the rope), the
    // two pushes equal at every instant and the chambers' volume kept but for the oil's
    // compression, dV = -V dp / beta (to first order). Started at the mean load's pressure.
    const HydraulicCylinderSpec spec = liftCylinder();
    const double A = spec.piston_area_m2, heavy = 2200, light = 1800;
    MultibodySystem system;
    SimbodyMatterSubsystem matter(system);
    GeneralForceSubsystem forces(system);
    Force::UniformGravity(forces, matter, Vec3(0, 0, -kG));
    const MobilizedBody::Slider a(matter.Ground(), kXToZ, Body::Rigid(MassProperties(heavy, Vec3(0), UnitInertia(1))), kXToZ);
    const MobilizedBody::Slider b(matter.Ground(), Transform(kXToZ.R(), Vec3(0, 1, 0)),
                                  Body::Rigid(MassProperties(light, Vec3(0), UnitInertia(1))), kXToZ);
    auto* circuit = new HydraulicCircuit(forces, {{&matter.Ground(), Vec3(0), &a, Vec3(0)}, {&matter.Ground(), Vec3(0, 1, 0), &b, Vec3(0)}},
                                         spec, {});
    Force::Custom(forces, circuit);
    system.realizeTopology();
    State s = system.getDefaultState();
    a.setOneQ(s, MobilizerQIndex(0), 1.5);
    b.setOneQ(s, MobilizerQIndex(0), 1.5);
    const double p0 = (heavy + light) * kG / (2 * A);
    circuit->setPressure(s, p0);
    RungeKuttaMersonIntegrator integ(system);
    integ.setAccuracy(1e-9);
    TimeStepper stepper(system, integ);
    stepper.initialize(s);
    stepper.stepTo(0.3);
    const State& end = integ.getState();
    system.realize(end, Stage::Velocity);
    const HydraulicCircuit::Reading ra = circuit->read(end, 0), rb = circuit->read(end, 1);
    // Incompressible, the pair is an Atwood machine: each moves (m_h - m_l) g / (m_h + m_l)
    // t^2 / 2; the column's give only rings about that.
    const double t = 0.3, atwood = 0.5 * (heavy - light) * kG / (heavy + light) * t * t;
    EXPECT_NEAR(0.5 - ra.extension_m, atwood, 0.03 * atwood);
    EXPECT_NEAR(rb.extension_m - 0.5, atwood, 0.03 * atwood);
    EXPECT_EQ(ra.pressure_Pa, rb.pressure_Pa);
    EXPECT_NEAR(ra.force_N, rb.force_N, 1e-9 * ra.force_N);
    const double V = 2 * spec.dead_volume_m3 + A * (ra.extension_m + rb.extension_m);
    const double V0 = 2 * (spec.dead_volume_m3 + A * 0.5);
    const double dp = ra.pressure_Pa - p0;
    EXPECT_NEAR(V - V0, -V0 * dp / spec.bulk_modulus_Pa, 0.05 * std::abs(V0 * dp / spec.bulk_modulus_Pa) + 1e-9);
}
