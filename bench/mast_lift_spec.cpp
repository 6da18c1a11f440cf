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

/// The chains of one set: each from its anchor up over the sheave and down to the hung body,
/// both strands hanging from the sheave over the whole travel: the sheave's slide at its
/// bottom still above the anchor, the hung body at its top still below the sheave.
std::vector<LiftChainSpec> readChains(const JsonObject& o, const std::string& key, const std::string& endKey,
                                      double sheaveBottom_m, double endTop_m) {
    std::vector<LiftChainSpec> chains;
    for (const JsonObject& c : o.getObjectArray(key)) {
        LiftChainSpec s;
        s.name = c.getString("name");
        s.anchor_m = c.getVec3("anchor_m");
        s.sheave_m = c.getVec3("sheave_m");
        s.end_m = c.getVec3(endKey);
        c.rejectUnknownKeys();
        if (!(s.sheave_m[2] + sheaveBottom_m > s.anchor_m[2] && s.sheave_m[2] - endTop_m > s.end_m[2]))
            throw InputError(o.where(key) + "[" + std::to_string(chains.size()) + "] " + quoteForMessage(s.name) +
                             ": the sheave must stay above the anchor and the " + endKey +
                             " point over the slides' travel");
        chains.push_back(s);
    }
    if (chains.empty()) throw InputError(o.where(key) + ": a running lift hangs its stages on chains");
    return chains;
}

}  // namespace

double MastLiftSpec::reach_m() const {
    const double driven = triplex() ? std::min(middle.travel_m, stage_travel_m) : stage_travel_m;
    return liftRatio() * std::min(driven, carriage_travel_m);
}

void readMastLiftSpec(const JsonObject& o, VehicleSpec& spec) {
    MastLiftSpec& l = spec.mast.lift;
    l.present = true;
    const std::string model = o.getChoice("model", {"fixed", "duplex", "triplex"}, "fixed");
    const auto middle = o.findObject("middle_stage");
    l.layout = middle ? LiftModel::Triplex : LiftModel::Duplex;
    if (model == "duplex" && middle)
        throw InputError(o.where("model") + ": \"duplex\" with a middle_stage; a middle stage makes it \"triplex\"");
    if (model == "triplex" && !middle)
        throw InputError(o.where("model") + ": \"triplex\" needs its middle_stage (mast.lift.middle_stage)");
    l.model = model == "fixed" ? LiftModel::Fixed : l.layout;
    l.stage = o.getString("stage", "inner_mast");
    l.carriage = o.getString("carriage", "carriage");
    if (middle) {
        l.middle.body = middle->getString("body");
        requireHungOn(spec, l.middle.body, spec.mast.body, middle->where("body"));
        const std::array<double, 2> travel = readTravel(*middle, "travel_m");
        l.middle.bottom_m = travel[0];
        l.middle.travel_m = travel[1];
        l.middle.rollers = readRollers(*middle, "rollers", l.middle.body, spec.mast.body);
    }
    requireHungOn(spec, l.stage, l.stageGuide(spec.mast.body), o.where("stage"));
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
        const double bottom = l.triplex() ? l.middle.bottom_m : l.stage_bottom_m;
        const double top = l.triplex() ? l.middle.travel_m : l.stage_travel_m;
        const double low = L + bottom - l.cylinder.retracted_length_m;
        const double high = L + top - l.cylinder.retracted_length_m;
        if (low < 0 || high > stroke)
            throw InputError(where + ": over the driven stage's travel it would extend from " + formatSignificant(low, 4) +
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
    l.chains = readChains(o, "chains", "carriage_m", l.stage_bottom_m, l.carriage_travel_m);
    if (middle) {
        l.middle.chains = readChains(*middle, "chains", "stage_m", l.middle.bottom_m, l.stage_travel_m);
        middle->allow("source");
        middle->rejectUnknownKeys();
    }
    l.end_stop = readEndStop(o.getObject("end_stop"));
    l.stage_rollers = readRollers(o, "stage_rollers", l.stage, l.stageGuide(spec.mast.body));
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
    s.chainStretch_m = s.chainTension_N * calcChainDesignLength_m(l.chains.front()) / l.chain_axial_stiffness_N;
    const double n = static_cast<double>(l.cylinders.size());
    if (l.triplex()) {
        // The inner stage hangs on its chains with the carriage's chains' sheave (2 W_c);
        // the middle stage takes its chains' sheave (2 T_s n_s) and is pulled up by the
        // carriage's chains' anchors (W_c): the push is W_m + 2 W_s + 3 W_c, the weights by
        // the rates they rise at (1, 2, 3) as virtual work has it.
        s.middleWeight_N = subtreeWeight_N(spec, l.middle.body) - s.stageWeight_N - s.carriedWeight_N;
        s.stageChainTension_N = (s.stageWeight_N + 2 * s.carriedWeight_N) / static_cast<double>(l.middle.chains.size());
        s.stageChainStretch_m =
            s.stageChainTension_N * calcChainDesignLength_m(l.middle.chains.front()) / l.chain_axial_stiffness_N;
        s.cylinderPush_N = (s.middleWeight_N + 2 * s.stageWeight_N + 3 * s.carriedWeight_N) / n;
    } else {
        s.cylinderPush_N = (s.stageWeight_N + 2 * s.carriedWeight_N) / n;
    }
    s.pressure_Pa = s.cylinderPush_N / l.cylinder.piston_area_m2;
    return s;
}

double calcChainDesignLength_m(const LiftChainSpec& c) {
    return calcDistance_m(c.anchor_m, c.sheave_m) + calcDistance_m(c.sheave_m, c.end_m);
}

LiftSlides calcStartSlides(const VehicleSpec& spec) {
    // A chain's length grows with its sheave's slide and shrinks with its hung body's: loaded
    // by d, the hung body slides d less than the sheave's. Duplex: h = s + c, s - c = d.
    // Triplex: s = m - d_s, c = s - d_c, h = m + s + c.
    const LiftStatics st = calcLiftStatics(spec);
    const double h = spec.mast.lift.start_height_m, d = st.chainStretch_m;
    if (!spec.mast.lift.triplex()) return {(h + d) / 2, (h - d) / 2, 0};
    const double m = (h + 2 * st.stageChainStretch_m + d) / 3;
    const double s = m - st.stageChainStretch_m;
    return {s, s - d, m};
}

VehicleSpec withLiftSlides(VehicleSpec spec) {
    const MastLiftSpec& l = spec.mast.lift;
    if (!l.runs()) return spec;
    for (const std::string* body : {&l.middle.body, &l.stage, &l.carriage}) {
        if (body->empty()) continue;  // no middle stage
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
    l.model = l.layout;
    l.valve = {};
    for (double t : test.lift.valve_time_s) l.valve.time_s.push_back(t + recordStart_s);
    l.valve.command = test.lift.valve_command;
    const double reach = l.reach_m();
    if (test.lift.start_height_m > reach)
        throw InputError(where + ".start_height_m: value " + formatNumber(test.lift.start_height_m) +
                         " m is beyond the lift's reach " + formatNumber(reach) + " m (" + spec.file +
                         ": mast.lift travels)");
    l.start_height_m = test.lift.start_height_m;
    return spec;
}

}  // namespace forkbench
