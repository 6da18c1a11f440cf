#include "bench/coordinates.h"
#include "bench/forklift_model.h"
#include "bench/modal_analysis.h"

#include <algorithm>

namespace forkbench {

using namespace SimTK;

namespace {

struct Evaluation {
    std::vector<double> derivative;     ///< [qdot(kept); udot(free)]
    std::vector<double> outputs;
};

/// Vertical position of the hub sensors and the chassis' heave, roll and pitch.
std::vector<double> calcOutputs(const ForkliftModel& model, const State& s, const std::vector<int>& hubSensors) {
    std::vector<double> y;
    for (int i : hubSensors) {
        const ModelSensor& sensor = model.sensors()[i];
        y.push_back(model.matter().getMobilizedBody(sensor.body).findStationLocationInGround(s, sensor.station_B)[2]);
    }
    const MobilizedBody& chassis = model.matter().getMobilizedBody(model.rootBody());
    const Transform X = chassis.getBodyTransform(s);
    const Vec3 angles = X.R().convertRotationToBodyFixedXYZ();
    y.push_back(X.p()[2]);
    y.push_back(angles[0]);
    y.push_back(angles[1]);
    if (!model.cylinders().empty()) {
        const MobilizedBody& mast = model.body(model.spec().mast.body);
        y.push_back(mast.getOneQ(s, model.spec().mast.tiltCoordinate()));
        if (model.spec().mast.sways()) y.push_back(mast.getOneQ(s, 0));
    }
    if (model.lift().runs)
        for (const ModelSlide& slide : model.lift().slides)
            y.push_back(model.matter().getMobilizedBody(slide.body).getOneQ(s, MobilizerQIndex(0)));
    return y;
}

Evaluation evaluate(const ForkliftModel& model, State& s, const ElasticCoordinates& c,
                    const std::vector<int>& hubSensors) {
    model.system().realize(s, Stage::Acceleration);
    Evaluation e;
    for (int q : c.q) e.derivative.push_back(s.getQDot()[QIndex(q)]);
    for (int u : c.uFree) e.derivative.push_back(s.getUDot()[UIndex(u)]);
    e.outputs = calcOutputs(model, s, hubSensors);
    return e;
}

/// The truck as one rigid body on the chassis' free mobilizer (LinearisedModel).
void setRigidTruck(const ForkliftModel& model, const State& s, const ElasticCoordinates& c, LinearisedModel& lin) {
    const SimbodyMatterSubsystem& matter = model.matter();
    const MobilizedBody& chassis = matter.getMobilizedBody(model.rootBody());
    if (chassis.getNumU(s) != 6) return;
    const int u0 = chassis.getFirstUIndex(s);
    const auto first = std::find(c.uFree.begin(), c.uFree.end(), u0);
    if (first == c.uFree.end() || c.uFree.end() - first < 6) return;
    for (int k = 0; k < 6; ++k)
        if (first[k] != u0 + k) return;
    lin.chassisVelocity = static_cast<int>(first - c.uFree.begin());
    const Vec3 origin = chassis.getBodyTransform(s) * chassis.getOutboardFrame(s).p();
    const Vec3 centre = matter.calcSystemMassCenterLocationInGround(s);
    const Inertia central = matter.calcSystemCentralInertiaInGround(s);
    lin.truckMass = matter.calcSystemMass(s);
    for (int k = 0; k < 3; ++k) lin.truckCentreOffset[k] = centre[k] - origin[k];
    lin.truckRollInertia = central.getMoments()[0];
    lin.truckPitchInertia = central.getMoments()[1];
}

}  // namespace

LinearisedModel linearise(const ForkliftModel& model, const State& equilibrium) {
    State s = equilibrium;
    model.system().realize(s, Stage::Acceleration);
    const ElasticCoordinates c = findElasticCoordinates(model, s);
    LinearisedModel lin;
    lin.positions = static_cast<int>(c.q.size());
    lin.size = lin.positions + static_cast<int>(c.uFree.size());

    // Hub sensors: those on a wheel station's hub body.
    std::vector<int> hubSensors;
    for (std::size_t i = 0; i < model.sensors().size(); ++i)
        for (const auto& st : model.stations())
            if (model.sensors()[i].body == st.hub) {
                hubSensors.push_back(static_cast<int>(i));
                lin.hubOutputs.push_back(model.sensors()[i].spec->name + "_z");
                lin.hubFront.push_back(st.spec->axle == "front" ? 1 : -1);
                const Vec3 p_G = model.matter().getMobilizedBody(st.hub).findStationLocationInGround(
                    s, model.sensors()[i].station_B);
                lin.hubLeft.push_back(p_G[1] > 0 ? 1 : -1);
                lin.hubX.push_back(p_G[0]);
                lin.hubY.push_back(p_G[1]);
            }
    lin.outputNames = lin.hubOutputs;
    for (const char* n : {"chassis_z", "chassis_roll", "chassis_pitch"}) lin.outputNames.push_back(n);
    if (!model.cylinders().empty()) {
        lin.mastTiltOutput = static_cast<int>(lin.outputNames.size());
        lin.outputNames.push_back("mast_tilt");
        if (model.spec().mast.sways()) {
            lin.mastLateralOutput = static_cast<int>(lin.outputNames.size());
            lin.outputNames.push_back("mast_lateral");
        }
    }
    if (model.lift().runs) {
        lin.liftOutput = static_cast<int>(lin.outputNames.size());
        for (const ModelSlide& slide : model.lift().slides) lin.outputNames.push_back(std::string("lift_") + slide.name);
        lin.liftSlides = static_cast<int>(model.lift().slides.size());
    }
    const int nOut = static_cast<int>(lin.outputNames.size());

    const int n = lin.size;
    lin.A.assign(std::size_t(n) * n, 0.0);
    lin.outputs.assign(std::size_t(nOut) * lin.positions, 0.0);
    const double hq = 1e-6, hu = 1e-6;
    for (int j = 0; j < n; ++j) {
        State sp = s, sm = s;
        const bool isQ = j < lin.positions;
        const double h = isQ ? hq : hu;
        if (isQ) {
            sp.updQ()[QIndex(c.q[j])] += h;
            sm.updQ()[QIndex(c.q[j])] -= h;
        } else {
            sp.updU()[UIndex(c.uFree[j - lin.positions])] += h;
            sm.updU()[UIndex(c.uFree[j - lin.positions])] -= h;
        }
        const Evaluation ep = evaluate(model, sp, c, hubSensors);
        const Evaluation em = evaluate(model, sm, c, hubSensors);
        for (int i = 0; i < n; ++i) lin.A[std::size_t(i) * n + j] = (ep.derivative[i] - em.derivative[i]) / (2 * h);
        if (isQ)
            for (int i = 0; i < nOut; ++i)
                lin.outputs[std::size_t(i) * lin.positions + j] = (ep.outputs[i] - em.outputs[i]) / (2 * h);
    }

    setRigidTruck(model, s, c, lin);

    Matrix M;
    model.matter().calcM(s, M);
    const int nu = static_cast<int>(c.uFree.size());
    lin.massMatrix.assign(std::size_t(nu) * nu, 0.0);
    for (int i = 0; i < nu; ++i)
        for (int j = 0; j < nu; ++j) lin.massMatrix[std::size_t(i) * nu + j] = M(c.uFree[i], c.uFree[j]);
    if (lin.mastTiltOutput >= 0) {
        // The pin's mobility (the universal joint's second): the carried subtree about the axis.
        const int u = model.body(model.spec().mast.body).getFirstUIndex(s);
        lin.mastTiltInertia = M(u + model.spec().mast.tiltCoordinate(), u + model.spec().mast.tiltCoordinate());
        if (lin.mastLateralOutput >= 0) lin.mastLateralInertia = M(u, u);  // about the fore-aft axis
    }
    if (lin.liftOutput >= 0) {
        std::vector<int> u;
        for (const ModelSlide& slide : model.lift().slides)
            u.push_back(model.matter().getMobilizedBody(slide.body).getFirstUIndex(s));
        for (int i : u)
            for (int j : u) lin.liftMass.push_back(M(i, j));
    }
    return lin;
}

}  // namespace forkbench
