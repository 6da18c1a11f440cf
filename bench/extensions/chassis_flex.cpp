// chassis_flex: a flexible chassis, lumped into its first vertical bending mode. The
// chassis is cut at a section between the axles into a front and a rear body joined by
// a pin about y with a rotational spring-damper (the study suspects chassis flexibility
// behind the high-frequency vibration it could not reproduce after the first impact).
#include "bench/extensions/catalogue.h"

#include "bench/mass_balance.h"
#include "common/errors.h"
#include "common/number_format.h"

#include <cmath>

namespace forkbench::extensions {
namespace {

/// Splits a box part along x at `cut`: the piece with x < cut (rear) and the rest.
void splitBox(const SolidPart& box, double cut, std::vector<SolidPart>& front, std::vector<SolidPart>& rear) {
    const double x0 = box.center_m[0] - box.size_m[0] / 2, x1 = box.center_m[0] + box.size_m[0] / 2;
    if (box.shape != PartShape::Box || cut <= x0 || cut >= x1) {
        (box.center_m[0] < cut ? rear : front).push_back(box);
        return;
    }
    SolidPart r = box, f = box;
    r.size_m[0] = cut - x0;
    r.center_m[0] = (x0 + cut) / 2;
    r.mass_kg = box.mass_kg * r.size_m[0] / box.size_m[0];
    f.size_m[0] = x1 - cut;
    f.center_m[0] = (cut + x1) / 2;
    f.mass_kg = box.mass_kg - r.mass_kg;
    r.name += "_rear";
    f.name += "_front";
    rear.push_back(r);
    front.push_back(f);
}

MassProperties massOf(const std::vector<SolidPart>& parts) {
    std::vector<MassProperties> pieces;
    for (const auto& p : parts) pieces.push_back(calcSolidMassProperties(p));
    return combineMassProperties(pieces);
}

/// The chassis cut at mid-wheelbase: its parts (inertia scales realised in them first)
/// on either side of the cut.
struct ChassisHalves {
    double cut_m = 0;
    std::vector<SolidPart> front, rear;
};

ChassisHalves splitChassis(const VehicleSpec& spec, const std::string& id) {
    BodySpec chassis = spec.body("chassis");
    if (chassis.parts.empty())
        throw InputError(spec.file + ": extension " + id + " needs the chassis given as parts to split its mass");
    // A scaled inertia (a calibration's unknown) is a stretch of the mass distribution:
    // realised in the parts, it splits between the halves like the parts themselves.
    stretchPartsToScales(chassis, spec.file + ": extension " + id + ": chassis");
    ChassisHalves h;
    h.cut_m = -spec.wheelbase_m() / 2;  // mid-wheelbase, vehicle frame
    for (const auto& p : chassis.parts) splitBox(p, h.cut_m, h.front, h.rear);
    if (h.front.empty() || h.rear.empty())
        throw InputError(spec.file + ": extension " + id + ": the chassis parts do not span mid-wheelbase");
    return h;
}

/// A half's pitch inertia about the hinge at (cut, z).
double pitchInertiaAbout(const MassProperties& m, double x, double z) {
    const double dx = m.com_m[0] - x, dz = m.com_m[2] - z;
    return m.inertia_kgm2[1][1] + m.mass_kg * (dx * dx + dz * dz);
}

class ChassisFlex : public ModelExtension {
public:
    std::string id() const override { return "chassis_flex"; }
    std::string description() const override {
        return "a flexible chassis: its first vertical bending mode, lumped at mid-wheelbase";
    }
    std::vector<ExtensionParameter> parameters() const override {
        return {{"bending_stiffness_N_m_per_rad", 5e7, 1e6, 1e10, true, "rotational stiffness of the lumped bending joint"},
                {"bending_damping_N_m_s_per_rad", 5e4, 1e2, 1e7, true, "its damping"}};
    }
    std::map<std::string, double> neutralValues(const VehicleSpec&) const override {
        // Bending far above the record's band, and damped: undamped, a 1e10 N m/rad joint
        // between two chassis halves rings near 160 Hz, inside it.
        return {{"bending_stiffness_N_m_per_rad", 1e10}, {"bending_damping_N_m_s_per_rad", 1e7}};
    }
    ExtensionSignature signature(const VehicleSpec& base, const TestDefinition& test) const override {
        // The lumped bending mode: the two halves rock about the hinge against each other,
        // f = sqrt(k / J) / 2 pi with J = J_f J_r / (J_f + J_r), their pitch inertias about
        // it (what hangs on them left out: it raises J, so the band's lower edge is an upper
        // bound of the softest mode). The bending line shows on the chassis and across the
        // rear axle, and rings through the record after the first impact.
        const ChassisHalves h = splitChassis(base, id());
        const MassProperties f = massOf(h.front), r = massOf(h.rear);
        const double z = r.com_m[2];
        const double Jf = pitchInertiaAbout(f, h.cut_m, z), Jr = pitchInertiaAbout(r, h.cut_m, z);
        const double J = Jf * Jr / (Jf + Jr);
        const ExtensionParameter k = parameters()[0];
        ExtensionSignature s;
        s.channels = sensorChannels(test.chassis_sensor, true, false);
        for (const std::string& c : hubChannels(test, HubAxle::Rear, true, false)) s.channels.push_back(c);
        s.windows = {{SignatureAnchor::FrontImpact, 0.02, 0.0, true}};
        const double fUpper = contactFrequency_hz(k.upper, J);
        s.low_hz = contactFrequency_hz(k.lower, J);
        s.high_hz = std::min(fUpper, test.lowpass_hz > 0 ? test.lowpass_hz : INFINITY);
        s.effectParameters = {"bending_stiffness_N_m_per_rad"};
        s.why = "the chassis halves (" + formatSignificant(Jf, 3) + " and " + formatSignificant(Jr, 3) +
                " kg m^2 in pitch about the mid-wheelbase hinge, reduced " + formatSignificant(J, 3) +
                " kg m^2) on a bending stiffness of " + formatSignificant(k.lower, 2) + " to " +
                formatSignificant(k.upper, 2) + " N m/rad: a bending line at " + formatSignificant(s.low_hz, 3) +
                " to " + formatSignificant(fUpper, 3) +
                " Hz on the chassis and the rear hubs, from the first impact to the window's end";
        return s;
    }
    void apply(VehicleSpec& spec, const std::map<std::string, double>& v) const override {
        const ChassisHalves halves = splitChassis(spec, id());
        const double cut = halves.cut_m;
        const std::vector<SolidPart>& front = halves.front;
        const std::vector<SolidPart>& rear = halves.rear;
        BodySpec& chassis = spec.updBody("chassis");
        chassis.Ixx_scale = chassis.Iyy_scale = 1.0;  // realised in the parts
        chassis.parts = front;
        chassis.mass = massOf(front);
        BodySpec rearBody;
        rearBody.name = "chassis_rear";
        rearBody.mass = massOf(rear);
        rearBody.parts = rear;
        const double z = rearBody.mass.com_m[2];
        // Whatever hangs on the chassis behind the cut now hangs on its rear part.
        for (auto& j : spec.joints)
            if (j.parent == "chassis" && j.location_m[0] < cut) j.parent = "chassis_rear";
        for (auto& b : spec.bushings)
            if (b.parent == "chassis" && b.location_m[0] < cut) b.parent = "chassis_rear";
        for (auto& s : spec.sensors)
            if (s.body == "chassis" && s.location_m[0] < cut) s.body = "chassis_rear";
        spec.bodies.push_back(rearBody);
        JointSpec bend;
        bend.name = "chassis_bending";
        bend.type = JointType::Pin;
        bend.parent = "chassis";
        bend.child = "chassis_rear";
        bend.location_m = {cut, 0.0, z};
        bend.axis = {0, 1, 0};
        spec.joints.push_back(bend);
        BushingSpec spring;
        spring.name = "chassis_bending_spring";
        spring.parent = "chassis";
        spring.child = "chassis_rear";
        spring.location_m = bend.location_m;
        spring.law.stiffness_rotation_N_m_per_rad = {0, v.at("bending_stiffness_N_m_per_rad"), 0};
        spring.law.damping_rotation_N_m_s_per_rad = {0, v.at("bending_damping_N_m_s_per_rad"), 0};
        spec.bushings.push_back(spring);
    }
};

}  // namespace
std::unique_ptr<ModelExtension> makeChassisFlex() { return std::make_unique<ChassisFlex>(); }
}  // namespace forkbench::extensions
