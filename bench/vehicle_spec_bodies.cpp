// The vehicle file's bodies (from mass parts, a mesh or explicit mass properties) and the
// joints between them.
#include "bench/vehicle_spec_readers.h"

#include "bench/mass_balance.h"
#include "bench/mesh_mass_properties.h"
#include "common/errors.h"
#include "common/message_text.h"
#include "common/named_choice.h"

#include <cmath>
#include <filesystem>
#include <optional>
#include <stdexcept>

namespace forkbench {

std::string toString(JointType type) {
    switch (type) {
    case JointType::Free: return "free";
    case JointType::Weld: return "weld";
    case JointType::Pin: return "pin";
    case JointType::Translation: return "translation";
    case JointType::Slider: return "slider";
    case JointType::Universal: return "universal";
    }
    throw std::logic_error("JointType out of range");
}

namespace {

Vec3d readDirection(const JsonObject& o, const std::string& key) {
    const Vec3d a = o.getVec3(key);
    const double n = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    if (!(n > 0)) throw InputError(o.where(key) + ": axis must not be the zero vector");
    return {a[0] / n, a[1] / n, a[2] / n};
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
    const MeshMassProperties mp = calcMeshMassProperties(mesh, mass, density, o.where("mesh") + " " + quoteForMessage(file));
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

}  // namespace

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
    MassProperties assembled;
    if (meshBody) {
        if (!pieces.empty())
            throw InputError(o.where("mesh") + ": give either \"parts\" or a body \"mesh\", not both");
        b.parts.push_back(readMeshSolid(o, b.name));
        assembled = calcSolidMassProperties(b.parts.back());
    } else if (explicitMass) {
        if (!pieces.empty())
            throw InputError(o.where("mass_kg") + ": give either \"parts\" or mass_kg/com_m/inertia_kgm2, not both");
        b.explicit_mass.mass_kg = o.getPositive("mass_kg");
        b.explicit_mass.com_m = o.getVec3("com_m");
        b.explicit_mass.inertia_kgm2 = readInertia(o, "inertia_kgm2");
        assembled = b.explicit_mass;
    } else if (!pieces.empty()) {
        assembled = combineMassProperties(pieces);
    } else {
        throw InputError(o.where() + ": body " + quoteForMessage(b.name) + " needs \"parts\" or mass_kg, com_m and inertia_kgm2");
    }
    const std::string why = checkInertiaPhysical(assembled.inertia_kgm2);
    if (!why.empty()) throw InputError(o.where(explicitMass ? "inertia_kgm2" : "parts") + ": " + why);
    // Factors on the central roll and pitch inertia (mass_balance.h); a calibration writes them.
    b.Ixx_scale = o.getNumber("Ixx_scale", 1.0, 1e-6, 100.0);
    b.Iyy_scale = o.getNumber("Iyy_scale", 1.0, 1e-6, 100.0);
    assembleBodyMass(b, o.where());
    o.rejectUnknownKeys();
    return b;
}

JointSpec readJoint(const JsonObject& o) {
    JointSpec j;
    j.name = o.getString("name");
    j.type = getNamedChoice(o, "type", {JointType::Free, JointType::Weld, JointType::Pin, JointType::Translation, JointType::Slider});
    j.parent = o.getString("parent");
    j.child = o.getString("child");
    j.location_m = o.getVec3("location_m");
    if (j.type == JointType::Pin || j.type == JointType::Slider) j.axis = readDirection(o, "axis");
    j.load_name = o.getString("load_name", "");
    o.allow("source");
    o.allow("description");
    o.rejectUnknownKeys();
    return j;
}

}  // namespace forkbench
