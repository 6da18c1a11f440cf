#pragma once
/// A lift chain in the Simbody model: from its anchor on the mast up to the sheave on the
/// inner stage and down to the carriage, two straight strands of total length L. It pulls,
/// never pushes:
///   T = max(0, EA (L - L_0) / L_0 + c dL/dt)  while L > L_0,  0 otherwise,
/// L_0 its unstretched length (the length at the design position: the chain is adjusted just
/// taut there, unloaded). T pulls the anchor and the carriage point towards the sheave and
/// the sheave down along both strands (2 T on the stage for parallel strands). The sheave is
/// taken as a point: the strands' wrap around it does not change with the lift.
#include "bench/attachment_line.h"
#include "bench/simbody.h"

namespace forkbench {

class LiftChain : public SimTK::Force::Custom::Implementation {
public:
    LiftChain(const SimTK::MobilizedBody& anchorBody, const SimTK::Vec3& anchor_B, const SimTK::MobilizedBody& sheaveBody,
              const SimTK::Vec3& sheave_B, const SimTK::MobilizedBody& carriageBody, const SimTK::Vec3& carriage_B,
              double unstretchedLength_m, double axialStiffness_N, double damping_N_s_per_m);

    struct Reading {
        double length_m = 0, rate_mps = 0;
        double tension_N = 0;
    };
    /// Needs Stage::Velocity.
    Reading read(const SimTK::State& state) const;

    void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                   SimTK::Vector_<SimTK::Vec3>& particleForces, SimTK::Vector& mobilityForces) const override;
    SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }
    bool dependsOnlyOnPositions() const override { return false; }

private:
    struct Strands {
        StationMotion anchor, sheave, carriage;
        SimTK::UnitVec3 up1_G, up2_G;  ///< from the anchor and from the carriage point to the sheave
        Reading reading;
    };
    Strands calcStrands(const SimTK::State& state) const;

    const SimTK::MobilizedBody& anchorBody_;
    const SimTK::MobilizedBody& sheaveBody_;
    const SimTK::MobilizedBody& carriageBody_;
    SimTK::Vec3 anchor_B_, sheave_B_, carriage_B_;
    double L0_, EA_, c_;
};

}  // namespace forkbench
