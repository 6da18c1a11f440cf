#pragma once
/// Rigid-body mass properties from simple solids (box, cylinder, tube), combined by the
/// parallel-axis theorem. All positions in the vehicle frame (x forward, y left, z up,
/// origin on the ground below the front-axle centre, design position).
#include <array>
#include <string>
#include <vector>

namespace forkbench {

using Vec3d = std::array<double, 3>;
using Mat3d = std::array<std::array<double, 3>, 3>;

struct MassProperties {
    double mass_kg = 0;
    Vec3d com_m{0, 0, 0};           ///< centre of mass, vehicle frame
    Mat3d inertia_kgm2{};           ///< about the COM, vehicle-frame axes
};

/// A solid's shape, by its name in the vehicle file: "box", "cylinder", "tube", "point"
/// (a lumped mass without own inertia) or "mesh" (a closed triangle mesh).
enum class PartShape { Box, Cylinder, Tube, Point, Mesh };
std::string toString(PartShape shape);

/// A homogeneous solid with its own mass. `axis` (0, 1, 2 = x, y, z) is the symmetry
/// axis of a cylinder or tube; a box's edges are along x, y, z.
struct SolidPart {
    std::string name;
    PartShape shape = PartShape::Point;
    double mass_kg = 0;
    Vec3d center_m{0, 0, 0};
    Vec3d size_m{0, 0, 0};          ///< box edge lengths
    double radius_m = 0;            ///< cylinder radius, tube outer radius
    double inner_radius_m = 0;      ///< tube inner radius
    double length_m = 0;            ///< cylinder/tube length along `axis`
    int axis = 1;
    std::string mesh_file;          ///< "mesh": the closed mesh its properties came from
    Mat3d mesh_inertia_kgm2{};      ///< "mesh": inertia about center_m (the mesh COM)
};

/// Mass properties of one solid about its own COM.
MassProperties calcSolidMassProperties(const SolidPart& part);

/// Sum of bodies: total mass, combined COM, inertia about the combined COM.
MassProperties combineMassProperties(const std::vector<MassProperties>& parts);

/// Inertia expressed about another point (parallel-axis theorem) [kg m^2].
Mat3d shiftInertia(const Mat3d& inertiaAboutCom, double mass_kg, const Vec3d& fromCom_m);

/// Empty string if the inertia is physical (symmetric, positive definite, principal
/// moments obeying the triangle inequality); otherwise the reason.
std::string checkInertiaPhysical(const Mat3d& inertia_kgm2);

}  // namespace forkbench
