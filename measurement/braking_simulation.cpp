#include "measurement/braking_simulation.h"

#include "bench/mast_lift_spec.h"
#include "bench/payload.h"
#include "common/errors.h"
#include "common/stopwatch.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace forkbench {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The first sample from `from` on where the speed is at most `v`; npos when none.
std::size_t firstAtOrBelow(const std::vector<double>& speed, std::size_t from, double v) {
    for (std::size_t k = from; k < speed.size(); ++k)
        if (speed[k] <= v) return k;
    return std::string::npos;
}

/// Distance at the instant the speed crosses `v` between samples k - 1 and k (linear).
double distanceAtSpeed(const std::vector<double>& speed, const std::vector<double>& distance, std::size_t k, double v) {
    if (k == 0) return distance[0];
    const double w = (speed[k - 1] - v) / (speed[k - 1] - speed[k]);
    return distance[k - 1] + w * (distance[k] - distance[k - 1]);
}

}  // namespace

BrakingFeatures calcBrakingFeatures(const BrakingTestResult& run, const TestDefinition& test, const VehicleSpec& vehicle) {
    const std::vector<double>& v = run.motion.get("speed_mps").values;
    const std::vector<double>& s = run.motion.get("distance_m").values;
    const std::vector<double>& a = run.motion.get("deceleration_mps2").values;
    const std::size_t on = std::min(v.size() - 1, static_cast<std::size_t>(std::llround(test.braking.start_s * test.sample_rate_hz)));
    BrakingFeatures f;
    f.speedAtBrake_mps = v[on];
    const std::size_t stop = firstAtOrBelow(v, on, 0.01 * f.speedAtBrake_mps);
    f.stopTime_s = stop == std::string::npos ? kNaN : run.motion.time_s[stop];
    f.stoppingDistance_m = (stop == std::string::npos ? s.back() : s[stop]) - s[on];
    const double vb = 0.8 * f.speedAtBrake_mps, ve = 0.1 * f.speedAtBrake_mps;
    const std::size_t kb = firstAtOrBelow(v, on, vb), ke = firstAtOrBelow(v, on, ve);
    f.meanDeceleration_mps2 = ke == std::string::npos || kb == std::string::npos
                                  ? kNaN
                                  : (vb * vb - ve * ve) / (2 * (distanceAtSpeed(v, s, ke, ve) - distanceAtSpeed(v, s, kb, vb)));
    f.peakDeceleration_mps2 = *std::max_element(a.begin() + static_cast<long>(on), a.end());
    for (const auto& st : vehicle.stations) {
        const std::vector<double>& fx = run.loads.get("hub_" + st.name + "_Fx").values;
        const std::vector<double>& fz = run.loads.get("hub_" + st.name + "_Fz").values;
        double mx = 0, mz = -std::numeric_limits<double>::infinity();
        for (std::size_t k = on; k < fx.size(); ++k) {
            mx = std::max(mx, std::abs(fx[k]));
            mz = std::max(mz, fz[k]);
        }
        f.peakHubFx_N[st.name] = mx;
        f.peakHubFz_N[st.name] = mz;
    }
    return f;
}

BrakingOutcome simulateBrakingTest(const VehicleSpec& vehicle, const TestDefinition& test,
                                   const BrakingTestOptions& options) {
    requireTestKind(test, TestKind::Braking, "the braking simulation");
    const Stopwatch stopwatch;
    const ForkliftModel model(withTestLift(withPayload(vehicle, test.payload, test.folder + "/test.json: payload"), test, 0.0),
                              ObstacleDefinition{});
    BrakingOutcome out;
    out.run = runBrakingTest(model, test, options);
    out.features = calcBrakingFeatures(out.run, test, model.spec());
    out.wallTime_s = stopwatch.elapsed_s();
    return out;
}

}  // namespace forkbench
