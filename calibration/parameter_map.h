#pragma once
/// The unknowns of a calibration bound to a vehicle: initial values read from the vehicle
/// file, bounds resolved, and the map between the physical values and the optimiser's
/// coordinates z (well conditioned: every coordinate is a relative change of order one):
///   log scale:    z = ln(x / x0)          x = x0 exp(z)
///   linear scale: z = (x - x0) / |x0|     x = x0 + |x0| z
/// Applying values follows the study's homologous rule: a hub term is written to the hub
/// bushing of every wheel station on its axle; contacts are per axle already.
#include "bench/vehicle_spec.h"
#include "calibration/calibration_spec.h"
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
    /// The term's rows in parameter_terms.h: surface and contact for kind "contact", hub
    /// for kind "hub" (the others null).
    const ContactSurface* surface = nullptr;
    const ContactTerm* contact = nullptr;
    const HubTerm* hub = nullptr;
};

class ParameterMap {
public:
    /// @throws InputError naming the spec file and field: a parameter the vehicle does not
    /// have (no such axle, no hub bushing on it), hub bushings of one axle that differ in
    /// the term, resolved bounds with lower > upper or not around the initial value,
    /// log scaling of a non-positive value.
    ParameterMap(const CalibrationSpec& spec, const VehicleSpec& vehicle);

    std::size_t size() const { return parameters_.size(); }
    const std::vector<BoundParameter>& parameters() const { return parameters_; }
    std::vector<std::string> names() const;

    std::vector<double> initialPhysical() const;
    std::vector<double> lowerZ() const;
    std::vector<double> upperZ() const;
    std::vector<double> toPhysical(const std::vector<double>& z) const;
    std::vector<double> toOptimiser(const std::vector<double>& physical) const;

    /// A copy of `base` with the values written in (and re-validated).
    VehicleSpec apply(const VehicleSpec& base, const std::vector<double>& physical) const;
    /// Writes the values into a vehicle file's JSON (subsystem sections already inlined).
    void applyToJson(nlohmann::json& vehicle, const std::vector<double>& physical) const;

private:
    std::vector<BoundParameter> parameters_;
};

}  // namespace forkbench
