// An extension's signature on hand-made records: the residual counts only the signature's
// channels, windows and band. A knock's band ignores a low-frequency error that a whole-
// record residual would count; a window closes after the measured flight plus the ringing;
// a band below the split band-passes the low band.
#include "diagnosis/diagnosis_signature.h"
#include "common/errors.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

using namespace forkbench;

namespace {

constexpr double kRate = 2000;
constexpr double kLength_s = 3.0;
constexpr double kFront_s = 0.75, kRear_s = 1.55;
const double kPi = std::acos(-1.0);

using Signal = std::function<double(double)>;

TimeHistory record(const std::vector<std::pair<std::string, Signal>>& channels) {
    TimeHistory h;
    const auto n = static_cast<std::size_t>(kLength_s * kRate);
    for (std::size_t k = 0; k < n; ++k) h.time_s.push_back(static_cast<double>(k) / kRate);
    for (const auto& [name, f] : channels) {
        Channel c{name, "m/s^2", {}};
        for (double t : h.time_s) c.values.push_back(f(t));
        h.channels.push_back(c);
    }
    return h;
}

/// A 150 Hz knock of 20 ms under a Hann window at t0.
double knock(double t, double t0) {
    const double s = t - t0;
    return std::abs(s) > 0.01 ? 0.0 : 20 * 0.5 * (1 + std::cos(kPi * s / 0.01)) * std::sin(2 * kPi * 150 * s);
}

double zero(double) { return 0.0; }

/// The rear hub flies (reads -g) between the rear impact + 0.05 s and + 0.25 s.
double rearFlight(double t) { return t > kRear_s + 0.05 && t < kRear_s + 0.25 ? -9.81 : 0.0; }

DiagnosisData makeData(const TimeHistory& measuredAverage) {
    DiagnosisData d;
    d.average = measuredAverage;
    for (const Channel& c : measuredAverage.channels) d.channels.push_back(c.name);
    d.windows.frontImpact_s = kFront_s;
    d.windows.rearImpact_s = kRear_s;
    d.begin = static_cast<std::size_t>((kFront_s - 0.05) * kRate);
    d.end = static_cast<std::size_t>((kRear_s + 0.8) * kRate);
    d.split.top_hz = 400;
    d.split.quietBegin_s = 0.05;
    d.split.quietEnd_s = 0.6;
    return d;
}

ExtensionSignature knockAtTheRear() {
    ExtensionSignature s;
    s.channels = {"RL_az"};
    s.windows = {{SignatureAnchor::RearImpact, 0.02, 0.15, false}};
    s.low_hz = 40;
    s.high_hz = 0;
    return s;
}

double residual(const DiagnosisData& d, const ResolvedSignature& s, const TimeHistory& model) {
    return signatureResidualRms(d, s, splitBands({&model}, d.split), splitBands({&d.average}, d.split));
}

}  // namespace

TEST(Signature, AKnockBandIgnoresALowFrequencyError) {
    const Signal measuredRl = [](double t) { return rearFlight(t) + knock(t, kRear_s + 0.3); };
    const TimeHistory measured = record({{"RL_az", measuredRl}, {"CH_az", zero}});
    const DiagnosisData d = makeData(measured);
    const ResolvedSignature s = resolveSignature("test", knockAtTheRear(), d);
    ASSERT_EQ(s.channels, std::vector<std::string>{"RL_az"});
    EXPECT_FALSE(s.low);  // 40 Hz and up: the high bands only
    // The model that knocks, with a 3 Hz pitch error of 5 m/s^2 on every channel besides:
    // nothing of it inside the knock's band.
    const Signal pitchError = [](double t) { return 5 * std::sin(2 * kPi * 3 * t); };
    const TimeHistory knocking = record({{"RL_az", [&](double t) { return measuredRl(t) + pitchError(t); }},
                                         {"CH_az", pitchError}});
    const TimeHistory quiet = record({{"RL_az", rearFlight}, {"CH_az", zero}});
    const double knockingRms = residual(d, s, knocking), quietRms = residual(d, s, quiet);
    EXPECT_LT(knockingRms, 0.05 * quietRms);
    EXPECT_GT(quietRms, 0.5);
}

TEST(Signature, TheWindowClosesAfterTheMeasuredFlightAndItsRinging) {
    // The flight ends at t_r + 0.25 s: the window closes 0.15 s later, at t_r + 0.40 s. A
    // knock at t_r + 0.3 s is inside, one at t_r + 0.6 s outside.
    const TimeHistory measured = record({{"RL_az", rearFlight}});
    const DiagnosisData d = makeData(measured);
    const ResolvedSignature s = resolveSignature("test", knockAtTheRear(), d);
    ASSERT_EQ(s.spans.size(), 1u);
    EXPECT_NEAR(static_cast<double>(s.spans[0].first) / kRate, kRear_s - 0.02, 1.0 / kRate);
    EXPECT_NEAR(static_cast<double>(s.spans[0].second) / kRate, kRear_s + 0.40, 1.0 / kRate);
    const TimeHistory inside = record({{"RL_az", [](double t) { return rearFlight(t) + knock(t, kRear_s + 0.3); }}});
    const TimeHistory outside = record({{"RL_az", [](double t) { return rearFlight(t) + knock(t, kRear_s + 0.6); }}});
    EXPECT_GT(residual(d, s, inside), 0.3);
    EXPECT_LT(residual(d, s, outside), 0.02 * residual(d, s, inside));
}

TEST(Signature, ABandBelowTheSplitBandPassesTheLowBand) {
    // [5, 20] Hz: a 10 Hz error of 1 m/s^2 counts whole (RMS 0.71), a 1 Hz error of 1 m/s^2
    // nearly not (a 4th-order zero-phase high-pass at 5 Hz: |H|^2 = 1 / (1 + 5^8) at 1 Hz).
    const TimeHistory measured = record({{"CH_az", zero}});
    DiagnosisData d = makeData(measured);
    ExtensionSignature sig;
    sig.channels = {"CH_az"};
    sig.windows = {{SignatureAnchor::FrontImpact, 0.02, 0.0, true}};
    sig.low_hz = 5;
    sig.high_hz = 20;
    const ResolvedSignature s = resolveSignature("test", sig, d);
    EXPECT_TRUE(s.low);
    EXPECT_TRUE(s.envelopes.empty());
    const TimeHistory tenHz = record({{"CH_az", [](double t) { return std::sin(2 * kPi * 10 * t); }}});
    const TimeHistory oneHz = record({{"CH_az", [](double t) { return std::sin(2 * kPi * 1 * t); }}});
    EXPECT_NEAR(residual(d, s, tenHz), std::sqrt(0.5), 0.05);
    EXPECT_LT(residual(d, s, oneHz), 0.02);
}

TEST(Signature, MissingChannelsAndEmptyBandsAreInputErrors) {
    const DiagnosisData d = makeData(record({{"CH_az", zero}}));
    ExtensionSignature sig = knockAtTheRear();  // RL_az only
    EXPECT_THROW(resolveSignature("test", sig, d), InputError);
    sig.channels = {"CH_az"};
    sig.low_hz = 500;  // above the rig's 400 Hz low-pass
    EXPECT_THROW(resolveSignature("test", sig, d), InputError);
}
