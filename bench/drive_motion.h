#pragma once
/// The drive: the driven wheels' spin rate is prescribed, following the cubic velocity
/// law of the study's run-up, v(t) = V (3 s^2 - 2 s^3) with s = t / T_ramp (zero
/// acceleration at both ends), then held at V. The spin rate is v(t) / r_roll, with r_roll
/// the loaded rolling radius found at static equilibrium. Target speed and radius live in
/// the state (Instance stage) so one built system serves every test.
#include "bench/simbody.h"

namespace forkbench {

/// v(t), dv/dt and the distance covered, the integral of v from 0, of the cubic run-up law.
struct DriveLaw {
    double speed_mps = 0;
    double ramp_s = 1;
    double speedAt(double t) const;
    double accelerationAt(double t) const;
    double distanceAt(double t) const;
};

class DriveMotion : public SimTK::Motion::Custom::Implementation {
public:
    DriveMotion(const SimTK::SimbodyMatterSubsystem& matter, double ramp_s);

    void setTarget(SimTK::State& state, double speed_mps, double rollingRadius_m) const;

    SimTK::Motion::Level getLevel(const SimTK::State&) const override { return SimTK::Motion::Velocity; }
    void calcPrescribedVelocity(const SimTK::State& s, int nu, SimTK::Real* u) const override;
    void calcPrescribedVelocityDot(const SimTK::State& s, int nu, SimTK::Real* udot) const override;
    void realizeTopology(SimTK::State& state) const override;
    Implementation* clone() const override { return new DriveMotion(*this); }

private:
    DriveLaw lawIn(const SimTK::State& s, double& radius) const;

    SimTK::SubsystemIndex subsystem_;
    double ramp_s_;
    mutable SimTK::DiscreteVariableIndex speedIndex_, radiusIndex_;
};

}  // namespace forkbench
