#pragma once
/// Factories of the catalogue's extensions (one file each) and the spec edits they share.
#include "bench/extensions/model_extension.h"

namespace forkbench::extensions {

std::unique_ptr<ModelExtension> makeBatteryRattle();
std::unique_ptr<ModelExtension> makeRearBacklash();
std::unique_ptr<ModelExtension> makeChassisFlex();
std::unique_ptr<ModelExtension> makeCarriageRebound();
std::unique_ptr<ModelExtension> makeTireProgressive();
std::unique_ptr<ModelExtension> makeCabinMountNonlinear();
std::unique_ptr<ModelExtension> makeObstacleEdge();
std::unique_ptr<ModelExtension> makeTyreLiftoff();

/// The joint whose child is `body`. @throws InputError naming the extension and body.
JointSpec& jointOf(VehicleSpec& spec, const std::string& body, const std::string& extension);

/// Replaces a rigid joint (weld or pin) by a free joint and a bushing with `law` at the
/// joint's location; the joint's load channels move to the bushing.
BushingSpec& freeJointWithBushing(VehicleSpec& spec, JointSpec& joint, const BushingLawSpec& law);

/// The mass of `body` and of every body hanging on it through joints and bushings (its
/// subtree away from the chassis), kg.
double assemblyMass_kg(const VehicleSpec& spec, const std::string& body);

/// Which axle's hub sensors (TestDefinition::front_sensors, rear_sensors).
enum class HubAxle { Front, Rear, Both };

/// The vertical and/or fore-aft channels of the test's hub sensors of `axle`, per sensor
/// vertical first.
std::vector<std::string> hubChannels(const TestDefinition& test, HubAxle axle, bool vertical, bool foreAft);

/// The vertical and/or fore-aft channel of one sensor; none for an empty name (a role the
/// test does not fill, e.g. no cabin sensor).
std::vector<std::string> sensorChannels(const std::string& sensor, bool vertical, bool foreAft);

/// A window at each impact, closing `ringing_s` after that axle's measured flight.
std::vector<SignatureWindow> bothImpacts(double before_s, double ringing_s);

/// The signature of an effect on the axles' flight (the tyre's load-deflection curve, its
/// lift-off): the hubs' vertical channels from each impact to 50 ms after that axle's
/// landing, below kKnockBandFloor_hz (the tyre hop modes lie under it).
ExtensionSignature flightSignature(const TestDefinition& test, std::vector<std::string> effectParameters,
                                   const std::string& what);

/// A knock's signature (kKnockBandFloor_hz, model_extension.h): the band from the contact's
/// stiffness bounds on `mass_kg`, the windows at both impacts, `what` naming the contact.
ExtensionSignature knockSignature(std::vector<std::string> channels, double kLower, double kUpper, double mass_kg,
                                  std::vector<std::string> effectParameters, const std::string& what);

}  // namespace forkbench::extensions
