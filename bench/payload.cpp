#include "bench/payload.h"

#include "bench/mass_properties.h"
#include "common/errors.h"
#include "common/message_text.h"

namespace forkbench {

VehicleSpec withPayload(const VehicleSpec& vehicle, const PayloadDefinition& payload, const std::string& where) {
    if (payload.mass_kg == 0) return vehicle;
    VehicleSpec out = vehicle;
    for (BodySpec& b : out.bodies) {
        if (b.name != payload.body) continue;
        MassProperties load;
        load.mass_kg = payload.mass_kg;
        load.com_m = payload.com_m;
        for (int i = 0; i < 3; ++i) load.inertia_kgm2[i][i] = payload.inertia_kgm2[i];
        b.mass = combineMassProperties({b.mass, load});
        return out;
    }
    throw InputError(where + ".body: the vehicle " + quoteForMessage(vehicle.name) + " has no body " +
                     quoteForMessage(payload.body) + " to carry the payload");
}

}  // namespace forkbench
