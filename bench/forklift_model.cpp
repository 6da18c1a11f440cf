#include "bench/forklift_model.h"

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

}  // namespace

ForkliftModel::ForkliftModel(VehicleSpec spec, const ObstacleDefinition& obstacle)
    : spec_(std::move(spec)), matter_(system_), forces_(system_) {
    Force::UniformGravity(forces_, matter_, Vec3(0, 0, -spec_.gravity_mps2));
    bodies_["ground"] = GroundIndex;
    std::map<std::string, Vec3d> origin{{"ground", {0, 0, 0}}};

    // Mobilized bodies in tree order: a joint is added once its parent exists.
    std::set<std::string> pending;
    for (const auto& j : spec_.joints) pending.insert(j.name);
    while (!pending.empty()) {
        bool progress = false;
        for (const auto& j : spec_.joints) {
            if (!pending.count(j.name) || !bodies_.count(j.parent)) continue;
            MobilizedBody& parent = matter_.updMobilizedBody(bodies_.at(j.parent));
            const Body::Rigid body(toSimbody(spec_.body(j.child), j.location_m));
            const Vec3 inParent = toVec3(j.location_m) - toVec3(origin.at(j.parent));
            MobilizedBodyIndex index;
            switch (j.type) {
            case JointType::Free:
                index = MobilizedBody::Free(parent, Transform(inParent), body, Transform()).getMobilizedBodyIndex();
                break;
            case JointType::Weld:
                index = MobilizedBody::Weld(parent, Transform(inParent), body, Transform()).getMobilizedBodyIndex();
                break;
            case JointType::Translation:
                index = MobilizedBody::Translation(parent, Transform(inParent), body, Transform()).getMobilizedBodyIndex();
                break;
            case JointType::Pin: {  // the mobilizer's z axis along the joint axis
                const Rotation R(UnitVec3(toVec3(j.axis)), ZAxis);
                index = MobilizedBody::Pin(parent, Transform(R, inParent), body, Transform(R, Vec3(0)))
                            .getMobilizedBodyIndex();
                break;
            }
            }
            if (j.parent == "ground") {
                if (root_.isValid())
                    throw InputError(spec_.file + ": joints \"" + j.name + "\": only one body may be jointed to ground");
                root_ = index;
            }
            bodies_[j.child] = index;
            origin[j.child] = j.location_m;
            joints_.push_back({&j, index});
            pending.erase(j.name);
            progress = true;
        }
        if (!progress) throw InputError(spec_.file + ": joints: some bodies do not connect to ground");
    }
    if (!root_.isValid()) throw InputError(spec_.file + ": joints: no body is jointed to ground");

    for (const auto& b : spec_.bushings) {
        const MobilizedBody& p = matter_.getMobilizedBody(bodies_.at(b.parent));
        const MobilizedBody& c = matter_.getMobilizedBody(bodies_.at(b.child));
        const Transform X_PA(toVec3(b.location_m) - toVec3(origin.at(b.parent)));
        const Transform X_CB(toVec3(b.location_m) - toVec3(origin.at(b.child)));
        auto* impl = new BushingForce(p, X_PA, c, X_CB, makeBushingLaw(b.law));
        Force::Custom(forces_, impl);  // the force subsystem owns impl
        bushings_.push_back({&b, impl, p.getMobilizedBodyIndex(), c.getMobilizedBodyIndex()});
    }

    std::vector<TyreGeometry> tyres;
    std::vector<MobilizedBodyIndex> drivenWheels;
    const bool prescribedSpin = spec_.drive.control == DriveControl::PrescribedSpin;
    for (const auto& s : spec_.stations) {
        ModelStation st;
        st.spec = &s;
        st.hub = bodies_.at(s.hub_body);
        st.wheel = bodies_.at(s.wheel_body);
        const AxleContactSpec& laws = spec_.contacts.at(s.axle);
        for (const auto& t : s.tyres) {
            TyreGeometry g;
            g.name = t.name;
            g.station = s.name;
            g.wheel = st.wheel;
            g.centre_B = Vec3(0, t.lateral_offset_m, 0);  // wheel body origin = wheel centre
            g.radius_m = t.radius_m;
            g.ground = laws.ground;
            g.obstacle = laws.obstacle;
            if (spec_.excitation == Excitation::Imposed) {
                g.imposed = true;
                g.imposedLoad_N = spec_.estimateStaticTyreLoad_N(s);
                g.imposedDeflection_m = std::pow(g.imposedLoad_N / laws.ground.stiffness_N_per_m_pow, 1.0 / laws.ground.exponent);
                g.imposedStiffness_N_per_m = laws.ground.exponent * laws.ground.stiffness_N_per_m_pow *
                                             std::pow(g.imposedDeflection_m, laws.ground.exponent - 1);
                if (laws.ground.normal_law == NormalLaw::Tmeasy) {
                    g.imposedDeflection_m = calcTmeasyDeflection(laws.ground.tmeasy, g.imposedLoad_N);
                    g.imposedStiffness_N_per_m = calcTmeasyStiffness(laws.ground.tmeasy, g.imposedLoad_N);
                }
            }
            st.tyreIndices.push_back(static_cast<int>(tyres.size()));
            tyres.push_back(g);
        }
        if (s.driven) drivenWheels.push_back(st.wheel);
        if (s.driven && prescribedSpin) {
            auto* drive = new DriveMotion(matter_, spec_.drive.ramp_s);
            Motion::Custom(matter_.updMobilizedBody(st.wheel), drive);
            st.drive = drive;
        }
        stations_.push_back(st);
    }
    if (!drivenWheels.empty() && !prescribedSpin) {
        auto* drive = new DriveTorque(matter_, forces_, drivenWheels, spec_.totalMass_kg(), spec_.drive.ramp_s,
                                      spec_.drive.speed_bandwidth_hz);
        Force::Custom(forces_, drive);
        driveTorque_ = drive;
    }
    // The obstacle starts at x = 0 and is moved into place through the state.
    auto* contacts = new TyreContactForce(matter_, forces_, tyres,
                                          makeObstacleProfile(obstacle, 0.0).rounded(spec_.obstacle_edge_radius_m));
    Force::Custom(forces_, contacts);
    contacts_ = contacts;

    for (const auto& s : spec_.sensors)
        sensors_.push_back({&s, bodies_.at(s.body), toVec3(s.location_m) - toVec3(origin.at(s.body))});

    system_.realizeTopology();
    defaultState_ = system_.getDefaultState();
    matter_.setUseEulerAngles(defaultState_, true);
    system_.realizeModel(defaultState_);
    // Far away until the run-up places it.
    contacts_->setObstacleOffset(defaultState_, 1e6);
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

bool ForkliftModel::isPrescribed(MobilizedBodyIndex index) const {
    for (const auto& s : stations_)
        if (s.drive && s.wheel == index) return true;
    return false;
}

}  // namespace forkbench
