#include "bench/rolling_start.h"

namespace forkbench {

using namespace SimTK;

namespace {

/// Mean loaded radius of a station's tyres at rest (unloaded radius less the ground
/// penetration).
double loadedRadius(const ModelStation& station, const ForkliftModel& model,
                    const std::vector<TyreContactSample>& contacts) {
    double sum = 0;
    for (int i : station.tyreIndices) sum += model.contacts().tyres()[i].radius_m - contacts[i].ground.penetration_m;
    return sum / static_cast<double>(station.tyreIndices.size());
}

}  // namespace

void setRollingStart(const ForkliftModel& model, State& state, double speed_mps, double rollingRadius_m,
                     double time_s) {
    state.setTime(time_s);
    model.system().realize(state, Stage::Velocity);  // the contacts read the velocities too
    const std::vector<TyreContactSample> contacts = model.contacts().calcContacts(state);
    const MobilizedBody& root = model.matter().getMobilizedBody(model.rootBody());
    // The root hangs on ground, whose frame is the vehicle's at rest: forward is +x.
    root.setUToFitLinearVelocity(state, Vec3(speed_mps, 0, 0));
    const DriveLaw law{speed_mps, model.spec().drive.ramp_s};
    for (const ModelStation& st : model.stations()) {
        const double radius = st.spec->driven ? rollingRadius_m : loadedRadius(st, model, contacts);
        const MobilizedBody& wheel = model.matter().getMobilizedBody(st.wheel);
        // Rolling forward about the truck's +y; the spin joint's frame on the hub is fixed
        // there at build time with the hub's axes parallel to the vehicle's.
        const Rotation& R_PF = wheel.getInboardFrame(state).R();
        wheel.setUToFitAngularVelocity(state, ~R_PF * Vec3(0, speed_mps / radius, 0));
        // The drive's angle hold pulls the wheel towards the distance covered over the
        // radius (drive_torque.h), measured in the joint's own angle.
        if (model.holdsSpinAngle(st.wheel))
            wheel.setOneQ(state, MobilizerQIndex(0), law.distanceAt(time_s) / rollingRadius_m);
    }
}

}  // namespace forkbench
