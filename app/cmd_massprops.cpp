#include "app/cli_options.h"
#include "app/commands.h"
#include "bench/mesh_mass_properties.h"
#include "common/errors.h"

#include <nlohmann/json.hpp>

#include <iostream>
#include <memory>
#include <optional>

namespace forkbench::app {

namespace {
struct MassPropsArgs {
    std::string mesh, unit = "m";
    std::optional<double> mass_kg, density_kg_per_m3;
};

int runMassProps(const MassPropsArgs& a) {
    const double scale = getMeshUnitScale(a.unit);
    const TriangleMesh mesh = readTriangleMesh(a.mesh, scale);
    // --density defaults to steel only when no mass is given.
    const std::optional<double> density = a.mass_kg ? a.density_kg_per_m3 : a.density_kg_per_m3.value_or(7850.0);
    const MeshMassProperties mp = calcMeshMassProperties(mesh, a.mass_kg, density, a.mesh);
    nlohmann::json inertia = nlohmann::json::array();
    for (const auto& row : mp.mass.inertia_kgm2) inertia.push_back({row[0], row[1], row[2]});
    const nlohmann::json out{{"mesh", a.mesh},
                             {"unit", a.unit},
                             {"triangles", mesh.triangles.size()},
                             {"volume_m3", mp.volume_m3},
                             {"density_kg_per_m3", mp.density_kg_per_m3},
                             {"mass_kg", mp.mass.mass_kg},
                             {"com_m", {mp.mass.com_m[0], mp.mass.com_m[1], mp.mass.com_m[2]}},
                             {"inertia_kgm2", inertia}};
    std::cout << out.dump(2) << "\n";
    return 0;
}
}  // namespace

void addMassPropsCommand(CLI::App& root, CommandAction& action) {
    auto args = std::make_shared<MassPropsArgs>();
    CLI::App* cmd = root.add_subcommand(
        "massprops", "Volume, COM and inertia tensor about the COM (mesh axes) of the homogeneous solid bounded by a "
                     "closed, consistently oriented mesh (STL, OBJ, PLY, glTF, ... as assimp reads them), by the "
                     "divergence theorem. Prints JSON to stdout: volume_m3, density_kg_per_m3, mass_kg, com_m, "
                     "inertia_kgm2 (3x3). Open or inconsistently oriented meshes are an error.");
    lookUpBundledData(cmd->add_option("--mesh", args->mesh, "mesh file"))->required()->check(CLI::ExistingFile);
    auto* mass = cmd->add_option("--mass", args->mass_kg, "scale to this mass [kg] (the weighed mass)");
    cmd->add_option("--density", args->density_kg_per_m3, "density [kg/m^3] (default 7850, steel, if no --mass)")
        ->excludes(mass);
    cmd->add_option("--unit", args->unit, "unit of the mesh coordinates")
        ->check(CLI::IsMember({"m", "mm"}))
        ->capture_default_str();
    cmd->callback([args, &action] { action = [args] { return runMassProps(*args); }; });
}

}  // namespace forkbench::app
