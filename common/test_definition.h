#pragma once
/// What was tested and how it was recorded: the `test.json` of a measured dataset folder
/// (docs/data-format.md). `simulate` reads only this; the features read it too.
#include <array>
#include <string>
#include <vector>

namespace forkbench {

/// How an obstacle's section is given, by its name in test.json: the analytic trapezoid of
/// the test rig ("trapezoid"), a measured section ("profile": points from the leading
/// bottom edge up and back to the ground) or the section of a CAD mesh of the obstacle
/// ("mesh": cut at mid-width, bench/obstacle_section.h).
enum class ObstacleShape { Trapezoid, Profile, Mesh };
std::string toString(ObstacleShape shape);

/// The obstacle crossed at right angles.
struct ObstacleDefinition {
    ObstacleShape shape = ObstacleShape::Trapezoid;
    double height_m = 0;       ///< profile: the section's highest point; mesh: declared, checked
    double top_width_m = 0;    ///< trapezoid: flat top
    double ramp_width_m = 0;   ///< trapezoid: horizontal length of each sloped side
    std::vector<double> section_x_m, section_z_m;  ///< profile: x from the leading edge, z up
    std::string mesh_file;     ///< mesh: path (resolved against the test folder)
    std::string mesh_unit = "m";
    /// Distance from the front-axle centre at record time 0 to the leading bottom edge.
    double x_position_m = 0;
};

/// What a test does, by its name in test.json's "kind": "bump" (default: the study's
/// obstacle crossing at constant speed) or "braking" (straight-line braking from the test
/// speed on flat ground) or "lift_cycle" (the truck standing on flat ground, the mast's lift
/// driven by a valve command: lifting, lowering, an end stop).
enum class TestKind { Bump, Braking, LiftCycle };
std::string toString(TestKind kind);

/// The braking manoeuvre of a "braking" test: at record time `start_s` the driver leaves
/// the accelerator (the drive's torque ends) and the service brakes rise to `demand` of
/// the vehicle's brake torque (its "brakes" section) along a smooth step over `rise_time_s`.
struct BrakingDefinition {
    double start_s = 0;
    double demand = 1.0;         ///< fraction of the brakes' full torque, (0, 1]
    double rise_time_s = 0.2;
};

/// The lift of a "lift_cycle" test ("lift" in test.json): the carriage's lift above its design
/// (lowered) position at the start, held there by the closed valve, and the lift valve's
/// command in record time, linear between its points (+1 full lift, -1 full lowering, 0
/// closed). A bump or braking test that gives a "lift" block runs the vehicle's lift too, its
/// valve closed, the carriage at start_height_m.
struct LiftDefinition {
    bool given = false;         ///< test.json has a "lift" block
    double start_height_m = 0;
    std::vector<double> valve_time_s, valve_command;
};

/// A load on the forks, rigidly carried (the mast is welded unless the vehicle says
/// otherwise): its mass, its centre of mass in the vehicle frame at rest, and its inertia
/// about that centre along the vehicle's axes.
struct PayloadDefinition {
    double mass_kg = 0;                              ///< 0: no payload
    std::array<double, 3> com_m{0, 0, 0};
    std::array<double, 3> inertia_kgm2{0, 0, 0};    ///< Ixx, Iyy, Izz
    std::string body = "forks";                      ///< the vehicle body carrying it
};

/// The most memory one record may take: the time column and every channel, one double per
/// sample. The average and every run are each one record in memory, and a simulation holds
/// its own; a test.json asking for more is refused before anything is read or simulated.
inline constexpr double kRecordMemoryBudget_bytes = 1024.0 * 1024.0 * 1024.0;  // 1 GiB

struct TestDefinition {
    std::string name;             ///< optional; the folder name when absent
    std::string folder;           ///< the dataset folder this was read from
    TestKind kind = TestKind::Bump;
    double sample_rate_hz = 0;
    double lowpass_hz = 0;
    double speed_kmh = 0;
    ObstacleDefinition obstacle;        ///< bump tests only
    double front_impact_time_s = 0;     ///< bump tests only
    BrakingDefinition braking;          ///< braking tests only
    LiftDefinition lift;                ///< lift cycles; start height for any kind
    PayloadDefinition payload;          ///< any kind; mass 0 without "payload"
    double record_length_s = 0;
    std::vector<std::string> sensors;   ///< e.g. FL, FR, RL, RR, CH, SE
    int runs = -1;                      ///< -1 when test.json does not say
    std::vector<std::string> channels;  ///< empty when test.json does not say
    /// The channel the study's peaks pk1 and pk2 are read on ("reference_channel").
    std::string reference_channel = "FL_az";
    /// The hub sensors of each axle, left before right where there are two
    /// ("front_sensors", "rear_sensors"): the body lines are identified on their vertical
    /// channels, a flying axle is found on them, the knocks of an axle are looked for there.
    /// Empty when test.json names none and lists none of the conventional names (a test
    /// without hub sensors on that axle): what needs them then says so.
    std::vector<std::string> front_sensors{"FL", "FR"}, rear_sensors{"RL", "RR"};
    /// The chassis sensor ("chassis_sensor": the record objective's body channel, the knocks
    /// of the bodies it carries) and the cabin sensor ("cabin_sensor": the cabin mounts'
    /// channels); empty: none.
    std::string chassis_sensor = "CH", cabin_sensor = "SE";

    double speed_mps() const { return speed_kmh / 3.6; }
    /// The front hub sensors, then the rear ones.
    std::vector<std::string> hubSensors() const;
    /// "<sensor>_az" of each sensor, in order.
    static std::vector<std::string> verticalChannels(const std::vector<std::string>& sensors);
    /// A hub sensor's vertical channel: the channels whose -1 g plateaus mark a flying axle.
    bool isHubVertical(const std::string& channel) const;
    /// The vertical channel of the first rear hub sensor (the record objective's rear channel).
    /// @throws InputError naming test.json's rear_sensors when the test has no rear hub sensor.
    std::string rearReferenceChannel() const;
    /// round(record_length_s * sample_rate_hz)
    std::size_t sampleCount() const;
};

/// @throws InputError naming `<folder>/test.json`'s kind when the test is not of `kind`:
/// `what` (e.g. "the calibration") is defined on that kind of test only.
void requireTestKind(const TestDefinition& test, TestKind kind, const std::string& what);
inline void requireBumpTest(const TestDefinition& test, const std::string& what) {
    requireTestKind(test, TestKind::Bump, what);
}

/// A section from the leading bottom edge over the obstacle and back to the ground: at
/// least three points, x starting at 0 and never decreasing, z >= 0, starting and ending on
/// the ground, rising above it. @throws InputError quoting `where`, the point and its value.
void checkObstacleSection(const std::vector<double>& x_m, const std::vector<double>& z_m, const std::string& where);

/// A channel of a calibration spec or another input by name ("RL_az") or by its role in
/// the test: "{reference}" (reference_channel), "{rear}" (the first rear hub sensor's
/// vertical channel), "{chassis}" (the chassis sensor's). @throws InputError quoting
/// `where` for an unknown role or a role the test does not fill.
std::string resolveChannelRole(const std::string& channel, const TestDefinition& test, const std::string& where);
std::vector<std::string> resolveChannelRoles(const std::vector<std::string>& channels, const TestDefinition& test,
                                             const std::string& where);

/// Reads and validates `<folder>/test.json`. Required fields and ranges as in the data
/// format; descriptive extra fields are ignored. @throws InputError naming file and field.
TestDefinition readTestDefinition(const std::string& folder);

/// The same from the JSON text of `<folder>/test.json` (the file messages name).
TestDefinition readTestDefinitionText(const std::string& text, const std::string& folder);

}  // namespace forkbench
