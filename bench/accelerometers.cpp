#include "bench/accelerometers.h"

namespace forkbench {

using namespace SimTK;

Accelerometers::Accelerometers(const ForkliftModel& model, const State& atRest)
    : model_(model), gravity_(0, 0, -model.spec().gravity_mps2) {
    State s = atRest;
    model.system().realize(s, Stage::Position);
    for (const auto& sensor : model.sensors()) {
        const Rotation& R = model.matter().getMobilizedBody(sensor.body).getBodyRotation(s);
        restReading_.push_back(~R * (-gravity_));
    }
}

void Accelerometers::addChannels(TimeHistory& h) const {
    for (const auto& sensor : model_.sensors())
        for (const char* axis : {"_ax", "_az"}) h.add(sensor.spec->name + axis, "m/s^2");
}

void Accelerometers::appendSample(const State& s, TimeHistory& h) const {
    std::size_t column = 0;
    for (std::size_t i = 0; i < model_.sensors().size(); ++i) {
        const ModelSensor& sensor = model_.sensors()[i];
        const MobilizedBody& body = model_.matter().getMobilizedBody(sensor.body);
        const Vec3 a_G = body.findStationAccelerationInGround(s, sensor.station_B);
        const Vec3 reading = ~body.getBodyRotation(s) * (a_G - gravity_) - restReading_[i];
        h.channels[column++].values.push_back(~sensor.x_B * reading);
        h.channels[column++].values.push_back(~sensor.z_B * reading);
    }
}

}  // namespace forkbench
