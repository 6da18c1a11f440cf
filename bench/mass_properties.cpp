#include "bench/mass_properties.h"

#include "common/errors.h"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace forkbench {

std::string toString(PartShape shape) {
    switch (shape) {
    case PartShape::Box: return "box";
    case PartShape::Cylinder: return "cylinder";
    case PartShape::Tube: return "tube";
    case PartShape::Point: return "point";
    case PartShape::Mesh: return "mesh";
    }
    throw std::logic_error("PartShape out of range");
}

MassProperties calcSolidMassProperties(const SolidPart& part) {
    MassProperties mp;
    mp.mass_kg = part.mass_kg;
    mp.com_m = part.center_m;
    const double m = part.mass_kg;
    Vec3d principal{0, 0, 0};
    switch (part.shape) {
    case PartShape::Box: {
        const double a = part.size_m[0], b = part.size_m[1], c = part.size_m[2];
        principal = {m * (b * b + c * c) / 12, m * (a * a + c * c) / 12, m * (a * a + b * b) / 12};
        break;
    }
    case PartShape::Cylinder:
    case PartShape::Tube: {
        const double ro = part.radius_m;
        const double ri = part.shape == PartShape::Tube ? part.inner_radius_m : 0.0;
        const double h = part.length_m;
        const double axial = 0.5 * m * (ro * ro + ri * ri);
        const double transverse = m * (3 * (ro * ro + ri * ri) + h * h) / 12;
        principal = {transverse, transverse, transverse};
        principal[part.axis] = axial;
        break;
    }
    case PartShape::Mesh:
        mp.inertia_kgm2 = part.mesh_inertia_kgm2;  // computed from the mesh (mesh_mass_properties.h)
        return mp;
    case PartShape::Point:  // a lumped mass without own inertia
        break;
    }
    for (int i = 0; i < 3; ++i) mp.inertia_kgm2[i][i] = principal[i];
    return mp;
}

Mat3d shiftInertia(const Mat3d& inertiaAboutCom, double mass_kg, const Vec3d& d) {
    Mat3d out = inertiaAboutCom;
    const double d2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) out[i][j] += mass_kg * ((i == j ? d2 : 0.0) - d[i] * d[j]);
    return out;
}

MassProperties combineMassProperties(const std::vector<MassProperties>& parts) {
    MassProperties total;
    for (const auto& p : parts) total.mass_kg += p.mass_kg;
    if (total.mass_kg <= 0) return total;
    for (const auto& p : parts)
        for (int i = 0; i < 3; ++i) total.com_m[i] += p.mass_kg * p.com_m[i] / total.mass_kg;
    for (const auto& p : parts) {
        const Vec3d d{p.com_m[0] - total.com_m[0], p.com_m[1] - total.com_m[1], p.com_m[2] - total.com_m[2]};
        const Mat3d shifted = shiftInertia(p.inertia_kgm2, p.mass_kg, d);
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) total.inertia_kgm2[i][j] += shifted[i][j];
    }
    return total;
}

std::string checkInertiaPhysical(const Mat3d& I) {
    Eigen::Matrix3d m;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            if (!std::isfinite(I[i][j])) return "inertia has a non-finite entry";
            m(i, j) = I[i][j];
        }
    const double scale = m.cwiseAbs().maxCoeff();
    if ((m - m.transpose()).cwiseAbs().maxCoeff() > 1e-9 * scale) return "inertia is not symmetric";
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(m);
    const Eigen::Vector3d p = eig.eigenvalues();
    std::ostringstream msg;
    if (p.minCoeff() <= 0) {
        msg << "inertia is not positive definite (principal moments " << p(0) << ", " << p(1) << ", "
            << p(2) << " kg m^2)";
        return msg.str();
    }
    const double tol = 1e-9 * p.maxCoeff();
    if (p(0) + p(1) < p(2) - tol || p(0) + p(2) < p(1) - tol || p(1) + p(2) < p(0) - tol) {
        msg << "principal moments " << p(0) << ", " << p(1) << ", " << p(2)
            << " kg m^2 violate the triangle inequality (no rigid body has them)";
        return msg.str();
    }
    return "";
}

}  // namespace forkbench
