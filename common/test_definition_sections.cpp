// The sections of test.json beside its top-level fields: the obstacle of a bump test, the
// braking manoeuvre of a braking test and the payload of either.
#include "common/test_definition_sections.h"

#include "common/errors.h"
#include "common/named_choice.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

namespace forkbench {

void checkWithinRecord(const JsonObject& o, const std::string& key, double value_s, double recordLength_s) {
    if (value_s >= 0 && value_s < recordLength_s) return;
    std::ostringstream msg;
    msg << o.where(key) << ": value " << value_s << " s is not within the record [0, " << recordLength_s << ") s";
    throw InputError(msg.str());
}

void checkObstacleSection(const std::vector<double>& x, const std::vector<double>& z, const std::string& where) {
    auto fail = [&](std::size_t i, const std::string& what) {
        std::ostringstream msg;
        msg << where << ": point " << i << " (x " << x[i] << " m, z " << z[i] << " m): " << what;
        throw InputError(msg.str());
    };
    if (x.size() != z.size())
        throw InputError(where + ": x_m has " + std::to_string(x.size()) + " values, z_m " + std::to_string(z.size()) +
                         " (expected one z per x)");
    if (x.size() < 3) throw InputError(where + ": " + std::to_string(x.size()) + " points (expected at least 3)");
    if (std::abs(x.front()) > 1e-9 || std::abs(z.front()) > 1e-9)
        fail(0, "the section starts at its leading bottom edge (expected x = 0, z = 0)");
    if (std::abs(z.back()) > 1e-9) fail(x.size() - 1, "the section ends on the ground (expected z = 0)");
    double top = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        if (i > 0 && x[i] < x[i - 1]) fail(i, "x decreases (expected x never to decrease along the section)");
        if (z[i] < 0) fail(i, "below the ground (expected z >= 0)");
        top = std::max(top, z[i]);
    }
    if (!(top > 0)) throw InputError(where + ": the section never rises above the ground");
}

namespace {

/// A measured section: its points, its height their highest (a declared height_m must agree).
void readProfileObstacle(const JsonObject& o, ObstacleDefinition& obstacle) {
    const JsonObject s = o.getObject("section");
    obstacle.section_x_m = s.getNumberArray("x_m");
    obstacle.section_z_m = s.getNumberArray("z_m");
    checkObstacleSection(obstacle.section_x_m, obstacle.section_z_m, s.where());
    obstacle.height_m = *std::max_element(obstacle.section_z_m.begin(), obstacle.section_z_m.end());
    if (o.has("height_m") && std::abs(o.getPositive("height_m") - obstacle.height_m) > 1e-3)
        throw InputError(o.where("height_m") + ": value " + std::to_string(o.getPositive("height_m")) +
                         " m does not match the section's highest point " + std::to_string(obstacle.height_m) + " m");
}

/// A CAD mesh of the obstacle: the file beside test.json, its unit, the declared height.
void readMeshObstacle(const JsonObject& root, const JsonObject& o, ObstacleDefinition& obstacle) {
    obstacle.height_m = o.getPositive("height_m");
    obstacle.mesh_file = (std::filesystem::path(root.file()).parent_path() / o.getString("mesh_file")).string();
    obstacle.mesh_unit = o.getChoice("mesh_unit", {"m", "mm"}, "m");
}

/// The rig's trapezoid: height, flat top and ramps, not all of zero length.
void readTrapezoidObstacle(const JsonObject& o, ObstacleDefinition& obstacle) {
    obstacle.height_m = o.getPositive("height_m");
    obstacle.top_width_m = o.getNumber("top_width_m", 0.0, 1e300);
    obstacle.ramp_width_m = o.getNumber("ramp_width_m", 0.0, 1e300);
    if (!(obstacle.top_width_m + 2 * obstacle.ramp_width_m > 0))
        throw InputError(o.where("top_width_m") +
                         ": the obstacle has zero length (top_width_m and ramp_width_m are both 0)");
}

}  // namespace

ObstacleDefinition readObstacle(const JsonObject& root) {
    const JsonObject o = root.getObject("obstacle");
    ObstacleDefinition obstacle;
    obstacle.shape =
        getNamedChoice(o, "shape", {ObstacleShape::Trapezoid, ObstacleShape::Profile, ObstacleShape::Mesh});
    obstacle.x_position_m = o.getPositive("x_position_m");
    switch (obstacle.shape) {
    case ObstacleShape::Trapezoid: readTrapezoidObstacle(o, obstacle); break;
    case ObstacleShape::Profile: readProfileObstacle(o, obstacle); break;
    case ObstacleShape::Mesh: readMeshObstacle(root, o, obstacle); break;
    }
    return obstacle;
}

/// The braking block: when the brakes come on, how far and how fast.
BrakingDefinition readBraking(const JsonObject& root, double recordLength_s) {
    const JsonObject o = root.getObject("braking");
    BrakingDefinition b;
    b.start_s = o.getNumber("start_s");
    checkWithinRecord(o, "start_s", b.start_s, recordLength_s);
    b.demand = o.getNumber("demand", 1.0, 1e-3, 1.0);
    b.rise_time_s = o.getNumber("rise_time_s", 0.2, 1e-3, 10.0);
    o.allow("description");
    o.rejectUnknownKeys();
    return b;
}

LiftDefinition readLift(const JsonObject& root, double recordLength_s, bool withValve) {
    const JsonObject o = root.getObject("lift");
    LiftDefinition l;
    l.given = true;
    l.start_height_m = o.getNumber("start_height_m", 0.0, 0.0, 20.0);
    if (withValve) {
        const JsonObject v = o.getObject("valve");
        l.valve_time_s = v.getNumberArray("time_s");
        l.valve_command = v.getNumberArray("command");
        if (l.valve_time_s.empty() || l.valve_time_s.size() != l.valve_command.size())
            throw InputError(v.where("command") + ": " + std::to_string(l.valve_command.size()) +
                             " values for " + std::to_string(l.valve_time_s.size()) +
                             " times (expected one command per time, at least one)");
        for (std::size_t k = 0; k < l.valve_time_s.size(); ++k) {
            const double t = l.valve_time_s[k], u = l.valve_command[k];
            if (!(t >= 0 && t <= recordLength_s) || (k > 0 && !(t > l.valve_time_s[k - 1])))
                throw InputError(v.where("time_s") + "[" + std::to_string(k) + "]: value " + std::to_string(t) +
                                 " s (expected increasing times within the record, 0 to " +
                                 std::to_string(recordLength_s) + " s)");
            if (!(u >= -1 && u <= 1))
                throw InputError(v.where("command") + "[" + std::to_string(k) + "]: value " + std::to_string(u) +
                                 " (expected -1 full lowering to +1 full lift)");
        }
        v.allow("description");
        v.rejectUnknownKeys();
    } else if (o.has("valve")) {
        throw InputError(o.where("valve") + ": only a lift cycle drives the lift valve (give \"kind\": \"lift_cycle\")");
    }
    o.allow("description");
    o.rejectUnknownKeys();
    return l;
}

/// The payload block: a rigid load on a body (the forks by default).
PayloadDefinition readPayload(const JsonObject& root) {
    const JsonObject o = root.getObject("payload");
    PayloadDefinition p;
    p.mass_kg = o.getNumber("mass_kg", 1e-3, 1e6);
    p.com_m = o.getVec3("com_m");
    p.inertia_kgm2 = o.getVec3("inertia_kgm2", {0, 0, 0});
    for (int i = 0; i < 3; ++i)
        if (!(p.inertia_kgm2[i] >= 0))
            throw InputError(o.where("inertia_kgm2") + "[" + std::to_string(i) + "]: value " +
                             std::to_string(p.inertia_kgm2[i]) + " must not be negative");
    const auto& I = p.inertia_kgm2;
    if (I[0] + I[1] < I[2] || I[1] + I[2] < I[0] || I[0] + I[2] < I[1])
        throw InputError(o.where("inertia_kgm2") +
                         ": violates the triangle inequality of principal moments (each at most the sum of the others)");
    p.body = o.getString("body", "forks");
    o.allow("description");
    o.rejectUnknownKeys();
    return p;
}

}  // namespace forkbench
