#pragma once
/// Bushings: a force element between a frame A on a parent body and a frame B on a child
/// body, both at the bushing's location and aligned with the vehicle frame at the design
/// position. The kinematics (deflection and its rate, in frame A) live in BushingForce;
/// the constitutive law behind the BushingLaw interface, so later laws (dead band,
/// progressive stiffness) plug in without touching the kinematics.
#include "bench/simbody.h"
#include "bench/vehicle_spec.h"

#include <memory>

namespace forkbench {

/// Relative pose and velocity of B with respect to A, expressed in A. Rotations are
/// body-fixed x-y-z angles (fine for the small deflections of a bushing).
struct BushingDeflection {
    SimTK::Vec3 translation_m{0};
    SimTK::Vec3 rotation_rad{0};
    SimTK::Vec3 translationRate_mps{0};
    SimTK::Vec3 rotationRate_radps{0};
};

/// Force and moment that the bushing exerts on the child (B), in frame A, at B's origin.
struct BushingLoad {
    SimTK::Vec3 force_A{0};
    SimTK::Vec3 moment_A{0};
};

class BushingLaw {
public:
    virtual ~BushingLaw() = default;
    virtual BushingLoad calcLoad(const BushingDeflection& d) const = 0;
};

/// The study's bushing: diagonal linear stiffness and damping per direction.
/// f = -(K_t d + C_t d'), m = -(K_r theta + C_r theta').
class LinearBushingLaw : public BushingLaw {
public:
    explicit LinearBushingLaw(const BushingLawSpec& spec) : spec_(spec) {}
    BushingLoad calcLoad(const BushingDeflection& d) const override;

private:
    BushingLawSpec spec_;
};

/// The laws with one physical effect beyond the linear one, per direction i:
///   dead_band:   f_i = -k_i (d_i - g_i sgn d_i) - c_i d'_i  for |d_i| > g_i, else about 0
///                (play; a residual 1e-4 k_i d_i keeps the static solve well posed)
///   progressive: f_i = -k_i d_i (1 + (d_i / d_ref)^2) - c_i d'_i  (translations; stiffening rubber)
///   support:     z: f_z = max(0, -k_z d_z - c_z d'_z) for d_z < 0, else 0 (resting, can lift);
///                x, y: friction -mu f_z tanh(d'_i / v_reg) inside +-g_i, walls k_i beyond;
///                rotations linear (the body stays flat on its flange).
class NonlinearBushingLaw : public BushingLaw {
public:
    explicit NonlinearBushingLaw(const BushingLawSpec& spec) : spec_(spec) {}
    BushingLoad calcLoad(const BushingDeflection& d) const override;

private:
    BushingLawSpec spec_;
};

/// The law named by the spec. @throws InputError for an unknown law.
std::shared_ptr<const BushingLaw> makeBushingLaw(const BushingLawSpec& spec);

/// What the load extraction needs of a bushing at one instant.
struct BushingSample {
    BushingDeflection deflection;
    BushingLoad load;                 ///< on the child, frame A
    SimTK::Vec3 point_G{0};           ///< B's origin
    SimTK::Rotation R_GA;             ///< orientation of frame A (parent side)
    SimTK::Rotation R_GB;             ///< orientation of frame B (child side)
};

class BushingForce : public SimTK::Force::Custom::Implementation {
public:
    BushingForce(const SimTK::GeneralForceSubsystem& forces, const SimTK::MobilizedBody& parent,
                 const SimTK::Transform& X_PA, const SimTK::MobilizedBody& child, const SimTK::Transform& X_CB,
                 std::shared_ptr<const BushingLaw> law);

    /// Needs Stage::Velocity. Once the state's forces are realized, the sample they used.
    BushingSample calcSample(const SimTK::State& state) const;

    void realizeTopology(SimTK::State& state) const override;
    void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                   SimTK::Vector_<SimTK::Vec3>& particleForces, SimTK::Vector& mobilityForces) const override;
    SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }
    bool dependsOnlyOnPositions() const override { return false; }

private:
    /// calcSample with the two bodies' transforms already read from the state cache.
    BushingSample calcSample(const SimTK::State& state, const SimTK::Transform& X_GP,
                             const SimTK::Transform& X_GC) const;

    SimTK::SubsystemIndex subsystem_;
    // The sample calcForce used (it depends on positions and velocities only), for the
    // record's interface loads. Set once in realizeTopology (Simbody's pattern).
    mutable SimTK::CacheEntryIndex sampleIndex_;
    const SimTK::MobilizedBody& parent_;
    SimTK::Transform X_PA_;
    const SimTK::MobilizedBody& child_;
    SimTK::Transform X_CB_;
    std::shared_ptr<const BushingLaw> law_;
};

}  // namespace forkbench
