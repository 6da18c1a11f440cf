#pragma once
/// The loads of a running lift for loads.csv (interface_loads.h adds them after the tilt
/// cylinders), in this order:
///   <lift cylinder>_{F,p,x}   push (N), gauge pressure (Pa), extension (m)
///   <chain>_T                 chain tension (N, never negative): the carriage's, then a
///                             triplex's stage chains
///   stage_slide_m, carriage_slide_m[, middle_slide_m]   the inner stage's slide in its guide
///                             (the mast; a triplex's middle stage), the carriage's in the
///                             stage and a triplex's middle stage's in the mast, from their
///                             design positions (m)
///   carriage_lift_m           the carriage's lift above its design position: their sum (m)
///   stage_stop_F, carriage_stop_F[, middle_stop_F]   the end stops' push on the slide, along
///                             it (N; up at the bottom stop, down at the top)
///   lift_stops_absorbed_J     the work every slide's end stops have absorbed (J)
///   {stage,carriage[,middle]}_rollers_{lower,upper}_{Fx,Fy}  the guide rollers' load on the
///                             body the slide runs in, in its frame (N): the slide's mobilizer
///                             reaction (its force and moment across the axis) shared by the
///                             two roller pairs at their current heights (statically
///                             determinate)
///   {stage,carriage[,middle]}_friction_F, lift_friction_dissipated_J   with roller friction:
///                             its force along each slide (N) and the work dissipated (J)
#include "bench/forklift_model.h"
#include "loads/time_history.h"

#include <functional>

namespace forkbench {

/// Nothing when the lift does not run.
void addLiftChannels(const ForkliftModel& model, TimeHistory& history);

/// One sample of those channels through `put`; `reactions` are the mobilizer reactions of
/// the state (SimbodyMatterSubsystem::calcMobilizerReactionForces). Needs Stage::Acceleration.
void appendLiftSample(const ForkliftModel& model, const SimTK::State& state,
                      const SimTK::Vector_<SimTK::SpatialVec>& reactions, const std::function<void(double)>& put);

}  // namespace forkbench
