#include "tests/support/synthetic_dataset.h"

#include "bench/extensions/model_extension.h"
#include "bench/obstacle_section.h"
#include "measurement/simulation.h"
#include "common/file_output.h"
#include "loads/butterworth.h"

#include <cmath>
#include <random>
#include <sstream>

namespace forkbench {

namespace {

/// Parameters of the hidden extension: log-uniform (or uniform) over the middle of each
/// parameter's bounds, so the effect is physical and visible, never at a bound.
std::map<std::string, double> drawParameters(const ModelExtension& e, std::mt19937_64& rng) {
    std::map<std::string, double> values;
    std::uniform_real_distribution<double> u(0.25, 0.75);
    for (const auto& p : e.parameters()) {
        const double s = u(rng);
        if (p.logScale && p.lower > 0)
            values[p.name] = std::exp(std::log(p.lower) + s * (std::log(p.upper) - std::log(p.lower)));
        else
            values[p.name] = p.lower + s * (p.upper - p.lower);
        // Keep the default's order of magnitude for play and gaps: mid-range of a gap
        // bound is already large; draw between half and twice the default instead.
        if (!p.logScale && p.defaultValue > 0 && p.name.find("gap") != std::string::npos)
            values[p.name] = p.defaultValue * std::exp(std::log(0.5) + s * std::log(4.0));
    }
    return values;
}

/// The truth is not the diagnosing model plus a switch: perturb what calibration leaves.
void perturbUnfittedProperties(VehicleSpec& spec, double scatter, std::mt19937_64& rng) {
    std::normal_distribution<double> n(0.0, scatter);
    for (auto& b : spec.bodies) {
        const double f = std::clamp(1.0 + n(rng), 0.9, 1.1);
        for (auto& row : b.mass.inertia_kgm2)
            for (double& x : row) x *= f;
        b.mass.com_m[2] *= std::clamp(1.0 + n(rng), 0.9, 1.1);
    }
    spec.solver.accuracy = 3e-5;
    spec.solver.max_step_s = 1e-3;
}

constexpr int kVisibilityAttempts = 8;

std::string hashName(std::uint64_t seed, const std::string& hidden) {
    std::uint64_t h = 1469598103934665603ULL ^ seed;
    for (char c : hidden) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ULL;
    std::ostringstream s;
    s << "dataset-" << std::hex << (h & 0xffffffffffULL);
    return s.str();
}


/// RMS over every channel and sample of the difference of two records [m/s^2].
double rmsDifference(const TimeHistory& a, const TimeHistory& b) {
    double sum = 0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < a.channels.size(); ++i)
        for (std::size_t k = 0; k < a.sampleCount(); ++k) {
            const double d = a.channels[i].values[k] - b.channels[i].values[k];
            sum += d * d;
            ++n;
        }
    return n ? std::sqrt(sum / static_cast<double>(n)) : 0.0;
}

}  // namespace

SyntheticDataset makeSyntheticDataset(const VehicleSpec& base, const TestDefinition& templateTest,
                                      const std::string& parentFolder, const SyntheticDatasetOptions& o) {
    std::mt19937_64 rng(o.seed);
    TestDefinition test = templateTest;
    if (o.record_length_s > 0) test.record_length_s = o.record_length_s;
    test.runs = o.runs;
    test.name = hashName(o.seed, o.hiddenExtension);
    SimulationOptions simOptions;
    simOptions.computeModes = false;

    VehicleSpec truth = base;
    perturbUnfittedProperties(truth, o.massPropertyScatter, rng);
    SyntheticDataset out;
    if (!o.hiddenExtension.empty()) {
        const ModelExtension& e = findExtension(o.hiddenExtension);
        // The truck the effect is switched on in: tyre_liftoff's is the one with the road imposed.
        VehicleSpec without = truth;
        if (o.hiddenExtension == "tyre_liftoff") without.excitation = Excitation::Imposed;
        const TimeHistory reference = simulateBumpTest(without, test, simOptions).run.channels;
        // Redraw until the effect shows in the record: an effect below the data's floor
        // is no test of a diagnosis (nobody could name it). The most visible draw wins
        // if none reaches the threshold.
        double bestVisibility = -1;
        for (int attempt = 0; attempt < kVisibilityAttempts && bestVisibility < o.minimumVisibility_mps2; ++attempt) {
            VehicleSpec candidate = without;
            const ExtensionSetting setting{e.id(), drawParameters(e, rng)};
            applyExtensions(candidate, {setting}, "synthetic truth");
            const double visibility = rmsDifference(simulateBumpTest(candidate, test, simOptions).run.channels, reference);
            if (visibility > bestVisibility) {
                bestVisibility = visibility;
                out.truth = setting;
                out.visibility_rms_mps2 = visibility;
            }
        }
        truth = without;
        applyExtensions(truth, {out.truth}, "synthetic truth");
    }
    out.folder = parentFolder + "/" + test.name;
    makeDirectories(out.folder + "/runs");

    std::normal_distribution<double> speed(0.0, o.speedScatter), noise(0.0, o.noise_mps2);
    std::uniform_int_distribution<int> jitter(-1, 1);
    TimeHistory average;
    for (int r = 0; r < o.runs; ++r) {
        TestDefinition runTest = test;
        runTest.speed_kmh = test.speed_kmh * (1.0 + speed(rng));
        TimeHistory ch = simulateBumpTest(truth, runTest, simOptions).run.channels;
        // The rig's alignment finds the onset to within a sample.
        const int shift = jitter(rng);
        for (auto& c : ch.channels) {
            std::vector<double> v(c.values.size());
            for (std::size_t k = 0; k < v.size(); ++k) {
                const long src = std::clamp<long>(static_cast<long>(k) + shift, 0, static_cast<long>(v.size()) - 1);
                v[k] = c.values[static_cast<std::size_t>(src)] + noise(rng);
            }
            c.values = lowpassZeroPhase(v, test.sample_rate_hz, test.lowpass_hz, 4);
        }
        std::ostringstream name;
        name << out.folder << "/runs/run_" << (r + 1 < 10 ? "0" : "") << (r + 1) << ".csv";
        writeTimeHistoryCsv(name.str(), ch, false);
        if (r == 0) {
            average = ch;
            for (auto& c : average.channels) for (double& x : c.values) x /= o.runs;
        } else {
            for (std::size_t i = 0; i < ch.channels.size(); ++i)
                for (std::size_t k = 0; k < ch.sampleCount(); ++k)
                    average.channels[i].values[k] += ch.channels[i].values[k] / o.runs;
        }
    }
    writeTimeHistoryCsv(out.folder + "/average.csv", average, false);

    nlohmann::json sensors = nlohmann::json::array();
    for (const auto& s : test.sensors) sensors.push_back(s);
    nlohmann::json obstacle = {{"shape", "trapezoid"},
                               {"height_m", test.obstacle.height_m},
                               {"top_width_m", test.obstacle.top_width_m},
                               {"ramp_width_m", test.obstacle.ramp_width_m},
                               {"x_position_m", test.obstacle.x_position_m}};
    if (test.obstacle.shape != ObstacleShape::Trapezoid) {  // a measured or meshed section: its points
        nlohmann::json x = nlohmann::json::array(), z = nlohmann::json::array();
        const ObstacleProfile section = makeObstacleProfile(test.obstacle, 0.0);  // outlives the loop
        for (const Point2& p : section.vertices()) {
            x.push_back(p.x);
            z.push_back(p.z);
        }
        obstacle = {{"shape", "profile"}, {"section", {{"x_m", x}, {"z_m", z}}}, {"x_position_m", test.obstacle.x_position_m}};
    }
    nlohmann::json j = {{"name", test.name},
                        {"sample_rate_hz", test.sample_rate_hz},
                        {"lowpass_hz", test.lowpass_hz},
                        {"speed_kmh", test.speed_kmh},
                        {"obstacle", obstacle},
                        {"front_impact_time_s", test.front_impact_time_s},
                        {"record_length_s", test.record_length_s},
                        {"sensors", sensors},
                        {"runs", o.runs},
                        {"units", "m/s^2"}};
    // The test's sensor roles, so that a test whose hubs are not FL, FR, RL, RR (a
    // three-wheeler's single rear "R") keeps them.
    j["reference_channel"] = test.reference_channel;
    if (!test.front_sensors.empty()) j["front_sensors"] = test.front_sensors;
    if (!test.rear_sensors.empty()) j["rear_sensors"] = test.rear_sensors;
    if (!test.chassis_sensor.empty()) j["chassis_sensor"] = test.chassis_sensor;
    if (!test.cabin_sensor.empty()) j["cabin_sensor"] = test.cabin_sensor;
    writeJsonFile(out.folder + "/test.json", j);
    return out;
}

}  // namespace forkbench
