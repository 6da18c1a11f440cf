// The mass balance: the two solved part masses that hold the weighed total and COM x, and
// the bodies' mass properties rebuilt from their parts with their inertia scales.
#include "bench/mass_balance.h"

#include "bench/vehicle_spec_readers.h"
#include "common/errors.h"
#include "common/message_text.h"

#include <array>
#include <cmath>
#include <sstream>

namespace forkbench {

namespace {

/// Closer than this the two solved parts cannot be told apart by a first moment: a
/// millimetre of COM error would move a tenth of the total mass between them.
constexpr double kMinSolvedPartSpacing_m = 0.01;

/// Axle loads that do not add up to the total within this fraction are two different
/// weighings, not round-off.
constexpr double kAxleLoadSumTolerance = 1e-4;

/// Central second moments S = sum m r r^T from an inertia about the COM: S = tr(I)/2 E - I.
Mat3d secondMoments(const Mat3d& I) {
    const double half = 0.5 * (I[0][0] + I[1][1] + I[2][2]);
    Mat3d S{};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) S[i][j] = (i == j ? half : 0.0) - I[i][j];
    return S;
}

/// The inertia of second moments S: I = tr(S) E - S.
Mat3d inertiaOf(const Mat3d& S) {
    const double trace = S[0][0] + S[1][1] + S[2][2];
    Mat3d I{};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) I[i][j] = (i == j ? trace : 0.0) - S[i][j];
    return I;
}

const char* scaleName(int axis) { return axis == 0 ? "Ixx_scale" : "Iyy_scale"; }

double axleX_m(const VehicleSpec& spec, const std::string& axle) {
    double x = 0;
    int n = 0;
    for (const auto& s : spec.stations)
        if (s.axle == axle) {
            x += spec.wheelCentre_m(s)[0];
            ++n;
        }
    return n ? x / n : 0.0;
}

/// The part `ref` names in the spec's bodies, or an InputError naming the field.
SolidPart& findSolvedPart(VehicleSpec& spec, const PartRef& ref, const std::string& field) {
    BodySpec* body = nullptr;
    for (auto& b : spec.bodies)
        if (b.name == ref.body) body = &b;
    if (!body) throw InputError(field + ": no body " + quoteForMessage(ref.body));
    SolidPart* found = nullptr;
    int matches = 0;
    for (auto& p : body->parts)
        if (p.name == ref.part) {
            found = &p;
            ++matches;
        }
    if (matches == 0)
        throw InputError(field + ": body " + quoteForMessage(ref.body) + " has no part \"" + ref.part +
                         "\" (a solved mass must be one of a body's parts)");
    if (matches > 1)
        throw InputError(field + ": body " + quoteForMessage(ref.body) + " has " + std::to_string(matches) + " parts named \"" +
                         ref.part + "\": a solved part needs a unique name");
    return *found;
}

void solveMassBalance(VehicleSpec& spec) {
    const MassBalanceSpec& mb = *spec.mass_balance;
    const std::string where = spec.file + ": mass_balance";
    SolidPart& a = findSolvedPart(spec, mb.solved_parts[0], where + ".solved_parts[0]");
    SolidPart& b = findSolvedPart(spec, mb.solved_parts[1], where + ".solved_parts[1]");
    double m0 = 0, q0 = 0;  // mass and first moment in x of everything else
    for (const auto& body : spec.bodies) {
        if (body.parts.empty()) {
            m0 += body.explicit_mass.mass_kg;
            q0 += body.explicit_mass.mass_kg * body.explicit_mass.com_m[0];
        }
        for (const auto& p : body.parts) {
            if (&p == &a || &p == &b) continue;
            m0 += p.mass_kg;
            q0 += p.mass_kg * p.center_m[0];
        }
    }
    const std::string na = mb.solved_parts[0].body + "/" + mb.solved_parts[0].part;
    const std::string nb = mb.solved_parts[1].body + "/" + mb.solved_parts[1].part;
    const double xa = a.center_m[0], xb = b.center_m[0];
    std::ostringstream msg;
    if (!(std::fabs(xa - xb) >= kMinSolvedPartSpacing_m)) {
        msg << where << ".solved_parts: " << na << " (x = " << xa << " m) and " << nb << " (x = " << xb
            << " m) must lie at least " << kMinSolvedPartSpacing_m
            << " m apart in x: the first moment cannot share the mass between them otherwise";
        throw InputError(msg.str());
    }
    const double xG = heldComX_m(spec);
    const double mRest = mb.total_mass_kg - m0;
    const double qRest = mb.total_mass_kg * xG - q0;
    const double mb_ = (qRest - xa * mRest) / (xb - xa);
    const double ma = mRest - mb_;
    if (!(ma > 0) || !(mb_ > 0)) {
        msg << where << ": the solved masses " << na << " = " << ma << " kg and " << nb << " = " << mb_
            << " kg must both be greater than zero (held: total " << mb.total_mass_kg << " kg, COM x " << xG
            << " m; the other parts: " << m0 << " kg, first moment " << q0 << " kg m; the solved parts at x = " << xa
            << " and " << xb << " m)";
        throw InputError(msg.str());
    }
    setPartMass(a, ma);
    setPartMass(b, mb_);
}

}  // namespace

void setPartMass(SolidPart& part, double mass_kg) {
    if (part.shape == PartShape::Mesh) {
        const double ratio = mass_kg / part.mass_kg;
        for (auto& row : part.mesh_inertia_kgm2)
            for (double& v : row) v *= ratio;
    }
    part.mass_kg = mass_kg;
}

double inertiaScaleLimit(const MassProperties& assembled, int axis) {
    const Mat3d S = secondMoments(assembled.inertia_kgm2);
    return S[2][2] / assembled.inertia_kgm2[axis][axis];
}

namespace {

/// The stretch factors (x, y, 1) that scale a body's central Iyy and Ixx by the given
/// factors while keeping Izz's share S_zz. @throws InputError below a scale's limit.
std::array<double, 3> inertiaStretch(const MassProperties& assembled, double Ixx_scale, double Iyy_scale) {
    const Mat3d& I = assembled.inertia_kgm2;
    const Mat3d S = secondMoments(I);
    const double scales[2] = {Ixx_scale, Iyy_scale};
    for (int axis = 0; axis < 2; ++axis) {
        const double limit = inertiaScaleLimit(assembled, axis);
        if (!(scales[axis] >= limit)) {
            std::ostringstream msg;
            msg << scaleName(axis) << " " << scales[axis] << " is below its limit " << limit << " (= S_zz / "
                << (axis == 0 ? "Ixx" : "Iyy") << " = " << S[2][2] << " / " << I[axis][axis]
                << " kg m^2: the body's mass would already lie in the plane " << (axis == 0 ? "y" : "x")
                << " = const through its COM)";
            throw InputError(msg.str());
        }
    }
    const double Sxx = Iyy_scale * I[1][1] - S[2][2];  // stretch along x sets Iyy
    const double Syy = Ixx_scale * I[0][0] - S[2][2];  // stretch along y sets Ixx
    return {S[0][0] > 0 ? std::sqrt(Sxx / S[0][0]) : 1.0, S[1][1] > 0 ? std::sqrt(Syy / S[1][1]) : 1.0, 1.0};
}

/// Second moments stretched by k: S_ij scales by k_i k_j.
Mat3d stretchedSecondMoments(const Mat3d& S, const std::array<double, 3>& k) {
    Mat3d Sn = S;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) Sn[i][j] = k[i] * k[j] * S[i][j];
    return Sn;
}

}  // namespace

MassProperties scaleCentralInertia(const MassProperties& assembled, double Ixx_scale, double Iyy_scale) {
    if (Ixx_scale == 1.0 && Iyy_scale == 1.0) return assembled;  // bit for bit the parts' sum
    const std::array<double, 3> k = inertiaStretch(assembled, Ixx_scale, Iyy_scale);
    Mat3d Sn = stretchedSecondMoments(secondMoments(assembled.inertia_kgm2), k);
    // The diagonal exactly as the scales ask (the stretch's square root and square aside).
    const Mat3d& I = assembled.inertia_kgm2;
    const Mat3d S = secondMoments(I);
    Sn[0][0] = Iyy_scale * I[1][1] - S[2][2];
    Sn[1][1] = Ixx_scale * I[0][0] - S[2][2];
    MassProperties out = assembled;
    out.inertia_kgm2 = inertiaOf(Sn);
    return out;
}

void stretchPartsToScales(BodySpec& body, const std::string& where) {
    if ((body.Ixx_scale == 1.0 && body.Iyy_scale == 1.0) || body.parts.empty()) return;
    std::vector<MassProperties> pieces;
    for (const auto& p : body.parts) pieces.push_back(calcSolidMassProperties(p));
    const MassProperties whole = combineMassProperties(pieces);
    std::array<double, 3> k{};
    try {
        k = inertiaStretch(whole, body.Ixx_scale, body.Iyy_scale);
    } catch (const InputError& e) {
        throw InputError(where + ": " + e.what());
    }
    for (std::size_t n = 0; n < body.parts.size(); ++n) {
        SolidPart& part = body.parts[n];
        const MassProperties own = pieces[n];
        for (int i = 0; i < 3; ++i) part.center_m[i] = whole.com_m[i] + k[i] * (own.com_m[i] - whole.com_m[i]);
        if (part.shape == PartShape::Box) {
            for (int i = 0; i < 3; ++i) part.size_m[i] *= k[i];
        } else if (part.shape != PartShape::Point) {
            part.shape = PartShape::Mesh;  // its stretched inertia about its COM, no longer a named solid
            part.mesh_inertia_kgm2 = inertiaOf(stretchedSecondMoments(secondMoments(own.inertia_kgm2), k));
        }
    }
    body.Ixx_scale = body.Iyy_scale = 1.0;
    assembleBodyMass(body, where);
}

void assembleBodyMass(BodySpec& body, const std::string& where) {
    MassProperties base = body.explicit_mass;
    if (!body.parts.empty()) {
        std::vector<MassProperties> pieces;
        for (const auto& p : body.parts) pieces.push_back(calcSolidMassProperties(p));
        base = combineMassProperties(pieces);
    }
    try {
        body.mass = scaleCentralInertia(base, body.Ixx_scale, body.Iyy_scale);
    } catch (const InputError& e) {
        throw InputError(where + ": " + e.what());
    }
    const std::string why = checkInertiaPhysical(body.mass.inertia_kgm2);
    if (!why.empty()) throw InputError(where + ": " + why);
}

double heldComX_m(const VehicleSpec& spec) {
    const MassBalanceSpec& mb = *spec.mass_balance;
    if (!mb.from_axle_loads) return mb.com_x_m;
    return (mb.front_axle_kg * axleX_m(spec, "front") + mb.rear_axle_kg * axleX_m(spec, "rear")) /
           (mb.front_axle_kg + mb.rear_axle_kg);
}

void updateMassProperties(VehicleSpec& spec) {
    if (spec.mass_balance) solveMassBalance(spec);
    for (auto& b : spec.bodies) assembleBodyMass(b, spec.file + ": bodies " + quoteForMessage(b.name));
}

MassBalanceSpec readMassBalance(const JsonObject& o) {
    MassBalanceSpec m;
    m.total_mass_kg = o.getNumber("total_mass_kg", 1e-3, 1e7);
    const bool axle = o.has("axle_loads_kg"), com = o.has("com_x_m");
    if (axle == com)
        throw InputError(o.where() + ": give exactly one of \"axle_loads_kg\" (the weighed front and rear loads) and "
                                     "\"com_x_m\" (a documented COM x)");
    m.from_axle_loads = axle;
    if (axle) {
        const JsonObject loads = o.getObject("axle_loads_kg");
        m.front_axle_kg = loads.getNumber("front", 1e-3, 1e7);
        m.rear_axle_kg = loads.getNumber("rear", 1e-3, 1e7);
        loads.rejectUnknownKeys();
        const double sum = m.front_axle_kg + m.rear_axle_kg;
        if (std::fabs(sum - m.total_mass_kg) > kAxleLoadSumTolerance * m.total_mass_kg) {
            std::ostringstream msg;
            msg << o.where("axle_loads_kg") << ": front + rear = " << sum << " kg differs from total_mass_kg "
                << m.total_mass_kg << " kg (expected equal within " << 100 * kAxleLoadSumTolerance << " %)";
            throw InputError(msg.str());
        }
    } else {
        m.com_x_m = o.getNumber("com_x_m", -100.0, 100.0);
    }
    const std::vector<std::string> solved = o.getStringArray("solved_parts");
    if (solved.size() != 2)
        throw InputError(o.where("solved_parts") + ": expected two parts \"<body>/<part>\", got " +
                         std::to_string(solved.size()));
    for (std::size_t i = 0; i < 2; ++i) {
        const std::size_t slash = solved[i].find('/');
        if (slash == std::string::npos || slash == 0 || slash + 1 == solved[i].size() ||
            solved[i].find('/', slash + 1) != std::string::npos)
            throw InputError(o.where("solved_parts") + "[" + std::to_string(i) + "]: \"" + solved[i] +
                             "\": expected \"<body>/<part>\"");
        m.solved_parts[i] = {solved[i].substr(0, slash), solved[i].substr(slash + 1)};
    }
    if (solved[0] == solved[1])
        throw InputError(o.where("solved_parts") + ": " + quoteForMessage(solved[0]) + " is named twice: two different parts are solved");
    o.allow("source");
    o.allow("description");
    o.rejectUnknownKeys();
    return m;
}

}  // namespace forkbench
