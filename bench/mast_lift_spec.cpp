#include "bench/mast_lift_spec.h"

#include "bench/mast_spec.h"
#include "common/errors.h"
#include "common/message_text.h"
#include "common/number_format.h"

#include <cmath>

namespace forkbench {

namespace {

constexpr double kPi = 3.14159265358979323846;

void requireHungOn(const VehicleSpec& spec, const std::string& child, const std::string& parent, const std::string& where) {
    const JointSpec* j = findJointHanging(spec, child);
    if (!j) throw InputError(where + ": no joint hangs the body " + quoteForMessage(child));
    if (j->parent != parent)
        throw InputError(where + ": the joint " + quoteForMessage(j->name) + " hangs " + quoteForMessage(child) +
                         " on " + quoteForMessage(j->parent) + " (expected on " + quoteForMessage(parent) + ")");
}

/// A travel range [low, high] from the design position that holds it (low <= 0 <= high).
std::array<double, 2> readTravel(const JsonObject& o, const std::string& key) {
    const std::vector<double> t = o.getNumberArray(key);
    if (t.size() != 2 || !(t[0] <= 0 && t[1] >= 0 && t[1] - t[0] > 0 && t[1] < 20 && t[0] > -20))
        throw InputError(o.where(key) + ": expected [low, high] in m from the design position, low <= 0 <= high, "
                                        "within +-20 m");
    return {t[0], t[1]};
}

std::array<GuideRollerSpec, 2> readRollers(const JsonObject& o, const std::string& key, const std::string& sliding,
                                          const std::string& guide) {
    const std::vector<JsonObject> list = o.getObjectArray(key);
    if (list.size() != 2) throw InputError(o.where(key) + ": expected two roller pairs, lower then upper");
    std::array<GuideRollerSpec, 2> r;
    for (int i = 0; i < 2; ++i) {
        r[i].z_m = list[i].getNumber("z_m", -10.0, 30.0);
        r[i].onSlidingBody = list[i].getChoice("on", {sliding, guide}) == sliding;
        list[i].rejectUnknownKeys();
    }
    if (!(r[1].z_m > r[0].z_m)) throw InputError(o.where(key) + ": the upper pair must sit above the lower");
    return r;
}

EndStopSpec readEndStop(const JsonObject& o) {
    EndStopSpec e;
    e.stiffness_N_per_m_pow = o.getNumber("stiffness_N_per_m_pow", 1e3, 1e12);
    e.exponent = o.getNumber("exponent", 1.0, 1.0, 3.0);
    e.damping_max_N_s_per_m = o.getNumber("damping_max_N_s_per_m", 0.0, 1e9);
    e.full_damping_depth_m = o.getNumber("full_damping_depth_m", 1e-6, 0.5);
    o.allow("source");
    o.rejectUnknownKeys();
    return e;
}

RollerFrictionSpec readRollerFriction(const JsonObject& o) {
    RollerFrictionSpec f;
    f.coefficient = o.getNumber("coefficient", 0.0, 0.5);
    f.regularisation_speed_mps = o.getNumber("regularisation_speed_mps", f.regularisation_speed_mps, 1e-5, 0.1);
    f.normal_load_lag_s = o.getNumber("normal_load_lag_s", f.normal_load_lag_s, 1e-4, 0.05);
    o.allow("source");
    o.rejectUnknownKeys();
    return f;
}

HydraulicCylinderSpec readLiftCylinder(const JsonObject& o) {
    HydraulicCylinderSpec c;
    const double bore = o.getNumber("bore_m", 0.01, 1.0);
    c.piston_area_m2 = kPi * bore * bore / 4;
    c.retracted_length_m = o.getNumber("retracted_length_m", 0.05, 20.0);
    c.dead_volume_m3 = o.getNumber("dead_volume_m3", 1e-6, 0.1);
    c.bulk_modulus_Pa = o.getNumber("bulk_modulus_Pa", 1e7, 3e9);
    c.seal_damping_N_s_per_m = o.getNumber("seal_damping_N_s_per_m", 0.0, 1e8);
    c.valve_flow_m3_per_s = o.getNumber("valve_flow_m3_per_s", 1e-6, 0.1);
    c.lowering_flow_m3_per_s = o.getNumber("lowering_flow_m3_per_s", 1e-6, 0.1);
    c.valve_nominal_drop_Pa = o.getNumber("valve_nominal_drop_Pa", 1e4, 1e8);
    c.supply_pressure_Pa = o.getNumber("supply_pressure_Pa", 1e5, 1e8);
    c.relief_pressure_Pa = o.getNumber("relief_pressure_Pa", 1e5, 1e8);
    c.relief_gain_m3_per_s_Pa = o.getNumber("relief_gain_m3_per_s_Pa", 1e-14, 1e-6);
    o.allow("stroke_m");  // checked against the travel by the caller
    o.allow("source");
    o.rejectUnknownKeys();
    return c;
}

/// The weight of `body` and everything it carries.
double subtreeWeight_N(const VehicleSpec& spec, const std::string& body) {
    double w = 0;
    for (const std::string& name : findCarriedBodies(spec, body)) w += spec.body(name).mass.mass_kg * spec.gravity_mps2;
    return w;
}

}  // namespace

void readMastLiftSpec(const JsonObject& o, VehicleSpec& spec) {
    MastLiftSpec& l = spec.mast.lift;
    l.present = true;
    l.model = o.getChoice("model", {"fixed", "duplex"}, "fixed") == "duplex" ? LiftModel::Duplex : LiftModel::Fixed;
    l.stage = o.getString("stage", "inner_mast");
    l.carriage = o.getString("carriage", "carriage");
    requireHungOn(spec, l.stage, spec.mast.body, o.where("stage"));
    requireHungOn(spec, l.carriage, l.stage, o.where("carriage"));
    const std::array<double, 2> stageTravel = readTravel(o, "stage_travel_m");
    const std::array<double, 2> carriageTravel = readTravel(o, "carriage_travel_m");
    l.stage_travel_m = stageTravel[1];
    l.carriage_travel_m = carriageTravel[1];
    l.stage_bottom_m = stageTravel[0];
    l.carriage_bottom_m = carriageTravel[0];

    const JsonObject cyl = o.getObject("lift_cylinder");
    l.cylinder = readLiftCylinder(cyl);
    const double stroke = cyl.getNumber("stroke_m", 0.01, 20.0);
    for (const JsonObject& c : o.getObjectArray("lift_cylinders")) {
        LiftCylinderSpec s;
        s.name = c.getString("name");
        s.base_point_m = c.getVec3("base_point_m");
        s.rod_point_m = c.getVec3("rod_point_m");
        c.rejectUnknownKeys();
        const double L = calcDistance_m(s.base_point_m, s.rod_point_m);
        const std::string where = o.where("lift_cylinders") + "[" + std::to_string(l.cylinders.size()) + "] " +
                                  quoteForMessage(s.name);
        if (!((s.rod_point_m[2] - s.base_point_m[2]) / L > 0.999))
            throw InputError(where + ": the cylinder must run up along the mast's axis (z), from base_point_m to rod_point_m");
        const double low = L + l.stage_bottom_m - l.cylinder.retracted_length_m;
        const double high = L + l.stage_travel_m - l.cylinder.retracted_length_m;
        if (low < 0 || high > stroke)
            throw InputError(where + ": over the stage's travel it would extend from " + formatSignificant(low, 4) +
                             " to " + formatSignificant(high, 4) + " m, outside its stroke 0 to " +
                             formatSignificant(stroke, 4) + " m (lift_cylinder.stroke_m, retracted_length_m)");
        l.cylinders.push_back(s);
    }
    if (l.cylinders.empty()) throw InputError(o.where("lift_cylinders") + ": a lift needs its cylinders");

    const JsonObject chain = o.getObject("chain");
    l.chain_axial_stiffness_N = chain.getNumber("axial_stiffness_N", 1e4, 1e11);
    l.chain_damping_N_s_per_m = chain.getNumber("damping_N_s_per_m", 0.0, 1e8);
    chain.allow("source");
    chain.rejectUnknownKeys();
    for (const JsonObject& c : o.getObjectArray("chains")) {
        LiftChainSpec s;
        s.name = c.getString("name");
        s.anchor_m = c.getVec3("anchor_m");
        s.sheave_m = c.getVec3("sheave_m");
        s.carriage_m = c.getVec3("carriage_m");
        c.rejectUnknownKeys();
        // Lowered to the stage's bottom, both strands must still hang down from the sheave.
        const double reach = s.sheave_m[2] + l.stage_bottom_m;
        if (!(reach > s.anchor_m[2] && reach > s.carriage_m[2]))
            throw InputError(o.where("chains") + "[" + std::to_string(l.chains.size()) + "] " + quoteForMessage(s.name) +
                             ": the sheave must sit above the anchor and the carriage point");
        l.chains.push_back(s);
    }
    if (l.chains.empty()) throw InputError(o.where("chains") + ": a duplex lift hangs its carriage on chains");
    l.end_stop = readEndStop(o.getObject("end_stop"));
    l.stage_rollers = readRollers(o, "stage_rollers", l.stage, spec.mast.body);
    l.carriage_rollers = readRollers(o, "carriage_rollers", l.carriage, l.stage);
    if (const auto friction = o.findObject("roller_friction")) l.roller_friction = readRollerFriction(*friction);
    o.allow("source");
    o.allow("description");
    o.rejectUnknownKeys();
}

LiftStatics calcLiftStatics(const VehicleSpec& spec) {
    const MastLiftSpec& l = spec.mast.lift;
    LiftStatics s;
    s.carriedWeight_N = subtreeWeight_N(spec, l.carriage);
    s.stageWeight_N = subtreeWeight_N(spec, l.stage) - s.carriedWeight_N;
    s.chainTension_N = s.carriedWeight_N / static_cast<double>(l.chains.size());
    s.cylinderPush_N = (s.stageWeight_N + 2 * s.carriedWeight_N) / static_cast<double>(l.cylinders.size());
    s.pressure_Pa = s.cylinderPush_N / l.cylinder.piston_area_m2;
    s.chainStretch_m = s.chainTension_N * calcChainDesignLength_m(l.chains.front()) / l.chain_axial_stiffness_N;
    return s;
}

double calcChainDesignLength_m(const LiftChainSpec& c) {
    return calcDistance_m(c.anchor_m, c.sheave_m) + calcDistance_m(c.sheave_m, c.carriage_m);
}

LiftSlides calcStartSlides(const VehicleSpec& spec) {
    // Loaded, the carriage hangs the chains' stretch d below the stage's half of the lift:
    // height h = s + c with s - c = d (a chain's length grows with s and shrinks with c).
    const double d = calcLiftStatics(spec).chainStretch_m, h = spec.mast.lift.start_height_m;
    return {(h + d) / 2, (h - d) / 2};
}

VehicleSpec withLiftSlides(VehicleSpec spec) {
    const MastLiftSpec& l = spec.mast.lift;
    if (!l.runs()) return spec;
    for (const std::string* body : {&l.stage, &l.carriage}) {
        JointSpec* j = findJointHanging(spec, *body);
        j->type = JointType::Slider;
        j->axis = {0, 0, 1};
    }
    return spec;
}

VehicleSpec withTestLift(const VehicleSpec& vehicle, const TestDefinition& test, double recordStart_s) {
    VehicleSpec spec = vehicle;
    MastLiftSpec& l = spec.mast.lift;
    if (!test.lift.given) return spec;
    const std::string where = test.folder + "/test.json: lift";
    if (!l.present)
        throw InputError(where + ": the vehicle has no lift to run (" + spec.file +
                         ": mast.lift: a \"lift\" section in \"mast\")");
    l.model = LiftModel::Duplex;
    l.valve = {};
    for (double t : test.lift.valve_time_s) l.valve.time_s.push_back(t + recordStart_s);
    l.valve.command = test.lift.valve_command;
    // The carriage rises with the stage and in it, each by half.
    const double reach = 2 * std::min(l.stage_travel_m, l.carriage_travel_m);
    if (test.lift.start_height_m > reach)
        throw InputError(where + ".start_height_m: value " + formatNumber(test.lift.start_height_m) +
                         " m is beyond the lift's reach " + formatNumber(reach) + " m (" + spec.file +
                         ": mast.lift travels)");
    l.start_height_m = test.lift.start_height_m;
    return spec;
}

}  // namespace forkbench
