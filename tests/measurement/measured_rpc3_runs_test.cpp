#include "measurement/measured_dataset.h"
#include "measurement/features.h"
#include "measurement/run_split.h"
#include "bench/vehicle_spec.h"
#include "common/errors.h"
#include "loads/rpc3.h"
#include "tests/scratch_dir.h"
#include "tests/support/rpc3_dataset.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

using namespace forkbench;
namespace fs = std::filesystem;

namespace {

const std::string kTraigo = std::string(FORKBENCH_DATA_DIR) + "/tests/traigo80-bump-11kmh";

using testing_rpc3::copyWithRpc3Runs;
using testing_rpc3::runName;

/// |a - b| within the rounding of a double to float32 (half an ulp, relative 2^-24), and a
/// little more for what a computation on rounded inputs adds.
void expectWithinFloat32(double a, double b, double factor, const std::string& what) {
    const double bound = factor * std::ldexp(std::max(std::abs(a), std::abs(b)), -24) + 1e-300;
    EXPECT_LE(std::abs(a - b), bound) << what << ": " << a << " vs " << b;
}

double largestMagnitude(const TimeHistory& h) {
    double m = 0;
    for (const Channel& c : h.channels)
        for (double v : c.values) m = std::max(m, std::abs(v));
    return m;
}

/// Largest sample-wise difference of two histories over every channel.
double largestDifference(const TimeHistory& a, const TimeHistory& b) {
    double d = 0;
    for (const Channel& c : a.channels) {
        const Channel& other = b.get(c.name);
        for (std::size_t k = 0; k < c.values.size(); ++k) d = std::max(d, std::abs(c.values[k] - other.values[k]));
    }
    return d;
}

/// Tiny dataset for the error cases: 100 Hz, 0.05 s (5 samples), sensors FL and RL.
struct TinyRpc3Dataset {
    std::string dir;
    TestDefinition test;

    explicit TinyRpc3Dataset(const std::string& tag, const std::string& extraJson = "",
                             const std::string& recordLength_s = "0.05") {
        const fs::path d = testing_scratch::scratchDir("rsp_" + tag);
        fs::remove_all(d);
        fs::create_directories(d / "runs");
        std::ofstream(d / "test.json")
            << R"({"sample_rate_hz": 100, "lowpass_hz": 40, "speed_kmh": 11,
                  "obstacle": {"shape": "trapezoid", "height_m": 0.033, "top_width_m": 0.2,
                               "ramp_width_m": 0.05, "x_position_m": 2.45},
                  "front_impact_time_s": 0.01, "sensors": ["FL", "RL"], "record_length_s": )"
            << recordLength_s << extraJson << "}";
        std::ofstream(d / "average.csv") << "time_s,FL_ax,FL_az,RL_ax,RL_az\n0,0,0,0,0\n0.01,0,0,0,0\n"
                                            "0.02,0,0,0,0\n0.03,0,0,0,0\n0.04,0,0,0,0\n";
        dir = d.string();
        test = readTestDefinition(dir);
    }

    /// A run of `samples` samples at `step`, channels FL_ax, FL_az, RL_ax, RL_az in m/s^2.
    static TimeHistory run(std::size_t samples = 5, double step = 0.01) {
        TimeHistory h;
        for (std::size_t k = 0; k < samples; ++k) h.time_s.push_back(static_cast<double>(k) * step);
        for (const char* name : {"FL_ax", "FL_az", "RL_ax", "RL_az"}) {
            Channel& c = h.add(name, "m/s^2");
            for (std::size_t k = 0; k < samples; ++k) c.values.push_back(0.5 * static_cast<double>(k) + c.name.size());
        }
        return h;
    }

    std::string write(const TimeHistory& h, std::size_t number = 1) const {
        const std::string path = (fs::path(dir) / "runs" / runName(number, ".rsp")).string();
        writeRpc3File(path, h);
        return path;
    }

    std::string error() const {
        try {
            readMeasuredDataset(dir);
        } catch (const InputError& e) {
            return e.what();
        }
        return "";
    }
};

}  // namespace

TEST(MeasuredRpc3Runs, RoundTripOfTheBundledTraigoRunsKeepsValuesFeaturesAndAlignedAverages) {
    const MeasuredDataset csv = readMeasuredDataset(kTraigo);
    const MeasuredDataset rsp = readMeasuredDataset(copyWithRpc3Runs(kTraigo, csv.runs, "rsp_traigo"));
    ASSERT_EQ(rsp.runs.size(), csv.runs.size());
    ASSERT_EQ(rsp.runFiles.size(), csv.runFiles.size());
    EXPECT_EQ(fs::path(rsp.runFiles.back()).filename(), "run_15.rsp");

    // Every run: the same channels in the same order, the record length of test.json (the
    // 10000 samples were written as 10 frames of 1024, the padding dropped), the same time
    // base, and each value the float32 rounding of the CSV's.
    for (std::size_t r = 0; r < csv.runs.size(); ++r) {
        const TimeHistory &a = csv.runs[r], &b = rsp.runs[r];
        ASSERT_EQ(b.sampleCount(), a.sampleCount());
        ASSERT_EQ(b.channels.size(), a.channels.size());
        for (std::size_t k = 0; k < a.sampleCount(); ++k) ASSERT_NEAR(b.time_s[k], a.time_s[k], 1e-12);
        for (std::size_t c = 0; c < a.channels.size(); ++c) {
            EXPECT_EQ(b.channels[c].name, a.channels[c].name);
            EXPECT_EQ(b.channels[c].unit, "m/s^2");
            for (std::size_t k = 0; k < a.sampleCount(); ++k)
                ASSERT_EQ(b.channels[c].values[k], static_cast<double>(static_cast<float>(a.channels[c].values[k])))
                    << "run " << r + 1 << " " << a.channels[c].name << " sample " << k;
        }
    }

    // The measured features as calibration and diagnosis compute them: per run pk1 and pk2 of
    // FL_az, and the runs aligned on both impacts, split odd (fit) / even (held out) and
    // averaged, with pk1, pk2 and the two body lines of each average.
    const double wheelbase = readVehicleSpec(std::string(FORKBENCH_DATA_DIR) + "/vehicles/traigo80/vehicle.json").wheelbase_m();
    const FeatureWindows w = calcFeatureWindows(csv.test, wheelbase, csv.test.record_length_s);
    for (std::size_t r = 0; r < csv.runs.size(); ++r) {
        const std::vector<double>&a = csv.runs[r].get("FL_az").values, &b = rsp.runs[r].get("FL_az").values;
        const SignalPeak pk1a = findMaximum(csv.runs[r].time_s, a, w.pk1Begin_s, w.pk1End_s, false);
        const SignalPeak pk1b = findMaximum(rsp.runs[r].time_s, b, w.pk1Begin_s, w.pk1End_s, false);
        const SignalPeak pk2a = findMaximum(csv.runs[r].time_s, a, w.pk2Begin_s, w.pk2End_s, true);
        const SignalPeak pk2b = findMaximum(rsp.runs[r].time_s, b, w.pk2Begin_s, w.pk2End_s, true);
        expectWithinFloat32(pk1a.value_mps2, pk1b.value_mps2, 1, "pk1 of run " + std::to_string(r + 1));
        expectWithinFloat32(pk2a.value_mps2, pk2b.value_mps2, 1, "pk2 of run " + std::to_string(r + 1));
        EXPECT_NEAR(pk1a.time_s, pk1b.time_s, 1e-12);
        EXPECT_NEAR(pk2a.time_s, pk2b.time_s, 1e-12);
    }

    const RunSplit splitA = splitRunsOddEven(csv, w, "the round trip");
    const RunSplit splitB = splitRunsOddEven(rsp, w, "the round trip");
    ASSERT_EQ(splitB.offsets.size(), splitA.offsets.size());
    // The alignment offsets come from cross-correlation peaks refined by a parabola: the
    // float32 rounding moves them by a fraction of a nanosecond (at most 0.3 ns here), against
    // the 0.5 ms sample step.
    for (std::size_t r = 0; r < splitA.offsets.size(); ++r) {
        EXPECT_NEAR(splitB.offsets[r].front_s, splitA.offsets[r].front_s, 1e-8) << "run " << r + 1;
        EXPECT_NEAR(splitB.offsets[r].rear_s, splitA.offsets[r].rear_s, 1e-8) << "run " << r + 1;
    }
    // An average of rounded values differs by at most the rounding of its largest value, plus
    // the interpolation of the slightly moved shifts: 4 float32 half-ulps of it (half of one
    // here).
    for (const auto& [a, b] : {std::pair{&splitA.fitAverage, &splitB.fitAverage},
                               std::pair{&splitA.heldoutAverage, &splitB.heldoutAverage}}) {
        const double scale = largestMagnitude(*a);
        EXPECT_LE(largestDifference(*a, *b), 4 * std::ldexp(scale, -24)) << "largest value " << scale;
        const SignalFeatures fa = extractFeatures(*a, csv.test, wheelbase);
        const SignalFeatures fb = extractFeatures(*b, rsp.test, wheelbase);
        expectWithinFloat32(fa.pk1.value_mps2, fb.pk1.value_mps2, 4, "pk1 of an aligned average");
        expectWithinFloat32(fa.pk2.value_mps2, fb.pk2.value_mps2, 4, "pk2 of an aligned average");
        EXPECT_NEAR(fa.pk1.time_s, fb.pk1.time_s, 1e-12);
        EXPECT_NEAR(fa.pk2.time_s, fb.pk2.time_s, 1e-12);
        // The body lines come from a nonlinear fit of the band-passed hubs, which averages the
        // rounding out: a few parts in 1e12 here; allow 1e-9 relative, far below the 0.01 Hz
        // the identification resolves.
        EXPECT_NEAR(fa.pitch.pitch_hz, fb.pitch.pitch_hz, 1e-9 * fa.pitch.pitch_hz);
        EXPECT_NEAR(fa.pitch.bounce_hz, fb.pitch.bounce_hz, 1e-9 * fa.pitch.bounce_hz);
    }
    fs::remove_all(fs::path(rsp.runFiles.front()).parent_path().parent_path());
}

TEST(MeasuredRpc3Runs, ThePaddedLastFrameIsDroppedToTheRecordLength) {
    const TinyRpc3Dataset d("padding", R"(, "runs": 2)");
    const TimeHistory written = TinyRpc3Dataset::run();
    d.write(written, 1);
    d.write(written, 2);
    ASSERT_EQ(readRpc3File(fs::path(d.dir).append("runs/run_01.rsp").string()).sampleCount(), kRpc3PointsPerFrame);
    const MeasuredDataset data = readMeasuredDataset(d.dir);
    ASSERT_EQ(data.runs.size(), 2u);
    EXPECT_EQ(data.runs[0].sampleCount(), 5u);
    EXPECT_EQ(data.runs[0].time_s, (std::vector<double>{0, 0.01, 0.02, 0.03, 0.04}));
    EXPECT_EQ(data.runs[1].get("RL_az").values, written.get("RL_az").values);
}

TEST(MeasuredRpc3Runs, AnotherSampleRateIsRefusedNotResampled) {
    const TinyRpc3Dataset d("rate");
    const std::string file = d.write(TinyRpc3Dataset::run(5, 0.02));
    const std::string msg = d.error();
    EXPECT_NE(msg.find(file + ": DELTA_T: 0.02 s (50 Hz), expected 1 / sample_rate_hz = 0.01 s (100 Hz"),
              std::string::npos) << msg;
    EXPECT_NE(msg.find("not resampled"), std::string::npos) << msg;
}

TEST(MeasuredRpc3Runs, ChannelNamesAreCheckedAgainstTestJsonNamingTheHeaderEntry) {
    const TinyRpc3Dataset d("names", R"(, "channels": ["FL_ax", "FL_az", "RL_ax", "RL_az"])");
    TimeHistory h = TinyRpc3Dataset::run();
    const std::vector<double> values = h.channels[0].values;  // add() may move the channels
    h.add("FL_ay", "m/s^2").values = values;
    const std::string file = d.write(h);
    const std::string msg = d.error();
    EXPECT_NE(msg.find(file + ": DESC.CHAN_5 (\"FL_ay\"): channel is not among the \"channels\" declared in "
                              "test.json (FL_ax, FL_az, RL_ax, RL_az)"),
              std::string::npos) << msg;
    h.channels.pop_back();

    h.channels[1].name = "FL_ay";
    d.write(h);
    EXPECT_NE(d.error().find(file + ": RPC III header: sensor \"FL\" has no \"FL_az\" channel"), std::string::npos)
        << d.error();
    h.channels[1].name = "XX_az";
    d.write(h);
    EXPECT_NE(d.error().find("DESC.CHAN_2 (\"XX_az\"): sensor \"XX\" is not listed"), std::string::npos) << d.error();
    h.channels[1].name = "FL_ax";
    d.write(h);
    EXPECT_NE(d.error().find("DESC.CHAN_2 (\"FL_ax\"): channel name repeats an earlier one"), std::string::npos)
        << d.error();
}

TEST(MeasuredRpc3Runs, AUnitOtherThanMetresPerSecondSquaredNamesTheChannel) {
    const TinyRpc3Dataset d("units");
    TimeHistory h = TinyRpc3Dataset::run();
    h.channels[2].unit = "g";
    const std::string file = d.write(h);
    EXPECT_NE(d.error().find(file + ": UNITS.CHAN_3 (channel \"RL_ax\"): unit \"g\", expected \"m/s^2\""),
              std::string::npos) << d.error();
    h.channels[2].unit = "";
    d.write(h);
    EXPECT_NE(d.error().find("UNITS.CHAN_3 (channel \"RL_ax\"): no unit, expected \"m/s^2\""), std::string::npos)
        << d.error();
}

TEST(MeasuredRpc3Runs, ARecordOfAnotherLengthIsRefused) {
    const TinyRpc3Dataset d("length");
    // 1100 samples need two frames: far more than the padding of a 5-sample record.
    const std::string file = d.write(TinyRpc3Dataset::run(1100));
    const std::string msg = d.error();
    EXPECT_NE(msg.find(file + ": FRAMES x PTS_PER_FRAME: 2048 samples per channel, expected fewer than 1029 for the "
                              "record of 5 samples"),
              std::string::npos) << msg;

    // And a file shorter than the record: 20 s at 100 Hz is 2000 samples, one frame 1024.
    const TinyRpc3Dataset longer("length_long", "", "20");
    const std::string shortFile = longer.write(TinyRpc3Dataset::run());
    try {
        readMeasuredRun(shortFile, longer.test);
        ADD_FAILURE() << "a 1024-sample file passed for a 2000-sample record";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(shortFile + ": FRAMES x PTS_PER_FRAME: 1024 samples per channel, "
                                                         "expected at least 2000"),
                  std::string::npos) << e.what();
    }
}

TEST(MeasuredRpc3Runs, CsvAndRpc3RunsInOneDatasetAreRefused) {
    const TinyRpc3Dataset d("mixed");
    d.write(TinyRpc3Dataset::run(), 1);
    std::ofstream(fs::path(d.dir) / "runs" / "run_02.csv") << "time_s,FL_ax,FL_az,RL_ax,RL_az\n";
    const std::string msg = d.error();
    EXPECT_NE(msg.find("runs: holds both CSV (run_02.csv) and RPC III (run_01.rsp) run files"), std::string::npos)
        << msg;
}

TEST(MeasuredRpc3Runs, AMisnamedRpc3FileIsRefused) {
    const TinyRpc3Dataset d("misnamed");
    writeRpc3File((fs::path(d.dir) / "runs" / "first.rsp").string(), TinyRpc3Dataset::run());
    EXPECT_NE(d.error().find("first.rsp: not a run file name (expected run_01.rsp, run_02.rsp, ...)"),
              std::string::npos) << d.error();
}
