#pragma once
/// The end stops of a slide (a mast stage's or the carriage's) in the Simbody model: an
/// IMPACT buffer at each end of the slide's travel [bottom, top],
///   F = max(0, K d^e + Cmax step(d, 0, 0, dmax, 1) dd/dt),  d the overtravel beyond the end,
/// pushing the slide back as a mobility force (the reaction falls on the body it slides in).
/// The work the buffers absorb, W = integral of (F - K d^e) dd/dt (what they take beyond their
/// elastic energy), is a state of its own, so an end-stop hit's energy balance can be read.
#include "bench/simbody.h"
#include "bench/vehicle_spec.h"

namespace forkbench {

class EndStop : public SimTK::Force::Custom::Implementation {
public:
    /// On the one-coordinate slide `slide` (a Slider mobilizer), the stops at `bottom_m` and
    /// `top_m` of its coordinate.
    EndStop(const SimTK::GeneralForceSubsystem& forces, const SimTK::MobilizedBody& slide, double bottom_m,
            double top_m, EndStopSpec law);

    struct Reading {
        double overtravel_m = 0;  ///< beyond the bottom (negative) or the top (positive); 0 inside
        double force_N = 0;       ///< along the slide's axis on the sliding body
        double absorbed_J = 0;    ///< by both stops since the start
    };
    /// Needs Stage::Velocity.
    Reading read(const SimTK::State& state) const;

    void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                   SimTK::Vector_<SimTK::Vec3>& particleForces, SimTK::Vector& mobilityForces) const override;
    /// The buffers' elastic energy K d^(e+1) / (e + 1).
    SimTK::Real calcPotentialEnergy(const SimTK::State& state) const override;
    bool dependsOnlyOnPositions() const override { return false; }
    void realizeTopology(SimTK::State& state) const override;
    /// dW/dt.
    void realizeDynamics(const SimTK::State& state) const override;

private:
    struct Contact {
        double depth_m = 0, depthRate_mps = 0, elastic_N = 0, force_N = 0;
        double sign = 0;  ///< +1 at the bottom (pushes the slide up), -1 at the top, 0 free
    };
    Contact calcContact(const SimTK::State& state) const;

    SimTK::SubsystemIndex subsystem_;
    const SimTK::MobilizedBody& slide_;
    double bottom_, top_;
    EndStopSpec law_;
    ContactLawSpec buffer_;  ///< law_ as the IMPACT law of contact_law.h takes it
    mutable SimTK::ZIndex workIndex_;
};

}  // namespace forkbench
