#include "bench/vehicle_spec.h"

#include "common/errors.h"
#include "bench/extensions/model_extension.h"
#include "common/json_input.h"
#include "common/named_choice.h"
#include "bench/mesh_mass_properties.h"
#include "bench/tmeasy_vertical.h"
#include "bench/vehicle_file.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <stdexcept>

namespace forkbench {

std::string toString(JointType type) {
    switch (type) {
    case JointType::Free: return "free";
    case JointType::Weld: return "weld";
    case JointType::Pin: return "pin";
    case JointType::Translation: return "translation";
    }
    throw std::logic_error("JointType out of range");
}

JointType parseJointType(const std::string& name) {
    const auto type = findNamed(name, {JointType::Free, JointType::Weld, JointType::Pin, JointType::Translation});
    if (!type) throw InputError("unknown joint type \"" + name + "\"");
    return *type;
}

std::string toString(BushingLawType law) {
    switch (law) {
    case BushingLawType::Linear: return "linear";
    case BushingLawType::DeadBand: return "dead_band";
    case BushingLawType::Progressive: return "progressive";
    case BushingLawType::Support: return "support";
    }
    throw std::logic_error("BushingLawType out of range");
}

BushingLawType parseBushingLawType(const std::string& name) {
    const auto law = findNamed(name, {BushingLawType::Linear, BushingLawType::DeadBand, BushingLawType::Progressive,
                                      BushingLawType::Support});
    if (!law) throw InputError("unknown bushing law \"" + name + "\"");
    return *law;
}

std::string toString(NormalLaw law) {
    switch (law) {
    case NormalLaw::Impact: return "impact";
    case NormalLaw::Tmeasy: return "tmeasy";
    }
    throw std::logic_error("NormalLaw out of range");
}

NormalLaw parseNormalLaw(const std::string& name) {
    const auto law = findNamed(name, {NormalLaw::Impact, NormalLaw::Tmeasy});
    if (!law) throw InputError("unknown normal law \"" + name + "\"");
    return *law;
}

std::string toString(FrictionLaw law) {
    switch (law) {
    case FrictionLaw::Coulomb: return "coulomb";
    case FrictionLaw::Lugre: return "lugre";
    }
    throw std::logic_error("FrictionLaw out of range");
}

FrictionLaw parseFrictionLaw(const std::string& name) {
    const auto law = findNamed(name, {FrictionLaw::Coulomb, FrictionLaw::Lugre});
    if (!law) throw InputError("unknown friction law \"" + name + "\"");
    return *law;
}

std::string toString(DriveControl control) {
    switch (control) {
    case DriveControl::SpeedController: return "speed_controller";
    case DriveControl::PrescribedSpin: return "prescribed_spin";
    }
    throw std::logic_error("DriveControl out of range");
}

DriveControl parseDriveControl(const std::string& name) {
    const auto control = findNamed(name, {DriveControl::SpeedController, DriveControl::PrescribedSpin});
    if (!control) throw InputError("unknown drive control \"" + name + "\"");
    return *control;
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
    if (!excitation) throw InputError("unknown excitation \"" + name + "\"");
    return *excitation;
}

namespace {

const double kBig = 1e12;

Vec3d readDirection(const JsonObject& o, const std::string& key) {
    const Vec3d a = o.getVec3(key);
    const double n = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    if (!(n > 0)) throw InputError(o.where(key) + ": axis must not be the zero vector");
    return {a[0] / n, a[1] / n, a[2] / n};
}

Vec3d readNonNegativeVec3(const JsonObject& o, const std::string& key) {
    const Vec3d a = o.getVec3(key, {0, 0, 0});
    for (int i = 0; i < 3; ++i)
        if (a[i] < 0)
            throw InputError(o.where(key) + "[" + std::to_string(i) + "]: value " + std::to_string(a[i]) +
                             " must not be negative");
    return a;
}

/// A homogeneous solid bounded by a closed mesh: "mesh" (a file relative to the file that
/// names it), "mesh_unit" ("m" default, or "mm"), "mesh_position_m" (added to the mesh
/// coordinates, whose axes are the vehicle's), and "mass_kg" (scale to a weighed mass) or
/// "density_kg_per_m3".
SolidPart readMeshSolid(const JsonObject& o, const std::string& name) {
    SolidPart p;
    p.name = name;
    p.shape = PartShape::Mesh;
    const std::string file = o.getString("mesh");
    const std::filesystem::path path = std::filesystem::path(o.file()).parent_path() / file;
    p.mesh_file = path.string();
    double scale = 1.0;
    try {
        scale = getMeshUnitScale(o.getChoice("mesh_unit", {"m", "mm"}, "m"));
    } catch (const InputError& e) {
        throw InputError(o.where("mesh_unit") + ": " + e.what());
    }
    const Vec3d position = o.getVec3("mesh_position_m", {0, 0, 0});
    std::optional<double> mass, density;
    if (o.has("mass_kg")) mass = o.getPositive("mass_kg");
    if (o.has("density_kg_per_m3")) density = o.getPositive("density_kg_per_m3");
    if (mass.has_value() == density.has_value())
        throw InputError(o.where("mesh") + ": a mesh needs exactly one of mass_kg and density_kg_per_m3");
    const TriangleMesh mesh = readTriangleMesh(p.mesh_file, scale);
    const MeshMassProperties mp = calcMeshMassProperties(mesh, mass, density, o.where("mesh") + " \"" + file + "\"");
    p.mass_kg = mp.mass.mass_kg;
    for (int i = 0; i < 3; ++i) p.center_m[i] = mp.mass.com_m[i] + position[i];
    p.mesh_inertia_kgm2 = mp.mass.inertia_kgm2;
    return p;
}

SolidPart readSolidPart(const JsonObject& o) {
    if (o.has("shape") && o.raw().at("shape") == toString(PartShape::Mesh)) {
        o.getString("shape");
        o.allow("source");
        SolidPart p = readMeshSolid(o, o.getString("name", ""));
        o.rejectUnknownKeys();
        return p;
    }
    SolidPart p;
    p.name = o.getString("name", "");
    p.shape = getNamedChoice(o, "shape", {PartShape::Box, PartShape::Cylinder, PartShape::Tube, PartShape::Point});
    p.mass_kg = o.getPositive("mass_kg");
    p.center_m = o.getVec3("center_m");
    o.allow("source");
    switch (p.shape) {
    case PartShape::Box:
        p.size_m = o.getVec3("size_m");
        for (int i = 0; i < 3; ++i)
            if (!(p.size_m[i] > 0)) throw InputError(o.where("size_m") + ": box edges must be greater than zero");
        break;
    case PartShape::Cylinder:
    case PartShape::Tube:
        p.radius_m = o.getPositive("radius_m");
        p.length_m = o.getPositive("length_m");
        p.axis = static_cast<int>(std::string("xyz").find(o.getChoice("axis", {"x", "y", "z"})));
        if (p.shape == PartShape::Tube) p.inner_radius_m = o.getNumber("inner_radius_m", 0.0, p.radius_m * (1 - 1e-9));
        break;
    case PartShape::Point:
        break;
    case PartShape::Mesh:  // read above (readMeshSolid)
        break;
    }
    o.rejectUnknownKeys();
    return p;
}

Mat3d readInertia(const JsonObject& o, const std::string& key) {
    // [Ixx, Iyy, Izz] or [Ixx, Iyy, Izz, Ixy, Ixz, Iyz]
    const std::vector<double> v = o.getNumberArray(key);
    if (v.size() != 3 && v.size() != 6)
        throw InputError(o.where(key) + ": expected [Ixx, Iyy, Izz] or [Ixx, Iyy, Izz, Ixy, Ixz, Iyz] in kg m^2");
    Mat3d I{};
    I[0][0] = v[0];
    I[1][1] = v[1];
    I[2][2] = v[2];
    if (v.size() == 6) {
        I[0][1] = I[1][0] = v[3];
        I[0][2] = I[2][0] = v[4];
        I[1][2] = I[2][1] = v[5];
    }
    return I;
}

BodySpec readBody(const JsonObject& o) {
    BodySpec b;
    b.name = o.getString("name");
    o.allow("source");
    o.allow("description");
    std::vector<MassProperties> pieces;
    for (const JsonObject& p : o.getObjectArray("parts", false)) {
        b.parts.push_back(readSolidPart(p));
        pieces.push_back(calcSolidMassProperties(b.parts.back()));
    }
    const bool meshBody = o.has("mesh");
    const bool explicitMass = !meshBody && o.has("mass_kg");
    if (meshBody) {
        if (!pieces.empty())
            throw InputError(o.where("mesh") + ": give either \"parts\" or a body \"mesh\", not both");
        b.parts.push_back(readMeshSolid(o, b.name));
        b.mass = calcSolidMassProperties(b.parts.back());
    } else if (explicitMass) {
        if (!pieces.empty())
            throw InputError(o.where("mass_kg") + ": give either \"parts\" or mass_kg/com_m/inertia_kgm2, not both");
        b.mass.mass_kg = o.getPositive("mass_kg");
        b.mass.com_m = o.getVec3("com_m");
        b.mass.inertia_kgm2 = readInertia(o, "inertia_kgm2");
    } else if (!pieces.empty()) {
        b.mass = combineMassProperties(pieces);
    } else {
        throw InputError(o.where() + ": body \"" + b.name + "\" needs \"parts\" or mass_kg, com_m and inertia_kgm2");
    }
    const std::string why = checkInertiaPhysical(b.mass.inertia_kgm2);
    if (!why.empty()) throw InputError(o.where(explicitMass ? "inertia_kgm2" : "parts") + ": " + why);
    o.rejectUnknownKeys();
    return b;
}

JointSpec readJoint(const JsonObject& o) {
    JointSpec j;
    j.name = o.getString("name");
    j.type = getNamedChoice(o, "type", {JointType::Free, JointType::Weld, JointType::Pin, JointType::Translation});
    j.parent = o.getString("parent");
    j.child = o.getString("child");
    j.location_m = o.getVec3("location_m");
    if (j.type == JointType::Pin) j.axis = readDirection(o, "axis");
    j.load_name = o.getString("load_name", "");
    o.allow("source");
    o.allow("description");
    o.rejectUnknownKeys();
    return j;
}

BushingSpec readBushing(const JsonObject& o) {
    BushingSpec b;
    b.name = o.getString("name");
    b.parent = o.getString("parent");
    b.child = o.getString("child");
    b.location_m = o.getVec3("location_m");
    b.law.law = getNamedChoice(o, "law",
                               {BushingLawType::Linear, BushingLawType::DeadBand, BushingLawType::Progressive,
                                BushingLawType::Support},
                               BushingLawType::Linear);
    b.law.stiffness_translation_N_per_m = readNonNegativeVec3(o, "stiffness_translation_N_per_m");
    b.law.damping_translation_N_s_per_m = readNonNegativeVec3(o, "damping_translation_N_s_per_m");
    b.law.stiffness_rotation_N_m_per_rad = readNonNegativeVec3(o, "stiffness_rotation_N_m_per_rad");
    b.law.damping_rotation_N_m_s_per_rad = readNonNegativeVec3(o, "damping_rotation_N_m_s_per_rad");
    b.law.gap_translation_m = readNonNegativeVec3(o, "gap_translation_m");
    b.law.gap_rotation_rad = readNonNegativeVec3(o, "gap_rotation_rad");
    b.law.progressive_reference_m = o.getNumber("progressive_reference_m", 0.0, 0.0, 1.0);
    b.law.friction_mu = o.getNumber("friction_mu", 0.0, 0.0, 3.0);
    b.law.friction_velocity_mps = o.getNumber("friction_velocity_mps", 0.01, 1e-5, 1.0);
    b.law.support_preload_N = o.getNumber("support_preload_N", 0.0, 0.0, 1e7);
    if (b.law.law == BushingLawType::Progressive && !(b.law.progressive_reference_m > 0))
        throw InputError(o.where("progressive_reference_m") + ": a progressive bushing needs a reference deflection > 0");
    b.load_name = o.getString("load_name", "");
    b.child_frame_load_name = o.getString("child_frame_load_name", "");
    o.allow("source");
    o.rejectUnknownKeys();
    return b;
}

LugreFrictionSpec readLugreFriction(const JsonObject& o) {
    LugreFrictionSpec l;
    l.sigma0_per_m = o.getNumber("sigma0_per_m", 1.0, 1e7);
    l.sigma1_s_per_m = o.getNumber("sigma1_s_per_m", 0.0, 1e4);
    l.sigma2_s_per_m = o.getNumber("sigma2_s_per_m", 0.0, 10.0);
    l.stribeck_velocity_mps = o.getNumber("stribeck_velocity_mps", 1e-4, 100.0);
    l.stribeck_exponent = o.getNumber("stribeck_exponent", 0.5, 0.1, 4.0);
    o.allow("source");
    o.rejectUnknownKeys();
    return l;
}

/// The IMPACT law's K, m, Cmax and dmax from the contact object itself.
void readImpactNormalLaw(const JsonObject& o, ContactLawSpec& c) {
    c.stiffness_N_per_m_pow = o.getPositive("stiffness_N_per_m_pow");
    c.exponent = o.getNumber("exponent", 1.0, 3.0);
    c.damping_max_N_s_per_m = o.getNumber("damping_max_N_s_per_m", 0.0, kBig);
    c.full_damping_depth_m = o.getPositive("full_damping_depth_m");
}

/// The TMeasy law from the "tmeasy" object: either the load-deflection table or the two
/// stiffnesses, and the damping.
void readTmeasyNormalLaw(const JsonObject& o, ContactLawSpec& c) {
    const JsonObject t = o.getObject("tmeasy");
    try {
        if (t.has("load_deflection_table")) {
            const JsonObject table = t.getObject("load_deflection_table");
            c.tmeasy = fitTmeasyVertical(table.getNumberArray("deflection_m"), table.getNumberArray("load_N"));
            table.rejectUnknownKeys();
        } else {
            c.tmeasy = makeTmeasyVertical(t.getPositive("payload_N"), t.getPositive("stiffness_at_payload_N_per_m"),
                                          t.getPositive("stiffness_at_twice_payload_N_per_m"));
        }
    } catch (const InputError& e) {
        throw InputError(t.where() + ": " + e.what());
    }
    c.tmeasy.damping_N_s_per_m = t.getNumber("damping_N_s_per_m", 0.0, kBig);
    t.allow("payload_N");
    t.allow("source");
    t.rejectUnknownKeys();
}

ContactLawSpec readContactLaw(const JsonObject& o) {
    ContactLawSpec c;
    c.normal_law = getNamedChoice(o, "normal_law", {NormalLaw::Impact, NormalLaw::Tmeasy}, NormalLaw::Impact);
    switch (c.normal_law) {
    case NormalLaw::Impact: readImpactNormalLaw(o, c); break;
    case NormalLaw::Tmeasy: readTmeasyNormalLaw(o, c); break;
    }
    c.mu_static = o.getNumber("mu_static", 0.0, 3.0);
    c.mu_dynamic = o.getNumber("mu_dynamic", 0.0, 3.0);
    if (c.mu_dynamic > c.mu_static)
        throw InputError(o.where("mu_dynamic") + ": dynamic friction " + std::to_string(c.mu_dynamic) +
                         " is greater than static friction " + std::to_string(c.mu_static));
    c.friction_law = getNamedChoice(o, "friction_law", {FrictionLaw::Coulomb, FrictionLaw::Lugre}, FrictionLaw::Coulomb);
    switch (c.friction_law) {
    case FrictionLaw::Coulomb:
        c.stiction_velocity_mps = o.getPositive("stiction_velocity_mps");
        c.friction_velocity_mps = o.getPositive("friction_velocity_mps");
        if (c.friction_velocity_mps <= c.stiction_velocity_mps)
            throw InputError(o.where("friction_velocity_mps") + ": must be greater than stiction_velocity_mps (" +
                             std::to_string(c.stiction_velocity_mps) + ")");
        break;
    case FrictionLaw::Lugre:
        c.lugre = readLugreFriction(o.getObject("lugre"));
        // The bristles' steady deflection is g / sigma0: g must stay positive.
        if (!(c.mu_dynamic > 0)) throw InputError(o.where("mu_dynamic") + ": LuGre friction needs mu_dynamic > 0");
        o.allow("stiction_velocity_mps");
        o.allow("friction_velocity_mps");
        break;
    }
    o.allow("source");
    o.rejectUnknownKeys();
    return c;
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

}  // namespace

namespace {

VehicleSpec parseVehicleSpec(const nlohmann::json& doc, const std::string& path) {
    const JsonObject root(doc, path, "");
    VehicleSpec spec;
    spec.file = path;
    spec.name = root.getString("name");
    root.allow("description");
    root.allow("source");
    spec.gravity_mps2 = root.getNumber("gravity_mps2", 9.81, 0.0, 100.0);
    spec.bodies = readArraySection<BodySpec>(root, "bodies", path, readBody);
    spec.joints = readArraySection<JointSpec>(root, "joints", path, readJoint);
    spec.bushings = readArraySection<BushingSpec>(root, "bushings", path, readBushing);
    spec.stations = readArraySection<WheelStationSpec>(root, "wheel_stations", path, readStation);
    spec.sensors = readArraySection<SensorSpec>(root, "sensors", path, [](const JsonObject& o) {
        SensorSpec s;
        s.name = o.getString("name");
        s.body = o.getString("body");
        s.location_m = o.getVec3("location_m");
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
        spec.drive.control = getNamedChoice(*drive, "control", {DriveControl::SpeedController, DriveControl::PrescribedSpin},
                                            DriveControl::SpeedController);
        spec.drive.speed_bandwidth_hz = drive->getNumber("speed_bandwidth_hz", 1.0, 0.01, 100.0);
        drive->rejectUnknownKeys();
    }
    spec.excitation = getNamedChoice(root, "excitation", {Excitation::Contact, Excitation::Imposed}, Excitation::Contact);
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
        if (!bodies.insert(b.name).second) throw InputError(f + ": bodies: duplicate body name \"" + b.name + "\"");
    std::set<std::string> children, jointNames;
    for (const auto& j : spec.joints) {
        if (!jointNames.insert(j.name).second) throw InputError(f + ": joints: duplicate joint name \"" + j.name + "\"");
        if (!bodies.count(j.parent)) throw InputError(f + ": joints \"" + j.name + "\".parent: unknown body \"" + j.parent + "\"");
        if (!bodies.count(j.child) || j.child == "ground")
            throw InputError(f + ": joints \"" + j.name + "\".child: unknown body \"" + j.child + "\"");
        if (!children.insert(j.child).second)
            throw InputError(f + ": joints \"" + j.name + "\".child: body \"" + j.child + "\" already has a joint to its parent");
    }
    for (const auto& b : spec.bodies)
        if (!children.count(b.name)) throw InputError(f + ": bodies \"" + b.name + "\": no joint connects it to its parent");
    // Every body must reach ground through its parents (a tree, no loops).
    for (const auto& b : spec.bodies) {
        std::string at = b.name;
        for (std::size_t steps = 0; at != "ground"; ++steps) {
            if (steps > spec.joints.size())
                throw InputError(f + ": joints: body \"" + b.name + "\" is in a loop that does not reach ground");
            for (const auto& j : spec.joints)
                if (j.child == at) { at = j.parent; break; }
        }
    }
    std::set<std::string> bushings;
    for (const auto& b : spec.bushings) {
        if (!bushings.insert(b.name).second) throw InputError(f + ": bushings: duplicate name \"" + b.name + "\"");
        if (!bodies.count(b.parent) || !bodies.count(b.child) || b.parent == b.child)
            throw InputError(f + ": bushings \"" + b.name + "\": parent and child must be two different known bodies");
    }
    if (spec.stations.empty()) throw InputError(f + ": wheel_stations: at least one station is required");
    std::set<std::string> stations;
    for (const auto& s : spec.stations) {
        if (!stations.insert(s.name).second) throw InputError(f + ": wheel_stations: duplicate name \"" + s.name + "\"");
        const std::string w = f + ": wheel_stations \"" + s.name + "\"";
        if (!bodies.count(s.hub_body)) throw InputError(w + ".hub_body: unknown body \"" + s.hub_body + "\"");
        if (!bodies.count(s.wheel_body)) throw InputError(w + ".wheel_body: unknown body \"" + s.wheel_body + "\"");
        if (!bushings.count(s.bushing)) throw InputError(w + ".bushing: unknown bushing \"" + s.bushing + "\"");
        if (!spec.contacts.count(s.axle)) throw InputError(w + ".axle: no tyre_contacts entry \"" + s.axle + "\"");
        const JointSpec* spin = nullptr;
        for (const auto& j : spec.joints)
            if (j.name == s.spin_joint) spin = &j;
        if (!spin || spin->type != JointType::Pin || spin->parent != s.hub_body || spin->child != s.wheel_body)
            throw InputError(w + ".spin_joint: \"" + s.spin_joint + "\" must be a pin from hub_body to wheel_body");
        if (std::abs(spin->axis[1]) < 0.999)
            throw InputError(w + ".spin_joint: the wheel spin axis must be the vehicle y axis");
    }
    std::set<std::string> sensors;
    for (const auto& s : spec.sensors) {
        if (!sensors.insert(s.name).second) throw InputError(f + ": sensors: duplicate name \"" + s.name + "\"");
        if (!bodies.count(s.body) || s.body == "ground")
            throw InputError(f + ": sensors \"" + s.name + "\".body: unknown body \"" + s.body + "\"");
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
    throw InputError(file + ": no body named \"" + n + "\"");
}
BodySpec& VehicleSpec::updBody(const std::string& n) { return const_cast<BodySpec&>(body(n)); }

const BushingSpec& VehicleSpec::bushing(const std::string& n) const {
    for (const auto& b : bushings)
        if (b.name == n) return b;
    throw InputError(file + ": no bushing named \"" + n + "\"");
}
BushingSpec& VehicleSpec::updBushing(const std::string& n) { return const_cast<BushingSpec&>(bushing(n)); }

const JointSpec& VehicleSpec::joint(const std::string& n) const {
    for (const auto& j : joints)
        if (j.name == n) return j;
    throw InputError(file + ": no joint named \"" + n + "\"");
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
