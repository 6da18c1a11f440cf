#pragma once
/// The vehicle file's "mast.lift" section (MastLiftSpec, vehicle_spec.h) and the statics of a
/// duplex lift, everything along the mast's axis (vertical at the design position):
///   chain tension, each of n_c chains:   T = W_c / n_c,
///   cylinder push, each of n_l:          F = (W_s + 2 W_c) / n_l,   p = F / A,
/// W_c the weight the chains hold (the carriage and what it carries: forks, payload) and W_s
/// the inner stage's own: the sheave on the stage takes both strands of each chain (2 T).
/// The chains are adjusted to be just taut, unloaded, at the design position; loaded they
/// stretch by T L_chain / EA, so the carriage hangs that much lower in the stage.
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
    double chainTension_N = 0;      ///< per chain
    double cylinderPush_N = 0;      ///< per cylinder
    double pressure_Pa = 0;         ///< F / A
    double chainStretch_m = 0;      ///< T L_chain / EA at the design position
};
LiftStatics calcLiftStatics(const VehicleSpec& spec);

/// A chain's length over its two strands at the design position [m].
double calcChainDesignLength_m(const LiftChainSpec& chain);

/// The slides at the start: the stage's and the carriage's (in the stage) from their design
/// positions, for the spec's start height with the chains loaded statically.
struct LiftSlides {
    double stage_m = 0, carriage_m = 0;
};
LiftSlides calcStartSlides(const VehicleSpec& spec);

/// The spec with its lift's joints turned into sliders along the mast's axis when the lift
/// runs (MastLiftSpec::runs); unchanged otherwise. The model calls it.
VehicleSpec withLiftSlides(VehicleSpec spec);

/// `vehicle` set up for `test`: a test with a "lift" block (every lift cycle) runs the lift
/// (InputError naming both files when the vehicle describes none) at the test's start height
/// (InputError beyond the lift's reach) on its valve command, shifted by `recordStart_s` (the
/// simulation time of record time 0; closed for the other kinds). Unchanged without one.
VehicleSpec withTestLift(const VehicleSpec& vehicle, const TestDefinition& test, double recordStart_s);

}  // namespace forkbench
