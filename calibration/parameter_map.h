#pragma once
/// The unknowns of a calibration bound to a vehicle: initial values read from the vehicle
/// file, bounds resolved, and the map between the physical values and the optimiser's
/// coordinates z (well conditioned: every coordinate is a relative change of order one):
///   log scale:    z = ln(x / x0)          x = x0 exp(z)
///   linear scale: z = (x - x0) / |x0|     x = x0 + |x0| z
/// (ParameterCoordinate below with LinearScaling::RelativeToOrigin and unit 1; the
/// diagnosis scales its coordinates otherwise with the same code, diagnosis_candidate.h).
/// A position (mass.<body>.<part>.<x|z>) is always scaled by a quarter of its bound range
/// (LinearScaling::QuarterRange): its value may be 0, and a relative change of a coordinate
/// means nothing.
/// Applying values follows the study's homologous rule: a hub term is written to the hub
/// bushing of every wheel station on its axle; contacts are per axle already. Mass terms
/// move parts or scale inertias, and then the vehicle's mass balance is solved again
/// (bench/mass_balance.h) so the weighed total and COM x hold for every parameter set.
#include "bench/vehicle_spec.h"
#include "calibration/calibration_spec.h"
#include "calibration/parameter_coordinate.h"
#include "calibration/parameter_terms.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace forkbench {

struct BoundParameter {
    std::string name;
    ParameterName parts;
    ParameterScale scale = ParameterScale::Log;
    double initial = 0;            ///< from the vehicle file
    double lower = 0, upper = 0;   ///< physical bounds
    std::string unit;              ///< e.g. "N/m^m", "N s/m", "N/m"
    /// The term's rows in parameter_terms.h: surface and contact for kind "contact" (an
    /// alias resolved to the row of the contact's normal law), hub for kind "hub", mass for
    /// kind "mass" (the others null).
    const ContactSurface* surface = nullptr;
    const ContactTerm* contact = nullptr;
    const HubTerm* hub = nullptr;
    const MassTerm* mass = nullptr;
};

/// A parameter (a calibration spec's name, calibration_spec.h) and the value to give it.
struct NamedValue {
    std::string name;
    double value = 0;
};

/// A copy of `base` with these values written in by the rules of ParameterMap::apply (the
/// homologous hub rule, the mass balance solved again), without bounds: a campaign's
/// overrides. @throws InputError quoting `where` and the parameter's name: a name the
/// vehicle does not have, a value that is not finite, a negative stiffness or damping, a
/// non-positive inertia factor, a mass set the balance cannot hold.
VehicleSpec applyParameterValues(const VehicleSpec& base, const std::vector<NamedValue>& values,
                                 const std::string& where);

class ParameterMap {
public:
    /// @throws InputError naming the spec file and field: a parameter the vehicle does not
    /// have (no such axle, no hub bushing on it, no such body or part), a contact term of a
    /// law the contact does not use, hub bushings of one axle that differ in the term,
    /// resolved bounds with lower > upper or not around the initial value, log scaling of a
    /// non-positive value, a position with an empty range, mass bounds whose corners the
    /// mass balance cannot hold (a solved mass <= 0, an inertia scale below its limit).
    ParameterMap(const CalibrationSpec& spec, const VehicleSpec& vehicle);

    std::size_t size() const { return parameters_.size(); }
    const std::vector<BoundParameter>& parameters() const { return parameters_; }
    std::vector<std::string> names() const;

    std::vector<double> initialPhysical() const;
    std::vector<double> lowerZ() const;
    std::vector<double> upperZ() const;
    std::vector<double> toPhysical(const std::vector<double>& z) const;
    std::vector<double> toOptimiser(const std::vector<double>& physical) const;

    /// The parameters' coordinates around `origin` (physical values, one per parameter)
    /// with another scaling; the map's own are coordinates(initialPhysical(),
    /// LinearScaling::RelativeToOrigin, 1).
    std::vector<ParameterCoordinate> coordinates(const std::vector<double>& origin, LinearScaling linear,
                                                 double unit) const;

    /// A copy of `base` with the values written in, the mass balance solved again if a mass
    /// term is among them, and re-validated.
    /// @throws InputError naming the mass parameters' values for a set the balance cannot hold.
    VehicleSpec apply(const VehicleSpec& base, const std::vector<double>& physical) const;
    /// Writes the values into a vehicle file's JSON (subsystem sections already inlined) of
    /// the vehicle the map was built for, with the masses the balance solves for them, so
    /// the file reads back to apply(vehicle, physical).
    void applyToJson(nlohmann::json& vehicle, const std::vector<double>& physical) const;

private:
    std::vector<BoundParameter> parameters_;
    std::vector<ParameterCoordinate> coordinates_;
    VehicleSpec vehicle_;  ///< the vehicle the map was built for (applyToJson's solved masses)
};

}  // namespace forkbench
