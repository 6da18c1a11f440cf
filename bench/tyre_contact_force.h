#pragma once
/// Tyre–ground and tyre–obstacle contact of every tyre as one Simbody custom force.
///
/// Each tyre is a circle of its unloaded radius in the x–z plane through its centre
/// (small-angle assumption: wheel camber from axle roll is ignored for the geometry; the
/// force still acts at the true contact point, so roll moments are right). Ground and
/// obstacle are separate contact functions with their own normal and friction laws and
/// may act at once. A contact function with LuGre friction owns two continuous states
/// per tyre (the bristle deflection, bench/lugre_friction.h), integrated with the truck. The force acts at the wheel's material point at the closest
/// profile point; friction opposes that point's slip velocity.
#include "bench/contact_law.h"
#include "bench/road_profile.h"
#include "bench/simbody.h"

#include <string>
#include <vector>

namespace forkbench {

/// One tyre as the force sees it.
struct TyreGeometry {
    std::string name;                 ///< "FL1"
    std::string station;              ///< "FL"
    SimTK::MobilizedBodyIndex wheel;  ///< the spinning wheel body
    SimTK::Vec3 centre_B{0};          ///< tyre centre in the wheel body frame
    double radius_m = 0;
    ContactLawSpec ground;
    ContactLawSpec obstacle;
    /// Imposed excitation (VehicleSpec::excitation): a bilateral vertical spring-damper to
    /// the road height under the centre, linearised at the static load.
    bool imposed = false;
    double imposedLoad_N = 0;           ///< static load F0
    double imposedDeflection_m = 0;     ///< static deflection p0 = (F0 / K)^(1/m)
    double imposedStiffness_N_per_m = 0;  ///< m K p0^(m-1)
};

/// The state of one contact function at one instant.
struct ContactSample {
    double penetration_m = 0;         ///< <= 0 when not in contact
    double normalForce_N = 0;         ///< >= 0
    double tangentialForce_N = 0;     ///< along the profile tangent (forward on flat ground)
    double lateralForce_N = 0;        ///< along ground y
    SimTK::Vec3 point_G{0};           ///< contact point on the surface
    SimTK::Vec3 force_G{0};           ///< total force on the tyre
    /// LuGre only: the bristle deflection and its rate in (tangent, lateral) [m], [m/s].
    SimTK::Vec2 bristle_m{0};
    SimTK::Vec2 bristleRate_mps{0};
    /// TMeasy only: the tread's longitudinal deflection x_e and its rate [m], [m/s].
    double tread_m = 0;
    double treadRate_mps = 0;
};

struct TyreContactSample {
    ContactSample ground;
    ContactSample obstacle;
};

class TyreContactForce : public SimTK::Force::Custom::Implementation {
public:
    TyreContactForce(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::GeneralForceSubsystem& forces,
                     std::vector<TyreGeometry> tyres, ObstacleProfile obstacle);

    /// Contacts of every tyre, in the order of `tyres()`. Needs Stage::Velocity.
    std::vector<TyreContactSample> calcContacts(const SimTK::State& state) const;
    const std::vector<TyreGeometry>& tyres() const { return tyres_; }
    /// Penetration of one tyre into the obstacle (negative: the gap) [m]. Needs Stage::Position.
    double calcObstaclePenetration(const SimTK::State& state, std::size_t tyre) const;

    /// The obstacle lives in the state (an Instance-stage variable) so the run-up can
    /// place it once the truck's position at the record start is known.
    void setObstacleOffset(SimTK::State& state, double dx_m) const;
    double getObstacleOffset(const SimTK::State& state) const;
    const ObstacleProfile& obstacleAtZeroOffset() const { return obstacle_; }

    void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                   SimTK::Vector_<SimTK::Vec3>& particleForces, SimTK::Vector& mobilityForces) const override;
    SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }
    bool dependsOnlyOnPositions() const override { return false; }
    void realizeTopology(SimTK::State& state) const override;
    /// Sets the friction states' rates (LuGre bristles, TMeasy treads).
    void realizeDynamics(const SimTK::State& state) const override;

private:
    /// The wheel body's pose and velocity, read from the state cache once per tyre (each
    /// MobilizedBody getter is a checked cache lookup); station kinematics by hand, the
    /// same arithmetic as MobilizedBody's find* helpers.
    struct WheelKinematics {
        const SimTK::Transform& X_GB;
        const SimTK::SpatialVec& V_GB;
        SimTK::Vec3 stationVelocity(const SimTK::Vec3& station_B) const {
            return V_GB[1] + V_GB[0] % (X_GB.R() * station_B);
        }
        SimTK::Vec3 pointVelocity(const SimTK::Vec3& point_G) const { return stationVelocity(~X_GB * point_G); }
    };
    ContactSample evaluateImposed(const WheelKinematics& wheel, const TyreGeometry& tyre,
                                  const SimTK::Vec3& centre_G, const SimTK::Vec3& centreVelocity_G,
                                  const ObstacleProfile& obstacle, SimTK::ZIndex bristles,
                                  const SimTK::State& state) const;
    ContactSample evaluate(const WheelKinematics& wheel, const SimTK::Vec3& centreVelocity_G,
                           const ProfileContact& geometry, const ContactLawSpec& law, double y_G,
                           SimTK::ZIndex bristles, const SimTK::State& state) const;
    /// Friction of a pressed contact from the slip velocity of the tread (in the tangent
    /// plane spanned by t and ground y) and the rolling speed r |Omega| (TMeasy's slip
    /// reference), filling force_G and the tangential components.
    void addFriction(const ContactLawSpec& law, const SimTK::Vec3& slip_G, const SimTK::Vec3& t_G, double pressing_N,
                     double rolling_mps, SimTK::ZIndex states, const SimTK::State& state, ContactSample& c) const;

    const SimTK::SimbodyMatterSubsystem& matter_;
    std::vector<TyreGeometry> tyres_;
    ObstacleProfile obstacle_;
    // Set once in realizeTopology (Simbody's pattern for state-variable indices).
    mutable SimTK::DiscreteVariableIndex offsetIndex_;
    /// First friction state of each tyre's ground / obstacle contact: LuGre's two bristle
    /// components or TMeasy's tread deflection (invalid with smooth Coulomb friction).
    mutable std::vector<SimTK::ZIndex> groundBristles_, obstacleBristles_;
    SimTK::SubsystemIndex subsystem_;
};

}  // namespace forkbench
