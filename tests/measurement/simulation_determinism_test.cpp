// One simulated test is a function of its inputs alone: the same vehicle and test give the
// same integrator steps and bit-identical channels and loads whether the run is alone, runs
// beside another on a second thread, or finds the heap laid out differently (blocks of odd
// sizes allocated before it). The calibration simulates its Jacobian columns on --jobs
// threads and the diagnosis its candidates; any dependence on the thread or the addresses of
// the work arrays (a race, shared mutable state, or a numerical kernel whose rounding follows
// the alignment of its operands) would make their results depend on --jobs.
#include "measurement/simulation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

using namespace forkbench;

namespace {
const std::string kData = FORKBENCH_DATA_DIR;

struct Fingerprint {
    long steps = 0;
    double frontContact_s = 0;
    std::vector<Channel> channels, loads;
};

/// The bundled vehicle with the front ground stiffness scaled by `stiffnessFactor`, on the
/// bundled test with a 2.6 s record (both impacts and the pk windows).
struct Point {
    VehicleSpec vehicle;
    TestDefinition test;
};

Point makePoint(double stiffnessFactor) {
    Point p{readVehicleSpec(kData + "/vehicles/traigo80/vehicle.json"),
            readTestDefinition(kData + "/tests/traigo80-bump-11kmh")};
    p.vehicle.contacts.at("front").ground.stiffness_N_per_m_pow *= stiffnessFactor;
    p.test.record_length_s = 2.6;
    return p;
}

/// Fills freed heap memory with a byte pattern: blocks of many sizes written and released,
/// so a read of memory the run never wrote sees other bytes than in a clean process.
void dirtyHeap(unsigned char pattern) {
    std::vector<std::unique_ptr<unsigned char[]>> blocks;
    for (std::size_t i = 0; i < 3000; ++i) {
        const std::size_t n = 8 + (i * 37) % 6000;
        blocks.emplace_back(new unsigned char[n]);
        std::memset(blocks.back().get(), pattern, n);
    }
}

/// Simulates `p` with `shift_bytes` of heap taken before the run, so the model's work
/// arrays land at other addresses than in an unshifted run.
Fingerprint simulate(const Point& p, std::size_t shift_bytes) {
    std::unique_ptr<char[]> heapShift(shift_bytes ? new char[shift_bytes] : nullptr);
    if (shift_bytes) std::memset(heapShift.get(), 1, shift_bytes);
    SimulationOptions options;
    options.computeModes = false;
    options.identifyPitchSignal = false;
    const SimulationOutcome o = simulateBumpTest(p.vehicle, p.test, options);
    return {o.run.steps, o.run.frontContact_s, o.run.channels.channels, o.run.loads.channels};
}

bool bitIdentical(double a, double b) {
    std::uint64_t x, y;
    std::memcpy(&x, &a, sizeof x);
    std::memcpy(&y, &b, sizeof y);
    return x == y;
}

/// Empty when `b` is bit-identical to `a`, else what differs first.
std::string firstDifference(const Fingerprint& a, const Fingerprint& b) {
    std::ostringstream d;
    d.precision(17);
    if (a.steps != b.steps) d << "integrator steps " << a.steps << " vs " << b.steps << "; ";
    if (!bitIdentical(a.frontContact_s, b.frontContact_s))
        d << "front contact " << a.frontContact_s << " vs " << b.frontContact_s << " s; ";
    for (const auto* pair : {&a.channels, &a.loads}) {
        const auto& ca = *pair;
        const auto& cb = pair == &a.channels ? b.channels : b.loads;
        if (ca.size() != cb.size()) {
            d << "channel count " << ca.size() << " vs " << cb.size() << "; ";
            continue;
        }
        for (std::size_t c = 0; c < ca.size(); ++c) {
            if (ca[c].values.size() != cb[c].values.size()) {
                d << ca[c].name << ": " << ca[c].values.size() << " vs " << cb[c].values.size() << " samples; ";
                continue;
            }
            for (std::size_t k = 0; k < ca[c].values.size(); ++k)
                if (!bitIdentical(ca[c].values[k], cb[c].values[k])) {
                    d << ca[c].name << "[" << k << "] = " << ca[c].values[k] << " vs " << cb[c].values[k] << "; ";
                    break;
                }
        }
    }
    return d.str();
}

}  // namespace

TEST(SimulationDeterminism, SameStepsAndBitsSerialShiftedHeapAndOnTwoThreads) {
    // A point a finite-difference step off the nominal vehicle, as a calibration's Jacobian
    // asks for them.
    const Point p = makePoint(1.05);
    const Fingerprint reference = simulate(p, 0);
    ASSERT_GT(reference.steps, 0);
    for (const std::size_t shift : {8u, 40u}) {
        const std::string d = firstDifference(reference, simulate(p, shift));
        EXPECT_TRUE(d.empty()) << "after " << shift << " bytes of heap shift: " << d;
    }
    dirtyHeap(0xA5);
    const std::string dirty = firstDifference(reference, simulate(p, 24));
    EXPECT_TRUE(dirty.empty()) << "on a heap of freed 0xA5 bytes: " << dirty;
    // Two runs at once on two threads (each thread has its own malloc arena).
    Fingerprint concurrent[2];
    std::thread other([&] { concurrent[1] = simulate(p, 24); });
    concurrent[0] = simulate(p, 0);
    other.join();
    for (const Fingerprint& f : concurrent) {
        const std::string d = firstDifference(reference, f);
        EXPECT_TRUE(d.empty()) << "on two threads: " << d;
    }
    // The comparison itself sees a change in the last bit of one sample.
    Fingerprint nudged = reference;
    double& x = nudged.channels.at(0).values.at(0);
    x = std::nextafter(x, 1e300);
    EXPECT_FALSE(firstDifference(reference, nudged).empty());
}
