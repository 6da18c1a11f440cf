#include "bench/tyre_contact_force.h"

#include "bench/lugre_friction.h"
#include "bench/tmeasy_longitudinal.h"
#include "bench/tmeasy_vertical.h"

#include <cmath>
#include <stdexcept>
#include <tuple>

namespace forkbench {

using namespace SimTK;

namespace {

/// The normal force of a contact function's law at a penetration and its rate.
double calcNormalForce(const ContactLawSpec& law, double penetration_m, double penetrationRate_mps) {
    switch (law.normal_law) {
    case NormalLaw::Impact: return calcImpactNormalForce(law, penetration_m, penetrationRate_mps);
    case NormalLaw::Tmeasy: return calcTmeasyNormalForce(law.tmeasy, penetration_m, penetrationRate_mps);
    }
    throw std::logic_error("NormalLaw out of range");
}

/// The damping of the imposed road spring: the ground law's.
double imposedDamping_N_s_per_m(const ContactLawSpec& ground) {
    switch (ground.normal_law) {
    case NormalLaw::Impact: return ground.damping_max_N_s_per_m;
    case NormalLaw::Tmeasy: return ground.tmeasy.damping_N_s_per_m;
    }
    throw std::logic_error("NormalLaw out of range");
}

/// How many Z states a contact's friction law keeps: LuGre's bristle (tangent, lateral),
/// TMeasy's tread deflection.
int frictionStateCount(const ContactLawSpec& law) {
    switch (law.friction_law) {
    case FrictionLaw::Coulomb: return 0;
    case FrictionLaw::Lugre: return 2;
    case FrictionLaw::Tmeasy: return 1;
    }
    throw std::logic_error("FrictionLaw out of range");
}

/// The smooth Coulomb force along one direction of slip speed v [N] (TMeasy's side slip).
double coulombAlong(const ContactLawSpec& law, double v, double pressing) {
    if (std::abs(v) <= 1e-12) return 0.0;
    return -calcFrictionCoefficient(law, std::abs(v)) * pressing * (v > 0 ? 1.0 : -1.0);
}

}  // namespace

TyreContactForce::TyreContactForce(const SimbodyMatterSubsystem& matter, const GeneralForceSubsystem& forces,
                                   std::vector<TyreGeometry> tyres, ObstacleProfile obstacle)
    : matter_(matter), tyres_(std::move(tyres)), obstacle_(std::move(obstacle)),
      subsystem_(forces.getMySubsystemIndex()) {}

void TyreContactForce::realizeTopology(State& state) const {
    // Allocated in the force subsystem, whose topology is being realized right now.
    offsetIndex_ = state.allocateDiscreteVariable(subsystem_, Stage::Instance, new Value<Real>(0.0));
    groundBristles_.assign(tyres_.size(), ZIndex());
    obstacleBristles_.assign(tyres_.size(), ZIndex());
    for (std::size_t i = 0; i < tyres_.size(); ++i) {
        if (const int n = frictionStateCount(tyres_[i].ground)) groundBristles_[i] = state.allocateZ(subsystem_, Vector(n, 0.0));
        if (const int n = frictionStateCount(tyres_[i].obstacle); n > 0 && !tyres_[i].imposed)
            obstacleBristles_[i] = state.allocateZ(subsystem_, Vector(n, 0.0));
    }
}

void TyreContactForce::realizeDynamics(const State& state) const {
    bool any = false;
    for (std::size_t i = 0; i < tyres_.size(); ++i) any = any || groundBristles_[i].isValid() || obstacleBristles_[i].isValid();
    if (!any) return;
    const std::vector<TyreContactSample> contacts = calcContacts(state);
    Vector& zdot = state.updZDot(subsystem_);
    for (std::size_t i = 0; i < tyres_.size(); ++i) {
        const TyreGeometry& tyre = tyres_[i];
        for (const auto& [index, sample, law] : {std::tuple(groundBristles_[i], &contacts[i].ground, &tyre.ground),
                                                 std::tuple(obstacleBristles_[i], &contacts[i].obstacle, &tyre.obstacle)}) {
            if (!index.isValid()) continue;
            if (law->friction_law == FrictionLaw::Tmeasy) {
                zdot[index] = sample->treadRate_mps;
                continue;
            }
            zdot[index] = sample->bristleRate_mps[0];
            zdot[index + 1] = sample->bristleRate_mps[1];
        }
    }
}

void TyreContactForce::addFriction(const ContactLawSpec& law, const Vec3& slip, const Vec3& t, double pressing,
                                   double rolling, ZIndex bristles, const State& state, ContactSample& c) const {
    Vec3 friction(0);
    switch (law.friction_law) {
    case FrictionLaw::Tmeasy: {
        c.tread_m = state.getZ(subsystem_)[bristles];
        if (pressing > 0) {
            const TmeasyTread tread =
                calcTmeasyTread(law.tmeasy_longitudinal, pressing, c.tread_m, dot(slip, t), rolling);
            c.treadRate_mps = tread.rate_mps;
            friction = tread.force_N * t + Vec3(0, coulombAlong(law, slip[1], pressing), 0);
        } else {
            c.treadRate_mps = -c.tread_m / kLugreRelaxationTime_s;  // off contact the tread springs back
        }
        break;
    }
    case FrictionLaw::Lugre: {
        const Vector& z = state.getZ(subsystem_);
        c.bristle_m = Vec2(z[bristles], z[bristles + 1]);
        if (pressing > 0) {
            const Vec2 v(dot(slip, t), slip[1]);
            c.bristleRate_mps = calcLugreBristleRate(law, c.bristle_m, v);
            const Vec2 f = pressing * calcLugreForcePerLoad(law, c.bristle_m, c.bristleRate_mps, v);
            friction = f[0] * t + Vec3(0, f[1], 0);
        } else {
            c.bristleRate_mps = -c.bristle_m / kLugreRelaxationTime_s;
        }
        break;
    }
    case FrictionLaw::Coulomb: {
        const double slipSpeed = slip.norm();
        if (slipSpeed > 1e-12 && pressing > 0)
            friction = -(calcFrictionCoefficient(law, slipSpeed) * pressing / slipSpeed) * slip;
        break;
    }
    }
    c.force_G += friction;
    c.tangentialForce_N = dot(friction, t);
    c.lateralForce_N = friction[1];
}

void TyreContactForce::setObstacleOffset(State& state, double dx) const {
    Value<Real>::updDowncast(state.updDiscreteVariable(subsystem_, offsetIndex_)) = dx;
}

double TyreContactForce::getObstacleOffset(const State& state) const {
    return Value<Real>::downcast(state.getDiscreteVariable(subsystem_, offsetIndex_));
}

ContactSample TyreContactForce::evaluate(const WheelKinematics& wheel, const Vec3& centreVelocity_G,
                                         const ProfileContact& g, const ContactLawSpec& law, double y_G,
                                         ZIndex bristles, const State& state) const {
    ContactSample c;
    c.penetration_m = g.penetration_m;
    c.point_G = Vec3(g.point.x, y_G, g.point.z);
    const Vec3 n(g.normal.x, 0, g.normal.z);
    const Vec3 t(g.normal.z, 0, -g.normal.x);  // in-plane tangent, forward on flat ground
    if (g.penetration_m <= 0) {
        addFriction(law, Vec3(0), t, 0.0, 0.0, bristles, state, c);  // bristles and treads relax
        return c;
    }
    // Velocity of the wheel's material point now at the contact point (includes spin).
    const Vec3 v = wheel.pointVelocity(c.point_G);
    // d/dt |c - P| = n . v_c for a fixed surface (face or edge alike).
    const double penetrationRate = -dot(centreVelocity_G, n);
    c.normalForce_N = calcNormalForce(law, g.penetration_m, penetrationRate);
    c.force_G = c.normalForce_N * n;
    // The spin's share of the point's velocity along the road: r Omega.
    const double rolling = std::abs(dot(v - centreVelocity_G, t));
    addFriction(law, v - dot(v, n) * n, t, c.normalForce_N, rolling, bristles, state, c);
    return c;
}

double TyreContactForce::calcObstaclePenetration(const State& state, std::size_t i) const {
    const TyreGeometry& tyre = tyres_[i];
    const Vec3 c_G = matter_.getMobilizedBody(tyre.wheel).findStationLocationInGround(state, tyre.centre_B);
    return obstacle_.shifted(getObstacleOffset(state)).calcCircleContact({c_G[0], c_G[2]}, tyre.radius_m).penetration_m;
}

ContactSample TyreContactForce::evaluateImposed(const WheelKinematics& wheel, const TyreGeometry& tyre, const Vec3& c_G,
                                               const Vec3& cv_G, const ObstacleProfile& obstacle,
                                               ZIndex bristles, const State& state) const {
    ContactSample c;
    const double h = obstacle.heightAt(c_G[0]);
    const double slope = (obstacle.heightAt(c_G[0] + 1e-4) - obstacle.heightAt(c_G[0] - 1e-4)) / 2e-4;
    c.penetration_m = h + tyre.radius_m - c_G[2];
    c.point_G = Vec3(c_G[0], c_G[1], h);
    const double rate = slope * cv_G[0] - cv_G[2];
    // Bilateral: it pulls as well as pushes, so the wheel follows the road (no lift-off).
    c.normalForce_N = tyre.imposedLoad_N + tyre.imposedStiffness_N_per_m * (c.penetration_m - tyre.imposedDeflection_m) +
                      imposedDamping_N_s_per_m(tyre.ground) * rate;
    const Vec3 v = wheel.pointVelocity(c.point_G);
    c.force_G = Vec3(0, 0, c.normalForce_N);
    addFriction(tyre.ground, Vec3(v[0], v[1], 0), Vec3(1, 0, 0), std::max(0.0, c.normalForce_N), std::abs(v[0] - cv_G[0]),
                bristles, state, c);
    return c;
}

std::vector<TyreContactSample> TyreContactForce::calcContacts(const State& state) const {
    const ObstacleProfile obstacle = obstacle_.shifted(getObstacleOffset(state));
    std::vector<TyreContactSample> out(tyres_.size());
    for (std::size_t i = 0; i < tyres_.size(); ++i) {
        const TyreGeometry& tyre = tyres_[i];
        const MobilizedBody& body = matter_.getMobilizedBody(tyre.wheel);
        const WheelKinematics wheel{body.getBodyTransform(state), body.getBodyVelocity(state)};
        const Vec3 c_G = wheel.X_GB * tyre.centre_B;
        const Vec3 cv_G = wheel.stationVelocity(tyre.centre_B);
        if (tyre.imposed) {
            out[i].ground = evaluateImposed(wheel, tyre, c_G, cv_G, obstacle, groundBristles_[i], state);
            continue;
        }
        const Point2 c{c_G[0], c_G[2]};
        out[i].ground =
            evaluate(wheel, cv_G, calcGroundContact(c, tyre.radius_m), tyre.ground, c_G[1], groundBristles_[i], state);
        out[i].obstacle = evaluate(wheel, cv_G, obstacle.calcCircleContact(c, tyre.radius_m), tyre.obstacle, c_G[1],
                                   obstacleBristles_[i], state);
    }
    return out;
}

void TyreContactForce::calcForce(const State& state, Vector_<SpatialVec>& bodyForces, Vector_<Vec3>&,
                                 Vector&) const {
    const std::vector<TyreContactSample> contacts = calcContacts(state);
    for (std::size_t i = 0; i < tyres_.size(); ++i) {
        const MobilizedBody& wheel = matter_.getMobilizedBody(tyres_[i].wheel);
        const Transform& X_GB = wheel.getBodyTransform(state);
        SpatialVec& F_GB = bodyForces[tyres_[i].wheel];
        for (const ContactSample* c : {&contacts[i].ground, &contacts[i].obstacle}) {
            if (c->normalForce_N == 0) continue;
            // MobilizedBody::applyForceToBodyPoint at the wheel's material point there.
            const Vec3 station_B = ~X_GB * c->point_G;
            F_GB += SpatialVec((X_GB.R() * station_B) % c->force_G, c->force_G);
        }
    }
}

}  // namespace forkbench
