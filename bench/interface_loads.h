#pragma once
/// Loads at the interfaces of the solved system, from Simbody's force elements and
/// mobilizer reactions (never from differentiated positions).
///
/// A named bushing's interface load is the force the child exerts on the parent through
/// that bushing plus, for the first named bushing between a pair, the reaction of the
/// child's joint when it joins the same two bodies (the hub's translation joint carries
/// the hub moments that the stiff torsion terms would). A named joint's load is its
/// mobilizer reaction. Moments are about the bushing or joint location.
///   <load_name>_{Fx,Fy,Fz,Mx,My,Mz}  force on the parent, parent frame (chassis interfaces)
///   <child_frame_load_name>_{...}, _Fmag  the same load in the child's frame (hub loads)
///   <tilt cylinder>_{F,p_cap,p_rod,x}  a tilting mast's cylinder: its push (N, tension
///       negative), the cap and rod chambers' gauge pressures (Pa) and its extension (m)
///   a running lift's cylinders, chains, slides, end stops and rollers: lift_loads.h
///   tyre_<tyre>_{ground,obstacle}_{Fn,Ft}  normal and tangential contact force on the tyre
#include "bench/forklift_model.h"
#include "loads/time_history.h"

#include <string>
#include <vector>

namespace forkbench {

/// One interface load: what the child exerts on the parent, in Ground, about point_G.
struct InterfaceLoad {
    std::string name;                   ///< load_name of the bushing or joint
    std::string childFrameName;         ///< child_frame_load_name, or empty
    SimTK::MobilizedBodyIndex parent, child;
    SimTK::Vec3 point_G{0};
    SimTK::Vec3 force_G{0};
    SimTK::Vec3 moment_G{0};
};

class InterfaceLoads {
public:
    explicit InterfaceLoads(const ForkliftModel& model);

    /// Every named interface (bushings first, then joints). Needs Stage::Acceleration.
    std::vector<InterfaceLoad> calcLoads(const SimTK::State& state) const;
    /// The same from the state's mobilizer reactions, already at hand.
    std::vector<InterfaceLoad> calcLoads(const SimTK::State& state, const SimTK::Vector_<SimTK::SpatialVec>& reactions) const;
    /// The interface load carried by a wheel station's hub bushing (and its joint):
    /// what summary.json calls the hub force. Ground frame.
    InterfaceLoad calcHubLoad(const SimTK::State& state, const ModelStation& station) const;

    /// Adds one (empty) channel per load component to `history`, in a fixed order.
    void addChannels(TimeHistory& history) const;
    /// Appends one sample of every channel. Needs Stage::Acceleration.
    void appendSample(const SimTK::State& state, TimeHistory& history) const;
    /// The same with the tyre contacts of this state already at hand (calcContacts).
    void appendSample(const SimTK::State& state, const std::vector<TyreContactSample>& contacts,
                      TimeHistory& history) const;

private:
    const ForkliftModel& model_;
    std::vector<bool> addsJointReaction_;   ///< per bushing
};

}  // namespace forkbench
