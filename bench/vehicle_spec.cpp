// The vehicle file's entry reader: its sections (inline or subsystem files), the wheel
// stations, sensors, drive, excitation, solver and extensions; the whole spec's validation
// and its look-ups. The bodies and joints are read in vehicle_spec_bodies.cpp, the force
// laws in vehicle_spec_force_laws.cpp.
#include "bench/vehicle_spec.h"

#include "bench/extensions/model_extension.h"
#include "bench/mass_balance.h"
#include "bench/vehicle_file.h"
#include "bench/mast_spec.h"
#include "bench/vehicle_spec_readers.h"
#include "common/errors.h"
#include "common/message_text.h"
#include "common/json_input.h"
#include "common/named_choice.h"
#include "common/number_format.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <stdexcept>

namespace forkbench {

std::string toString(DriveControl control) {
    switch (control) {
    case DriveControl::SpeedController: return "speed_controller";
    case DriveControl::PrescribedSpin: return "prescribed_spin";
    }
    throw std::logic_error("DriveControl out of range");
}

std::string toString(DriveStart start) {
    switch (start) {
    case DriveStart::Rest: return "rest";
    case DriveStart::Rolling: return "rolling";
    }
    throw std::logic_error("DriveStart out of range");
}

std::string toString(Excitation excitation) {
    switch (excitation) {
    case Excitation::Contact: return "contact";
    case Excitation::Imposed: return "imposed";
    }
    throw std::logic_error("Excitation out of range");
}

Excitation parseExcitation(const std::string& name) {
    const auto excitation = findNamed(name, {Excitation::Contact, Excitation::Imposed});
    if (!excitation) throw InputError("unknown excitation " + quoteForMessage(name));
    return *excitation;
}

namespace {

/// How far from unit length and from a right angle a sensor's axes may be (rounded input).
constexpr double kSensorAxisTolerance = 1e-6;

/// A sensor axis: a unit vector (within kSensorAxisTolerance), `fallback` when absent.
Vec3d readSensorAxis(const JsonObject& o, const std::string& key, const Vec3d& fallback) {
    if (!o.has(key)) return fallback;
    const Vec3d a = o.getVec3(key);
    const double norm = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    if (!(std::abs(norm - 1.0) <= kSensorAxisTolerance))
        throw InputError(o.where(key) + ": length " + formatNumber(norm) +
                         " (expected a unit vector in vehicle axes, length 1 within " +
                         formatNumber(kSensorAxisTolerance) + ")");
    return a;
}

WheelStationSpec readStation(const JsonObject& o) {
    WheelStationSpec s;
    s.name = o.getString("name");
    s.axle = o.getString("axle");
    s.hub_body = o.getString("hub_body");
    s.wheel_body = o.getString("wheel_body");
    s.spin_joint = o.getString("spin_joint");
    s.bushing = o.getString("bushing");
    s.driven = o.getBool("driven", false);
    for (const JsonObject& t : o.getObjectArray("tyres")) {
        TyreSpec tyre;
        tyre.name = t.getString("name");
        tyre.lateral_offset_m = t.getNumber("lateral_offset_m", -2.0, 2.0);
        tyre.radius_m = t.getNumber("radius_m", 0.05, 2.0);
        tyre.width_m = t.getNumber("width_m", 0.02, 1.0);
        t.allow("source");
        t.rejectUnknownKeys();
        s.tyres.push_back(tyre);
    }
    if (s.tyres.empty()) throw InputError(o.where("tyres") + ": a wheel station needs at least one tyre");
    o.rejectUnknownKeys();
    return s;
}

/// A section given as a string is a subsystem file beside the entry file (vehicle_file.h).
struct Section {
    nlohmann::json value;
    std::string file;
};

Section loadSection(const JsonObject& root, const std::string& key, const std::string& entryFile) {
    const nlohmann::json& v = root.raw().at(key);
    root.allow(key);
    if (!v.is_string()) return {v, entryFile};
    const std::filesystem::path sub = subsystemFilePath(entryFile, v.get<std::string>());
    return {readJsonFile(sub.string()), sub.string()};
}

template <class T, class Reader>
std::vector<T> readArraySection(const JsonObject& root, const std::string& key, const std::string& entry,
                                Reader read) {
    if (!root.has(key)) throw InputError(root.where(key) + ": required field is missing");
    const Section s = loadSection(root, key, entry);
    if (!s.value.is_array()) throw InputError(s.file + ": " + key + ": expected an array of objects");
    std::vector<T> out;
    for (std::size_t i = 0; i < s.value.size(); ++i)
        out.push_back(read(JsonObject(s.value[i], s.file, key + "[" + std::to_string(i) + "]")));
    return out;
}

VehicleSpec parseVehicleSpec(const nlohmann::json& doc, const std::string& path) {
    const JsonObject root(doc, path, "");
    VehicleSpec spec;
    spec.file = path;
    spec.name = root.getString("name");
    root.allow("description");
    root.allow("source");
    // The vehicle's own calibration unknowns (what is estimated, not weighed, with bounds
    // from its layout): read by the calibration spec (calibration_spec.h), not the model.
    root.allow("calibration_unknowns");
    // What the calibration that wrote this file fitted and fixed (calibration_result.h):
    // read by the diagnosis (diagnosis_base_parameters.h), not the model.
    root.allow("calibration");
    spec.gravity_mps2 = root.getNumber("gravity_mps2", 9.81, 0.0, 100.0);
    spec.bodies = readArraySection<BodySpec>(root, "bodies", path, readBody);
    if (const auto balance = root.findObject("mass_balance")) spec.mass_balance = readMassBalance(*balance);
    spec.joints = readArraySection<JointSpec>(root, "joints", path, readJoint);
    spec.bushings = readArraySection<BushingSpec>(root, "bushings", path, readBushing);
    spec.stations = readArraySection<WheelStationSpec>(root, "wheel_stations", path, readStation);
    spec.sensors = readArraySection<SensorSpec>(root, "sensors", path, [](const JsonObject& o) {
        SensorSpec s;
        s.name = o.getString("name");
        s.body = o.getString("body");
        s.location_m = o.getVec3("location_m");
        s.x_axis = readSensorAxis(o, "x_axis", s.x_axis);
        s.z_axis = readSensorAxis(o, "z_axis", s.z_axis);
        const double dot = s.x_axis[0] * s.z_axis[0] + s.x_axis[1] * s.z_axis[1] + s.x_axis[2] * s.z_axis[2];
        if (std::abs(dot) > kSensorAxisTolerance)
            throw InputError(o.where("z_axis") + ": the sensor's x_axis and z_axis are not at right angles (cosine " +
                             formatNumber(dot) + ", expected within " + formatNumber(kSensorAxisTolerance) + " of 0)");
        o.allow("description");
        o.rejectUnknownKeys();
        return s;
    });
    {
        if (!root.has("tyre_contacts")) throw InputError(root.where("tyre_contacts") + ": required field is missing");
        const Section s = loadSection(root, "tyre_contacts", path);
        const JsonObject contacts(s.value, s.file, "tyre_contacts");
        for (auto it = s.value.begin(); it != s.value.end(); ++it) {
            const JsonObject axle = contacts.getObject(it.key());
            AxleContactSpec a;
            a.ground = readContactLaw(axle.getObject("ground"));
            a.obstacle = readContactLaw(axle.getObject("obstacle"));
            axle.rejectUnknownKeys();
            spec.contacts[it.key()] = a;
        }
    }
    if (const auto drive = root.findObject("drive")) {
        spec.drive.ramp_s = drive->getNumber("ramp_s", 0.05, 60.0);
        spec.drive.settle_s = drive->getNumber("settle_s", 0.0, 60.0);
        spec.drive.start =
            getNamedChoice(*drive, "start", {DriveStart::Rolling, DriveStart::Rest}, DriveStart::Rolling);
        spec.drive.control = getNamedChoice(*drive, "control",
                                            {DriveControl::SpeedController, DriveControl::PrescribedSpin},
                                            DriveControl::SpeedController);
        spec.drive.speed_bandwidth_hz = drive->getNumber("speed_bandwidth_hz", 1.0, 0.01, 100.0);
        // Up to 1e8 N m/rad: 6.7e8 N/m at the contact line of a 0.39 m wheel, far above any
        // tyre's fore-aft stiffness. A prescribed spin has no angle error to act on.
        spec.drive.torsional_stiffness_N_m_per_rad =
            drive->getNumber("torsional_stiffness_N_m_per_rad", 0.0, 0.0, 1e8);
        if (spec.drive.torsional_stiffness_N_m_per_rad > 0 && spec.drive.control != DriveControl::SpeedController)
            throw InputError(drive->where("torsional_stiffness_N_m_per_rad") +
                             ": needs control \"speed_controller\" (a prescribed spin has no angle to hold)");
        drive->rejectUnknownKeys();
    }
    if (const auto mast = root.findObject("mast")) readMastSpec(*mast, spec);
    if (const auto brakes = root.findObject("brakes")) {
        spec.brakes.axle = brakes->getString("axle");
        bool onAStation = false;
        for (const auto& st : spec.stations) onAStation = onAStation || st.axle == spec.brakes.axle;
        if (!onAStation)
            throw InputError(brakes->where("axle") + ": no wheel station is on axle " + quoteForMessage(spec.brakes.axle));
        spec.brakes.max_torque_N_m = brakes->getNumber("max_torque_N_m", 1.0, 1e7);
        spec.brakes.lock_speed_rad_s = brakes->getNumber("lock_speed_rad_s", 0.2, 1e-3, 10.0);
        brakes->allow("source");
        brakes->rejectUnknownKeys();
    }
    spec.excitation =
        getNamedChoice(root, "excitation", {Excitation::Contact, Excitation::Imposed}, Excitation::Contact);
    spec.obstacle_edge_radius_m = root.getNumber("obstacle_edge_radius_m", 0.0, 0.0, 0.1);
    std::vector<ExtensionSetting> extensions;
    for (const JsonObject& e : root.getObjectArray("extensions", false)) {
        ExtensionSetting setting;
        setting.id = e.getString("id");
        for (auto it = e.raw().begin(); it != e.raw().end(); ++it)
            if (it.key() != "id") setting.values[it.key()] = e.getNumber(it.key());
        extensions.push_back(setting);
    }
    if (const auto solver = root.findObject("solver")) {
        spec.solver.integrator = solver->getChoice("integrator", {"cpodes", "rkmerson", "rk3"}, "cpodes");
        spec.solver.accuracy = solver->getNumber("accuracy", 1e-3, 1e-9, 0.1);
        spec.solver.max_step_s = solver->getNumber("max_step_s", 2e-3, 1e-6, 0.05);
        solver->rejectUnknownKeys();
    }
    root.rejectUnknownKeys();
    validateVehicleSpec(spec);
    // The balance needs the wheel centres (joints, stations); extensions see the solved masses.
    updateMassProperties(spec);
    applyExtensions(spec, extensions, path + ": extensions");
    return spec;
}

}  // namespace

VehicleSpec readVehicleSpec(const std::string& path) { return parseVehicleSpec(readJsonFile(path), path); }

VehicleSpec readVehicleSpecText(const std::string& text, const std::string& path) {
    return parseVehicleSpec(parseJsonText(text, path), path);
}

void validateVehicleSpec(const VehicleSpec& spec) {
    const std::string& f = spec.file;
    std::set<std::string> bodies{"ground"};
    for (const auto& b : spec.bodies)
        if (!bodies.insert(b.name).second) throw InputError(f + ": bodies: duplicate body name " + quoteForMessage(b.name));
    std::set<std::string> children, jointNames;
    for (const auto& j : spec.joints) {
        if (!jointNames.insert(j.name).second) throw InputError(f + ": joints: duplicate joint name " + quoteForMessage(j.name));
        if (!bodies.count(j.parent)) throw InputError(f + ": joints " + quoteForMessage(j.name) + ".parent: unknown body " + quoteForMessage(j.parent));
        if (!bodies.count(j.child) || j.child == "ground")
            throw InputError(f + ": joints " + quoteForMessage(j.name) + ".child: unknown body " + quoteForMessage(j.child));
        if (!children.insert(j.child).second)
            throw InputError(f + ": joints " + quoteForMessage(j.name) + ".child: body " + quoteForMessage(j.child) + " already has a joint to its parent");
    }
    for (const auto& b : spec.bodies)
        if (!children.count(b.name)) throw InputError(f + ": bodies " + quoteForMessage(b.name) + ": no joint connects it to its parent");
    // Every body must reach ground through its parents (a tree, no loops).
    for (const auto& b : spec.bodies) {
        std::string at = b.name;
        for (std::size_t steps = 0; at != "ground"; ++steps) {
            if (steps > spec.joints.size())
                throw InputError(f + ": joints: body " + quoteForMessage(b.name) + " is in a loop that does not reach ground");
            for (const auto& j : spec.joints)
                if (j.child == at) { at = j.parent; break; }
        }
    }
    std::set<std::string> bushings;
    for (const auto& b : spec.bushings) {
        if (!bushings.insert(b.name).second) throw InputError(f + ": bushings: duplicate name " + quoteForMessage(b.name));
        if (!bodies.count(b.parent) || !bodies.count(b.child) || b.parent == b.child)
            throw InputError(f + ": bushings " + quoteForMessage(b.name) + ": parent and child must be two different known bodies");
    }
    if (spec.stations.empty()) throw InputError(f + ": wheel_stations: at least one station is required");
    std::set<std::string> stations;
    for (const auto& s : spec.stations) {
        if (!stations.insert(s.name).second) throw InputError(f + ": wheel_stations: duplicate name " + quoteForMessage(s.name));
        const std::string w = f + ": wheel_stations " + quoteForMessage(s.name);
        if (!bodies.count(s.hub_body)) throw InputError(w + ".hub_body: unknown body " + quoteForMessage(s.hub_body));
        if (!bodies.count(s.wheel_body)) throw InputError(w + ".wheel_body: unknown body " + quoteForMessage(s.wheel_body));
        if (!bushings.count(s.bushing)) throw InputError(w + ".bushing: unknown bushing " + quoteForMessage(s.bushing));
        if (!spec.contacts.count(s.axle)) throw InputError(w + ".axle: no tyre_contacts entry " + quoteForMessage(s.axle));
        const JointSpec* spin = nullptr;
        for (const auto& j : spec.joints)
            if (j.name == s.spin_joint) spin = &j;
        if (!spin || spin->type != JointType::Pin || spin->parent != s.hub_body || spin->child != s.wheel_body)
            throw InputError(w + ".spin_joint: " + quoteForMessage(s.spin_joint) + " must be a pin from hub_body to wheel_body");
        if (std::abs(spin->axis[1]) < 0.999)
            throw InputError(w + ".spin_joint: the wheel spin axis must be the vehicle y axis");
    }
    std::set<std::string> sensors;
    for (const auto& s : spec.sensors) {
        if (!sensors.insert(s.name).second) throw InputError(f + ": sensors: duplicate name " + quoteForMessage(s.name));
        if (!bodies.count(s.body) || s.body == "ground")
            throw InputError(f + ": sensors " + quoteForMessage(s.name) + ".body: unknown body " + quoteForMessage(s.body));
    }
    bool front = false, rear = false;
    for (const auto& s : spec.stations) {
        front |= s.axle == "front";
        rear |= s.axle == "rear";
    }
    if (!front || !rear) throw InputError(f + ": wheel_stations: need stations on axle \"front\" and axle \"rear\"");
}

const BodySpec& VehicleSpec::body(const std::string& n) const {
    for (const auto& b : bodies)
        if (b.name == n) return b;
    throw InputError(file + ": no body named " + quoteForMessage(n));
}
BodySpec& VehicleSpec::updBody(const std::string& n) { return const_cast<BodySpec&>(body(n)); }

const BushingSpec& VehicleSpec::bushing(const std::string& n) const {
    for (const auto& b : bushings)
        if (b.name == n) return b;
    throw InputError(file + ": no bushing named " + quoteForMessage(n));
}
BushingSpec& VehicleSpec::updBushing(const std::string& n) { return const_cast<BushingSpec&>(bushing(n)); }

const JointSpec& VehicleSpec::joint(const std::string& n) const {
    for (const auto& j : joints)
        if (j.name == n) return j;
    throw InputError(file + ": no joint named " + quoteForMessage(n));
}

double VehicleSpec::estimateStaticTyreLoad_N(const WheelStationSpec& station) const {
    double m = 0, mx = 0;
    for (const auto& b : bodies) {
        m += b.mass.mass_kg;
        mx += b.mass.mass_kg * b.mass.com_m[0];
    }
    double xf = 0, xr = 0;
    int nf = 0, nr = 0, tyresOnAxle = 0;
    for (const auto& s : stations) {
        const double x = wheelCentre_m(s)[0];
        if (s.axle == "front") { xf += x; ++nf; }
        else { xr += x; ++nr; }
        if (s.axle == station.axle) tyresOnAxle += static_cast<int>(s.tyres.size());
    }
    xf /= std::max(nf, 1);
    xr /= std::max(nr, 1);
    const double xCom = mx / m;
    const double frontShare = (xCom - xr) / (xf - xr);
    const double share = station.axle == "front" ? frontShare : 1.0 - frontShare;
    return m * gravity_mps2 * share / std::max(tyresOnAxle, 1);
}

double VehicleSpec::totalMass_kg() const {
    double m = 0;
    for (const auto& b : bodies) m += b.mass.mass_kg;
    return m;
}

Vec3d VehicleSpec::wheelCentre_m(const WheelStationSpec& station) const {
    return joint(station.spin_joint).location_m;
}

double VehicleSpec::wheelbase_m() const {
    double xf = 0, xr = 0;
    int nf = 0, nr = 0;
    for (const auto& s : stations) {
        const double x = wheelCentre_m(s)[0];
        if (s.axle == "front") { xf += x; ++nf; }
        if (s.axle == "rear") { xr += x; ++nr; }
    }
    return nf && nr ? xf / nf - xr / nr : 0.0;
}

}  // namespace forkbench
