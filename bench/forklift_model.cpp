#include "bench/forklift_model.h"

#include "bench/mast_lift_spec.h"
#include "bench/obstacle_section.h"

#include "bench/tmeasy_vertical.h"

#include "common/errors.h"

#include <cmath>
#include <set>
#include <stdexcept>

namespace forkbench {

using namespace SimTK;

namespace {

Vec3 toVec3(const Vec3d& a) { return Vec3(a[0], a[1], a[2]); }

SimTK::MassProperties toSimbody(const BodySpec& b, const Vec3d& origin) {
    const Vec3 com_B = toVec3(b.mass.com_m) - toVec3(origin);
    const auto& I = b.mass.inertia_kgm2;
    const Inertia aboutCom(Mat33(I[0][0], I[0][1], I[0][2], I[1][0], I[1][1], I[1][2], I[2][0], I[2][1], I[2][2]));
    // shiftFromMassCenter takes the new point measured from the COM: the body origin.
    return SimTK::MassProperties(b.mass.mass_kg, com_B, aboutCom.shiftFromMassCenter(-com_B, b.mass.mass_kg));
}

/// The mobilizer of joint `j`: `body` hung on `parent` at `inParent` (parent frame), the
/// child's frame at the joint location.
MobilizedBodyIndex addMobilizer(MobilizedBody& parent, const JointSpec& j, const Vec3& inParent,
                                const Body::Rigid& body) {
    switch (j.type) {
    case JointType::Free:
        return MobilizedBody::Free(parent, Transform(inParent), body, Transform()).getMobilizedBodyIndex();
    case JointType::Weld:
        return MobilizedBody::Weld(parent, Transform(inParent), body, Transform()).getMobilizedBodyIndex();
    case JointType::Translation:
        return MobilizedBody::Translation(parent, Transform(inParent), body, Transform()).getMobilizedBodyIndex();
    case JointType::Pin: {  // the mobilizer's z axis along the joint axis
        const Rotation R(UnitVec3(toVec3(j.axis)), ZAxis);
        return MobilizedBody::Pin(parent, Transform(R, inParent), body, Transform(R, Vec3(0))).getMobilizedBodyIndex();
    }
    case JointType::Slider: {  // the mobilizer's x axis along the joint axis
        const Rotation R(UnitVec3(toVec3(j.axis)), XAxis);
        return MobilizedBody::Slider(parent, Transform(R, inParent), body, Transform(R, Vec3(0))).getMobilizedBodyIndex();
    }
    case JointType::Universal:  // the vehicle's axes: about x, then about the new y
        return MobilizedBody::Universal(parent, Transform(inParent), body, Transform()).getMobilizedBodyIndex();
    }
    throw std::logic_error("JointType out of range");
}

/// Imposed excitation: the bilateral road spring of a tyre, linearised at its estimated
/// static load on the ground contact's normal law.
void linearizeImposedContact(TyreGeometry& g, const ContactLawSpec& ground, double staticLoad_N) {
    g.imposed = true;
    g.imposedLoad_N = staticLoad_N;
    switch (ground.normal_law) {
    case NormalLaw::Impact:
        g.imposedDeflection_m = std::pow(g.imposedLoad_N / ground.stiffness_N_per_m_pow, 1.0 / ground.exponent);
        g.imposedStiffness_N_per_m =
            ground.exponent * ground.stiffness_N_per_m_pow * std::pow(g.imposedDeflection_m, ground.exponent - 1);
        break;
    case NormalLaw::Tmeasy:
        g.imposedDeflection_m = calcTmeasyDeflection(ground.tmeasy, g.imposedLoad_N);
        g.imposedStiffness_N_per_m = calcTmeasyStiffness(ground.tmeasy, g.imposedLoad_N);
        break;
    }
}

/// The mobilized bodies of the spec's joint tree, by body name, with each body frame's
/// origin (its joint location) in the vehicle frame.
struct BodyTree {
    std::map<std::string, MobilizedBodyIndex> bodies;
    std::map<std::string, Vec3d> origins;
    std::vector<ModelJoint> joints;
    MobilizedBodyIndex root;  ///< the one body jointed to ground
};

/// One mobilized body per spec body, added in tree order (a joint once its parent exists).
BodyTree addBodiesAndJoints(const VehicleSpec& spec, SimbodyMatterSubsystem& matter) {
    BodyTree tree;
    tree.bodies["ground"] = GroundIndex;
    tree.origins["ground"] = {0, 0, 0};
    std::set<std::string> pending;
    for (const auto& j : spec.joints) pending.insert(j.name);
    while (!pending.empty()) {
        bool progress = false;
        for (const auto& j : spec.joints) {
            if (!pending.count(j.name) || !tree.bodies.count(j.parent)) continue;
            MobilizedBody& parent = matter.updMobilizedBody(tree.bodies.at(j.parent));
            const Body::Rigid body(toSimbody(spec.body(j.child), j.location_m));
            const Vec3 inParent = toVec3(j.location_m) - toVec3(tree.origins.at(j.parent));
            const MobilizedBodyIndex index = addMobilizer(parent, j, inParent, body);
            if (j.parent == "ground") {
                if (tree.root.isValid())
                    throw InputError(spec.file + ": joints \"" + j.name + "\": only one body may be jointed to ground");
                tree.root = index;
            }
            tree.bodies[j.child] = index;
            tree.origins[j.child] = j.location_m;
            tree.joints.push_back({&j, index});
            pending.erase(j.name);
            progress = true;
        }
        if (!progress) throw InputError(spec.file + ": joints: some bodies do not connect to ground");
    }
    if (!tree.root.isValid()) throw InputError(spec.file + ": joints: no body is jointed to ground");
    return tree;
}

/// One bushing force per spec bushing, its frames at the bushing location on both bodies.
std::vector<ModelBushing> addBushings(const VehicleSpec& spec, const SimbodyMatterSubsystem& matter,
                                      GeneralForceSubsystem& forces, const BodyTree& tree) {
    std::vector<ModelBushing> bushings;
    for (const auto& b : spec.bushings) {
        const MobilizedBody& p = matter.getMobilizedBody(tree.bodies.at(b.parent));
        const MobilizedBody& c = matter.getMobilizedBody(tree.bodies.at(b.child));
        const Transform X_PA(toBodyStation(tree.origins, b.parent, b.location_m));
        const Transform X_CB(toBodyStation(tree.origins, b.child, b.location_m));
        auto* impl = new BushingForce(forces, p, X_PA, c, X_CB, makeBushingLaw(b.law));
        Force::Custom(forces, impl);  // the force subsystem owns impl
        bushings.push_back({&b, impl, p.getMobilizedBodyIndex(), c.getMobilizedBodyIndex()});
    }
    return bushings;
}

/// The wheel stations, and the geometry and contact laws of their tyres appended to
/// `tyres` (a station's tyreIndices point into it).
std::vector<ModelStation> makeWheelStations(const VehicleSpec& spec, const BodyTree& tree,
                                            std::vector<TyreGeometry>& tyres) {
    std::vector<ModelStation> stations;
    for (const auto& s : spec.stations) {
        ModelStation st;
        st.spec = &s;
        st.hub = tree.bodies.at(s.hub_body);
        st.wheel = tree.bodies.at(s.wheel_body);
        const AxleContactSpec& laws = spec.contacts.at(s.axle);
        for (const auto& t : s.tyres) {
            TyreGeometry g;
            g.name = t.name;
            g.station = s.name;
            g.wheel = st.wheel;
            g.centre_B = Vec3(0, t.lateral_offset_m, 0);  // wheel body origin = wheel centre
            g.radius_m = t.radius_m;
            g.ground = laws.ground;
            g.obstacle = laws.obstacle;
            switch (spec.excitation) {
            case Excitation::Contact: break;
            case Excitation::Imposed: linearizeImposedContact(g, laws.ground, spec.estimateStaticTyreLoad_N(s)); break;
            }
            st.tyreIndices.push_back(static_cast<int>(tyres.size()));
            tyres.push_back(g);
        }
        stations.push_back(st);
    }
    return stations;
}

/// The drive of the driven wheels: their spin prescribed (set on each driven station), or
/// one speed controller's torque on all of them (returned; nullptr otherwise).
const DriveTorque* addDrive(const VehicleSpec& spec, SimbodyMatterSubsystem& matter, GeneralForceSubsystem& forces,
                            std::vector<ModelStation>& stations) {
    std::vector<MobilizedBodyIndex> drivenWheels;
    for (const auto& st : stations)
        if (st.spec->driven) drivenWheels.push_back(st.wheel);
    if (drivenWheels.empty()) return nullptr;
    switch (spec.drive.control) {
    case DriveControl::PrescribedSpin:
        if (spec.drive.torsional_stiffness_N_m_per_rad > 0)
            throw InputError(spec.file + ": drive.torsional_stiffness_N_m_per_rad: needs control \"speed_controller\"");
        for (auto& st : stations) {
            if (!st.spec->driven) continue;
            auto* drive = new DriveMotion(matter, spec.drive.ramp_s);
            Motion::Custom(matter.updMobilizedBody(st.wheel), drive);
            st.drive = drive;
        }
        return nullptr;
    case DriveControl::SpeedController: {
        auto* drive = new DriveTorque(matter, forces, drivenWheels, spec.totalMass_kg(), spec.drive.ramp_s,
                                      spec.drive.speed_bandwidth_hz, spec.drive.torsional_stiffness_N_m_per_rad);
        Force::Custom(forces, drive);
        return drive;
    }
    }
    throw std::logic_error("DriveControl out of range");
}

/// The service brakes on the stations of their axle, or nullptr without brakes.
const BrakeTorque* addBrakes(const VehicleSpec& spec, const SimbodyMatterSubsystem& matter,
                             GeneralForceSubsystem& forces, const std::vector<ModelStation>& stations) {
    if (spec.brakes.axle.empty()) return nullptr;
    std::vector<MobilizedBodyIndex> wheels;
    for (const auto& st : stations)
        if (st.spec->axle == spec.brakes.axle) wheels.push_back(st.wheel);
    auto* brakes = new BrakeTorque(matter, forces, wheels, spec.brakes);
    Force::Custom(forces, brakes);
    return brakes;
}

/// Every tyre's ground and obstacle contact as one force. The obstacle starts at x = 0
/// and is moved into place through the state.
const TyreContactForce* addTyreContacts(const SimbodyMatterSubsystem& matter, GeneralForceSubsystem& forces,
                                        const std::vector<TyreGeometry>& tyres, const ObstacleDefinition& obstacle,
                                        double edgeRadius_m) {
    auto* contacts =
        new TyreContactForce(matter, forces, tyres, makeObstacleProfile(obstacle, 0.0).rounded(edgeRadius_m));
    Force::Custom(forces, contacts);
    return contacts;
}

/// The sensors at their stations on their bodies.
std::vector<ModelSensor> locateSensors(const VehicleSpec& spec, const BodyTree& tree) {
    std::vector<ModelSensor> sensors;
    for (const auto& s : spec.sensors)
        // Body frames are parallel to the vehicle's at build time, so the axes carry over.
        sensors.push_back({&s, tree.bodies.at(s.body), toBodyStation(tree.origins, s.body, s.location_m),
                           toVec3(s.x_axis), toVec3(s.z_axis)});
    return sensors;
}

}  // namespace

ForkliftModel::ForkliftModel(VehicleSpec spec, const ObstacleDefinition& obstacle)
    : spec_(withLiftSlides(std::move(spec))), matter_(system_), forces_(system_) {
    Force::UniformGravity(forces_, matter_, Vec3(0, 0, -spec_.gravity_mps2));
    const BodyTree tree = addBodiesAndJoints(spec_, matter_);
    bodies_ = tree.bodies;
    joints_ = tree.joints;
    root_ = tree.root;
    bushings_ = addBushings(spec_, matter_, forces_, tree);
    cylinders_ = addTiltCylinders(spec_, matter_, forces_, tree.bodies, tree.origins);
    lift_ = addLiftMechanism(spec_, matter_, forces_, tree.bodies, tree.origins);
    std::vector<TyreGeometry> tyres;
    stations_ = makeWheelStations(spec_, tree, tyres);
    driveTorque_ = addDrive(spec_, matter_, forces_, stations_);
    brakes_ = addBrakes(spec_, matter_, forces_, stations_);
    contacts_ = addTyreContacts(matter_, forces_, tyres, obstacle, spec_.obstacle_edge_radius_m);
    sensors_ = locateSensors(spec_, tree);

    system_.realizeTopology();
    defaultState_ = system_.getDefaultState();
    matter_.setUseEulerAngles(defaultState_, true);
    system_.realizeModel(defaultState_);
    // Far away until the run-up places it.
    contacts_->setObstacleOffset(defaultState_, 1e6);
    setLiftStart(lift_, spec_, matter_, defaultState_);
}

const MobilizedBody& ForkliftModel::body(const std::string& name) const {
    return matter_.getMobilizedBody(bodyIndex(name));
}

MobilizedBodyIndex ForkliftModel::bodyIndex(const std::string& name) const {
    auto it = bodies_.find(name);
    if (it == bodies_.end()) throw InputError(spec_.file + ": no body named \"" + name + "\"");
    return it->second;
}

const ModelSensor& ForkliftModel::sensor(const std::string& name) const {
    for (const auto& s : sensors_)
        if (s.spec->name == name) return s;
    throw InputError(spec_.file + ": no sensor named \"" + name + "\"");
}

void ForkliftModel::setDriveTarget(State& state, double speed, double radius) const {
    for (const auto& s : stations_)
        if (s.drive) s.drive->setTarget(state, speed, radius);
    if (driveTorque_) driveTorque_->setTarget(state, speed, radius);
}

double ForkliftModel::calcRollingRadius(const State& state) const {
    const std::vector<TyreContactSample> contacts = contacts_->calcContacts(state);
    double radiusSum = 0;
    int drivenTyres = 0;
    for (const auto& st : stations_) {
        if (!st.spec->driven) continue;
        for (int i : st.tyreIndices) {
            radiusSum += contacts_->tyres()[i].radius_m - contacts[i].ground.penetration_m;
            ++drivenTyres;
        }
    }
    return drivenTyres == 0 ? 0.0 : radiusSum / drivenTyres;
}

bool ForkliftModel::holdsSpinAngle(MobilizedBodyIndex index) const {
    if (!driveTorque_ || !driveTorque_->holdsAngle()) return false;
    for (const auto& s : stations_)
        if (s.spec->driven && s.wheel == index) return true;
    return false;
}

bool ForkliftModel::isPrescribed(MobilizedBodyIndex index) const {
    for (const auto& s : stations_)
        if (s.drive && s.wheel == index) return true;
    return false;
}

}  // namespace forkbench
