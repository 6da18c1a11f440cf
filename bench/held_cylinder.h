#pragma once
/// The held tilt cylinder as a Simbody force between two bodies: the column of
/// held_cylinder_law.h along the line between its attachments.
#include "bench/attachment_line.h"
#include "bench/held_cylinder_law.h"
#include "bench/simbody.h"

namespace forkbench {

class HeldCylinder : public SimTK::Force::Custom::Implementation {
public:
    /// Between station `s1_B` on body 1 and `s2_B` on body 2, closed at extension `x0_m` on
    /// the push `push0_N` (tension negative).
    HeldCylinder(const SimTK::MobilizedBody& body1, const SimTK::Vec3& s1_B, const SimTK::MobilizedBody& body2,
                 const SimTK::Vec3& s2_B, HeldCylinderSpec spec, double x0_m, double push0_N);

    /// Extension, its rate, the chamber pressures and the push with its damping. Needs
    /// Stage::Velocity.
    struct Reading {
        double extension_m = 0, rate_mps = 0;
        HeldCylinderState column;
        double force_N = 0;  ///< the push on the ends, seal damping included
    };
    Reading read(const SimTK::State& state) const;

    void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                   SimTK::Vector_<SimTK::Vec3>& particleForces, SimTK::Vector& mobilityForces) const override;
    SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }
    bool dependsOnlyOnPositions() const override { return false; }

private:
    Reading readAlong(const AttachmentLine& line) const;

    const SimTK::MobilizedBody& body1_;
    const SimTK::MobilizedBody& body2_;
    SimTK::Vec3 s1_B_, s2_B_;
    HeldCylinderSpec spec_;
    double x0_, push0_;
};

}  // namespace forkbench
