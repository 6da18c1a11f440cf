#pragma once
/// The vehicle file's "mast.lift" section (MastLiftSpec, vehicle_spec.h) and the statics of a
/// duplex or triplex lift, everything along the mast's axis (vertical at the design position):
///   carriage chain tension, each of n_c:  T_c = W_c / n_c,
///   duplex cylinder push, each of n_l:    F = (W_s + 2 W_c) / n_l,   p = F / A,
///   triplex stage chains, each of n_s:    T_s = (W_s + 2 W_c) / n_s,
///   triplex cylinder push:                F = (W_m + 2 W_s + 3 W_c) / n_l,
/// W_c the weight the carriage's chains hold (the carriage and what it carries: forks,
/// payload), W_s the inner stage's own, W_m the middle stage's: a sheave takes both strands
/// of each chain over it (2 T), a triplex's carriage chains pull their anchors on the middle
/// stage up (T_c). The chains are adjusted to be just taut, unloaded, at the design position;
/// loaded they stretch by T L_chain / EA, so each hung body hangs that much lower.
#include "bench/vehicle_spec.h"
#include "common/json_input.h"
#include "common/test_definition.h"

namespace forkbench {

/// Reads "mast.lift" into spec.mast.lift. Needs the joints read.
/// @throws InputError naming the field: a stage or carriage without its joint (the stage hung
///         on the mast, the carriage on the stage), a cylinder whose travel leaves its stroke or
///         that is not along the mast's axis, a chain whose strands do not run from the sheave
///         down, a travel range that does not hold the design position.
void readMastLiftSpec(const JsonObject& lift, VehicleSpec& spec);

struct LiftStatics {
    double carriedWeight_N = 0;     ///< W_c
    double stageWeight_N = 0;       ///< W_s
    double chainTension_N = 0;      ///< per carriage chain
    double cylinderPush_N = 0;      ///< per cylinder
    double pressure_Pa = 0;         ///< F / A
    double chainStretch_m = 0;      ///< T L_chain / EA at the design position
    double middleWeight_N = 0;      ///< W_m (a triplex)
    double stageChainTension_N = 0; ///< per stage chain (a triplex)
    double stageChainStretch_m = 0;
};
LiftStatics calcLiftStatics(const VehicleSpec& spec);

/// A chain's length over its two strands at the design position [m].
double calcChainDesignLength_m(const LiftChainSpec& chain);

/// The slides at the start: the stage's (in the mast, a triplex's in the middle stage), the
/// carriage's (in the stage) and a triplex's middle stage's (in the mast) from their design
/// positions, for the spec's start height with the chains loaded statically.
struct LiftSlides {
    double stage_m = 0, carriage_m = 0, middle_m = 0;
};
LiftSlides calcStartSlides(const VehicleSpec& spec);

/// The spec with its lift's joints (a triplex's middle stage's too) turned into sliders along the mast's axis when the lift
/// runs (MastLiftSpec::runs); unchanged otherwise. The model calls it.
VehicleSpec withLiftSlides(VehicleSpec spec);

/// `vehicle` set up for `test`: a test with a "lift" block (every lift cycle) runs the lift
/// (InputError naming both files when the vehicle describes none) at the test's start height
/// (InputError beyond the lift's reach) on its valve command, shifted by `recordStart_s` (the
/// simulation time of record time 0; closed for the other kinds). Unchanged without one.
VehicleSpec withTestLift(const VehicleSpec& vehicle, const TestDefinition& test, double recordStart_s);

}  // namespace forkbench
