#include "common/test_definition.h"
#include "common/test_definition_sections.h"

#include "common/errors.h"
#include "common/json_input.h"
#include "common/message_text.h"
#include "common/named_choice.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>
#include <stdexcept>

namespace forkbench {

std::string toString(ObstacleShape shape) {
    switch (shape) {
    case ObstacleShape::Trapezoid: return "trapezoid";
    case ObstacleShape::Profile: return "profile";
    case ObstacleShape::Mesh: return "mesh";
    }
    throw std::logic_error("ObstacleShape out of range");
}

std::string toString(TestKind kind) {
    switch (kind) {
    case TestKind::Bump: return "bump";
    case TestKind::Braking: return "braking";
    case TestKind::LiftCycle: return "lift_cycle";
    }
    throw std::logic_error("TestKind out of range");
}

void requireTestKind(const TestDefinition& test, TestKind kind, const std::string& what) {
    if (test.kind == kind) return;
    const std::string name = toString(kind);
    throw InputError((test.folder.empty() ? std::string("test.json") : test.folder + "/test.json") + ": kind: \"" +
                     toString(test.kind) + "\" is not a " + name + " test, and " + what + " is defined on the " + name +
                     " test only (expected kind \"" + name + "\")");
}

std::size_t TestDefinition::sampleCount() const {
    return static_cast<std::size_t>(std::llround(record_length_s * sample_rate_hz));
}

std::vector<std::string> TestDefinition::hubSensors() const {
    std::vector<std::string> all = front_sensors;
    all.insert(all.end(), rear_sensors.begin(), rear_sensors.end());
    return all;
}

std::vector<std::string> TestDefinition::verticalChannels(const std::vector<std::string>& sensors) {
    std::vector<std::string> channels;
    for (const auto& s : sensors) channels.push_back(s + "_az");
    return channels;
}

std::string resolveChannelRole(const std::string& channel, const TestDefinition& test, const std::string& where) {
    if (channel.empty() || channel.front() != '{') return channel;
    if (channel == "{reference}") return test.reference_channel;
    if (channel == "{rear}") return test.rearReferenceChannel();
    if (channel == "{chassis}") {
        if (test.chassis_sensor.empty())
            throw InputError(where + ": \"{chassis}\" names the chassis sensor, and " + test.folder +
                             "/test.json has none (give \"chassis_sensor\" there, or name the channel)");
        return test.chassis_sensor + "_az";
    }
    throw InputError(where + ": \"" + channel + "\" is not a channel role (expected {reference}, {rear} or {chassis})");
}

std::vector<std::string> resolveChannelRoles(const std::vector<std::string>& channels, const TestDefinition& test,
                                             const std::string& where) {
    std::vector<std::string> out;
    for (const auto& c : channels) out.push_back(resolveChannelRole(c, test, where));
    return out;
}

std::string TestDefinition::rearReferenceChannel() const {
    if (rear_sensors.empty())
        throw InputError((folder.empty() ? std::string("test.json") : folder + "/test.json") +
                         ": rear_sensors: the test has no rear hub sensor (name one, or list RL or RR in \"sensors\")");
    return rear_sensors.front() + "_az";
}

bool TestDefinition::isHubVertical(const std::string& channel) const {
    const std::vector<std::string> hubs = verticalChannels(hubSensors());
    return std::find(hubs.begin(), hubs.end(), channel) != hubs.end();
}

namespace {

/// "data/tests/bump/" and "data/tests/bump" both give "bump".
std::string folderName(const std::string& folder) {
    std::filesystem::path p = std::filesystem::path(folder).lexically_normal();
    if (p.filename().empty()) p = p.parent_path();
    return p.filename().string();
}

/// Sensor names become column prefixes `<SENSOR>_a<axis>`: letters and digits only.
void checkSensorName(const JsonObject& root, std::size_t index, const std::string& name) {
    const std::string field = root.where("sensors") + "[" + std::to_string(index) + "]";
    if (name.empty()) throw InputError(field + ": sensor name is empty");
    for (char c : name)
        if (!std::isalnum(static_cast<unsigned char>(c)))
            throw InputError(field + ": sensor name " + quoteForMessage(name) +
                             " may hold only letters and digits (it prefixes columns like <SENSOR>_az)");
}

std::vector<std::string> readSensors(const JsonObject& root) {
    const std::vector<std::string> sensors = root.getStringArray("sensors");
    if (sensors.empty()) throw InputError(root.where("sensors") + ": the list of sensors is empty");
    std::set<std::string> seen;
    for (std::size_t i = 0; i < sensors.size(); ++i) {
        checkSensorName(root, i, sensors[i]);
        if (!seen.insert(sensors[i]).second)
            throw InputError(root.where("sensors") + "[" + std::to_string(i) + "]: sensor " +
                             quoteForMessage(sensors[i]) + " is listed twice");
    }
    return sensors;
}

/// The declared column names: each `<sensor>_a{x,y,z}` of a listed sensor, no duplicates,
/// every sensor with its x and z columns. A leading "time_s" is accepted and dropped.
std::vector<std::string> readChannels(const JsonObject& root, const std::vector<std::string>& sensors) {
    std::vector<std::string> channels = root.getStringArray("channels");
    if (!channels.empty() && channels.front() == "time_s") channels.erase(channels.begin());
    const std::set<std::string> sensorSet(sensors.begin(), sensors.end());
    std::set<std::string> seen;
    for (std::size_t i = 0; i < channels.size(); ++i) {
        const std::string field = root.where("channels") + "[" + std::to_string(i) + "]";
        const std::string& c = channels[i];
        const auto us = c.rfind("_a");
        const bool wellFormed = us != std::string::npos && us + 3 == c.size() &&
                                (c.back() == 'x' || c.back() == 'y' || c.back() == 'z');
        if (!wellFormed)
            throw InputError(field + ": channel " + quoteForMessage(c) +
                             " is not of the form <SENSOR>_ax, <SENSOR>_ay or <SENSOR>_az");
        if (!sensorSet.count(c.substr(0, us)))
            throw InputError(field + ": channel " + quoteForMessage(c) + " belongs to sensor " +
                             quoteForMessage(c.substr(0, us)) + ", which is not listed in \"sensors\"");
        if (!seen.insert(c).second)
            throw InputError(field + ": channel " + quoteForMessage(c) + " is listed twice");
    }
    for (const auto& s : sensors)
        for (const char* axis : {"_ax", "_az"})
            if (!seen.count(s + axis))
                throw InputError(root.where("channels") + ": sensor " + quoteForMessage(s) + " has no " +
                                 quoteForMessage(s + axis) + " channel (x and z are required)");
    return channels;
}

/// round(record_length_s x sample_rate_hz) samples of the time column and the channels (the
/// declared ones, else the x and z every sensor must have) must fit kRecordMemoryBudget_bytes.
/// Computed in doubles: the product may be far beyond any integer type.
void checkRecordMemory(const JsonObject& root, const TestDefinition& test) {
    const double channels =
        static_cast<double>(test.channels.empty() ? 2 * test.sensors.size() : test.channels.size());
    const double samples = std::round(test.record_length_s * test.sample_rate_hz);
    const double bytes = samples * (channels + 1) * sizeof(double);
    if (bytes <= kRecordMemoryBudget_bytes) return;
    std::ostringstream msg;
    msg << root.where("record_length_s") << ": value " << test.record_length_s << " s x sample_rate_hz "
        << test.sample_rate_hz << " Hz = " << samples << " samples x " << channels + 1 << " columns (time_s and "
        << channels << " channels) x " << sizeof(double) << " bytes needs " << bytes
        << " bytes per record, more than the budget of " << static_cast<long long>(kRecordMemoryBudget_bytes)
        << " bytes (1 GiB); expected record_length_s x sample_rate_hz at most "
        << static_cast<long long>(kRecordMemoryBudget_bytes / ((channels + 1) * sizeof(double))) << " samples";
    throw InputError(msg.str());
}

std::string testFile(const std::string& folder) {
    return (std::filesystem::path(folder) / "test.json").string();
}

/// The sensors as a message quotes a JSON list: ["FL", "FR"].
std::string joined(const std::vector<std::string>& names) {
    std::vector<std::string> quoted;
    for (const auto& n : names) quoted.push_back(quoteForMessage(n));
    return "[" + joinForMessage(quoted) + "]";
}

bool isListed(const std::vector<std::string>& sensors, const std::string& name) {
    return std::find(sensors.begin(), sensors.end(), name) != sensors.end();
}

/// One axle's hub sensors: the field's list, each listed in "sensors", one or two, none
/// twice; without the field, those of the conventional names (FL, FR or RL, RR) that
/// "sensors" lists, possibly none (a test without hub sensors on that axle).
std::vector<std::string> readHubSensors(const JsonObject& root, const std::string& field,
                                        const std::vector<std::string>& conventional,
                                        const std::vector<std::string>& sensors) {
    auto listed = [&](const std::string& s) { return isListed(sensors, s); };
    if (!root.has(field)) {
        std::vector<std::string> found;
        for (const auto& c : conventional)
            if (listed(c)) found.push_back(c);
        return found;
    }
    const std::vector<std::string> list = root.getStringArray(field);
    if (list.empty() || list.size() > 2)
        throw InputError(root.where(field) + ": " + std::to_string(list.size()) +
                         " sensors given (expected one or two hub sensors of the axle, left before right)");
    for (std::size_t i = 0; i < list.size(); ++i) {
        if (!listed(list[i]))
            throw InputError(root.where(field) + "[" + std::to_string(i) + "]: sensor " + quoteForMessage(list[i]) +
                             " is not listed in \"sensors\" " + joined(sensors));
        if (i > 0 && list[i] == list[0])
            throw InputError(root.where(field) + ": sensor " + quoteForMessage(list[i]) + " is listed twice");
    }
    return list;
}

/// reference_channel, front_sensors, rear_sensors, chassis_sensor and cabin_sensor: what the features,
/// the body-line identification, the record objective and the diagnosis read by role.
void readChannelRoles(const JsonObject& root, TestDefinition& test) {
    const std::vector<std::string>& sensors = test.sensors;
    auto listed = [&](const std::string& s) { return isListed(sensors, s); };
    test.front_sensors = readHubSensors(root, "front_sensors", {"FL", "FR"}, sensors);
    test.rear_sensors = readHubSensors(root, "rear_sensors", {"RL", "RR"}, sensors);
    for (const auto& f : test.front_sensors)
        if (isListed(test.rear_sensors, f))
            throw InputError(root.where("rear_sensors") + ": sensor " + quoteForMessage(f) + " is also a front sensor");
    const bool given = root.has("reference_channel");
    test.reference_channel = given ? root.getString("reference_channel") : std::string("FL_az");
    const std::string& ref = test.reference_channel;
    const std::size_t us = ref.rfind('_');
    const bool known = us != std::string::npos && listed(ref.substr(0, us)) &&
                       (ref.substr(us) == "_az" || ref.substr(us) == "_ax");
    if (!known)
        throw InputError(root.where("reference_channel") + (given ? ": value " : ": not given, and the default ") +
                         quoteForMessage(ref) + " is not the _ax or _az channel of a sensor listed in \"sensors\" " +
                         joined(sensors));
    // A body sensor's role: the field's sensor, else the conventional name when it is listed.
    auto bodySensor = [&](const std::string& field, const std::string& conventional) {
        if (!root.has(field)) return listed(conventional) ? conventional : std::string();
        const std::string name = root.getString(field);
        if (!listed(name))
            throw InputError(root.where(field) + ": sensor " + quoteForMessage(name) + " is not listed in \"sensors\" " +
                             joined(sensors));
        return name;
    };
    test.chassis_sensor = bodySensor("chassis_sensor", "CH");
    test.cabin_sensor = bodySensor("cabin_sensor", "SE");
}

TestDefinition parseTestDefinition(const nlohmann::json& json, const std::string& folder) {
    const std::string file = testFile(folder);
    const JsonObject root(json, file, "");

    TestDefinition test;
    test.folder = folder;
    test.name = root.getString("name", folderName(folder));

    test.sample_rate_hz = root.getPositive("sample_rate_hz");
    test.lowpass_hz = root.getPositive("lowpass_hz");
    if (!(test.lowpass_hz < 0.5 * test.sample_rate_hz)) {
        std::ostringstream msg;
        msg << root.where("lowpass_hz") << ": value " << test.lowpass_hz
            << " Hz must be below the Nyquist frequency " << 0.5 * test.sample_rate_hz
            << " Hz (half of sample_rate_hz " << test.sample_rate_hz << ")";
        throw InputError(msg.str());
    }
    test.kind = getNamedChoice(root, "kind", {TestKind::Bump, TestKind::Braking, TestKind::LiftCycle}, TestKind::Bump);
    if (test.kind == TestKind::LiftCycle) {
        if (root.has("speed_kmh"))
            throw InputError(root.where("speed_kmh") + ": a lift cycle is run standing (this field belongs to kinds \"bump\" and \"braking\")");
    } else {
        test.speed_kmh = root.getPositive("speed_kmh");
    }
    if (test.kind == TestKind::Bump) test.obstacle = readObstacle(root);
    test.record_length_s = root.getPositive("record_length_s");
    if (std::round(test.record_length_s * test.sample_rate_hz) < 2) {  // in doubles: no overflow
        std::ostringstream msg;
        msg << root.where("record_length_s") << ": value " << test.record_length_s
            << " s holds fewer than two samples at " << test.sample_rate_hz << " Hz";
        throw InputError(msg.str());
    }
    switch (test.kind) {
    case TestKind::Bump:
        test.front_impact_time_s = root.getNumber("front_impact_time_s");
        checkWithinRecord(root, "front_impact_time_s", test.front_impact_time_s, test.record_length_s);
        if (root.has("braking"))
            throw InputError(root.where("braking") + ": a bump test has no braking manoeuvre (give \"kind\": \"braking\")");
        break;
    case TestKind::Braking:
        test.braking = readBraking(root, test.record_length_s);
        for (const char* bumpOnly : {"obstacle", "front_impact_time_s"})
            if (root.has(bumpOnly))
                throw InputError(root.where(bumpOnly) + ": a braking test crosses no obstacle (this field belongs to kind \"bump\")");
        break;
    case TestKind::LiftCycle:
        test.lift = readLift(root, test.record_length_s, true);
        for (const char* other : {"obstacle", "front_impact_time_s", "braking"})
            if (root.has(other))
                throw InputError(root.where(other) + ": a lift cycle stands on flat ground (this field belongs to kind \"" +
                                 std::string(std::string(other) == "braking" ? "braking" : "bump") + "\")");
        break;
    }
    if (test.kind != TestKind::LiftCycle && root.has("lift")) test.lift = readLift(root, test.record_length_s, false);
    if (root.has("payload")) test.payload = readPayload(root);
    test.sensors = readSensors(root);

    if (root.has("runs")) test.runs = root.getInteger("runs", 1, 100000);
    if (root.has("channels")) test.channels = readChannels(root, test.sensors);
    readChannelRoles(root, test);
    checkRecordMemory(root, test);
    if (root.has("units")) {
        const std::string units = root.getString("units");
        if (units != "m/s^2")
            throw InputError(root.where("units") + ": value " + quoteForMessage(units) +
                             " is not supported (only \"m/s^2\" is accepted)");
    }
    // Descriptive fields (description, sensor_locations, lowpass_type, ...) are ignored on
    // purpose: the data format allows them, so unknown keys are not rejected here.
    return test;
}

}  // namespace

TestDefinition readTestDefinition(const std::string& folder) {
    return parseTestDefinition(readJsonFile(testFile(folder)), folder);
}

TestDefinition readTestDefinitionText(const std::string& text, const std::string& folder) {
    return parseTestDefinition(parseJsonText(text, testFile(folder)), folder);
}

}  // namespace forkbench
