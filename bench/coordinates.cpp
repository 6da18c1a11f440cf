#include "bench/coordinates.h"

#include <algorithm>

namespace forkbench {

using namespace SimTK;

ElasticCoordinates findElasticCoordinates(const ForkliftModel& model, const State& state) {
    ElasticCoordinates c;
    const SimbodyMatterSubsystem& matter = model.matter();
    std::vector<MobilizedBodyIndex> wheels;
    for (const auto& st : model.stations()) wheels.push_back(st.wheel);
    for (MobilizedBodyIndex i(1); i < matter.getNumBodies(); ++i) {
        const MobilizedBody& mb = matter.getMobilizedBody(i);
        const int nq = mb.getNumQ(state), nu = mb.getNumU(state);
        const int q0 = mb.getFirstQIndex(state), u0 = mb.getFirstUIndex(state);
        const bool isWheel = std::find(wheels.begin(), wheels.end(), i) != wheels.end();
        // Only a free root (6 q with Euler angles) has neutral ground-plane directions.
        const bool isFreeRoot = i == model.rootBody() && nq == 6;
        std::string name = "body" + std::to_string(int(i));
        for (const auto& j : model.joints())
            if (j.child == i) name = j.spec->child;
        for (int k = 0; k < nu; ++k) {
            if (!model.isPrescribed(i)) c.uFree.push_back(u0 + k);
        }
        if (nq != nu) continue;  // only mobilizers whose q and u correspond one to one
        for (int k = 0; k < nq; ++k) {
            // Free mobilizer with Euler angles: q = [rx, ry, rz, x, y, z]. Leave out yaw
            // (rz) and the ground-plane position (x, y) of the root.
            if (isFreeRoot && (k == 2 || k == 3 || k == 4)) continue;
            if (isWheel && !model.holdsSpinAngle(i)) continue;  // spin angle
            c.q.push_back(q0 + k);
            c.uMatchingQ.push_back(u0 + k);
            c.names.push_back(name + ".q" + std::to_string(k));
        }
    }
    return c;
}

}  // namespace forkbench
