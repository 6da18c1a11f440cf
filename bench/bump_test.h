#pragma once
/// The study's test sequence on one truck and one test definition:
/// (1) static equilibrium, (2) the dynamic run from equilibrium: driven wheels brought
/// from rest to the test speed by the cubic law, or the equilibrium set rolling at the
/// test speed at the ramp's end (the vehicle file's drive.start), transients left to
/// decay, then the obstacle. The obstacle is placed from `x_position_m` once the truck's position at the
/// record start is known; the output window is aligned on the simulation's own first
/// front-tyre contact with the obstacle at `front_impact_time_s`, as the rig's runs are
/// aligned on the detected impact. Channels are conditioned like the rig's: sampled at its
/// rate, zero-phase low-passed at its cut-off, gravity removed.
#include "bench/forklift_model.h"
#include "bench/run_start.h"
#include "common/test_definition.h"
#include "loads/time_history.h"

#include <functional>
#include <string>
#include <vector>

namespace forkbench {

struct BumpTestOptions {
    /// The obstacle is placed this long before the nominal record start, and the first
    /// front contact may come this much later than nominal [s].
    double margin_s = 0.3;
    /// Extra samples simulated before and after the record so the zero-phase low-pass
    /// has no edge effects inside it [s].
    double padding_s = 0.1;
    /// Order of the single-pass Butterworth design of the rig's zero-phase low-pass.
    int lowpassOrder = 4;
    /// Integrator steps the whole run may take before it fails as a ComputationError
    /// (0: no limit). Steps are deterministic, unlike wall time, so a budget gives the same
    /// verdict on every machine: a model driven into chatter fails instead of crawling.
    long maxSteps = 0;
    /// Progress messages for long work (stderr in the command line).
    std::function<void(const std::string&)> progress;
    /// Called with every record sample's state, realized to Acceleration (tests, probes).
    std::function<void(const SimTK::State&)> onSample;
};

struct BumpTestResult {
    TimeHistory channels;             ///< rig layout, record window, time from 0
    TimeHistory loads;                ///< interface and contact loads, same window
    std::vector<StationStatics> statics;
    SimTK::State equilibrium;         ///< the static equilibrium the run started from
    double rollingRadius_m = 0;       ///< loaded radius of the driven tyres at rest
    double recordStart_s = 0;         ///< simulation time of record time 0
    double frontContact_s = 0;        ///< simulation time of the first front obstacle contact
    double simulatedTime_s = 0;       ///< span integrated (run-up or rolling start to the record's end)
    long steps = 0;                   ///< integrator steps taken
};

/// @throws ComputationError when the equilibrium fails, the integration fails or
/// diverges (with the simulated time and the reason), or the front tyres never meet the
/// obstacle near the expected time.
BumpTestResult runBumpTest(const ForkliftModel& model, const TestDefinition& test,
                           const BumpTestOptions& options = {});

}  // namespace forkbench
