#include "measurement/obstacle_clearance.h"

#include "common/errors.h"

#include <filesystem>
#include <sstream>

namespace forkbench {

void checkObstacleBelowTyreRadii(const VehicleSpec& vehicle, const TestDefinition& test) {
    const WheelStationSpec* smallestStation = nullptr;
    const TyreSpec* smallest = nullptr;
    for (const auto& station : vehicle.stations)
        for (const auto& tyre : station.tyres)
            if (!smallest || tyre.radius_m < smallest->radius_m) {
                smallest = &tyre;
                smallestStation = &station;
            }
    if (!smallest || test.obstacle.height_m < smallest->radius_m) return;
    std::ostringstream msg;
    msg << (std::filesystem::path(test.folder) / "test.json").string() << ": obstacle.height_m: value "
        << test.obstacle.height_m << " m is not below the radius " << smallest->radius_m << " m of tyre \""
        << smallest->name << "\" (wheel station \"" << smallestStation->name << "\" of " << vehicle.file
        << "): a tyre cannot climb an obstacle taller than its radius";
    throw InputError(msg.str());
}

}  // namespace forkbench
