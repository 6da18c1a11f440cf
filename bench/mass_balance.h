#pragma once
/// The mass balance: the weighed total mass and its first moment along x (from the weighed
/// axle loads, or a documented COM x) held exactly by solving the masses of two named parts
/// given every other part. Two linear equations,
///     m_a + m_b           = M - M_0
///     m_a x_a + m_b x_b   = M x_G - Q_0
/// with M_0, Q_0 the mass and first moment of all other parts and x_a, x_b the solved parts'
/// COM x (which their mass does not move: a solid's COM is its centre, a mesh's its volume's
/// centroid). Axle loads put the COM at x_G = (F x_front + R x_rear) / (F + R), the axle x
/// being the mean x of that axle's wheel centres (the spin joints, as the wheelbase).
///
/// Then every body's mass properties are rebuilt from its parts and its inertia scales
/// (BodySpec::Ixx_scale, Iyy_scale) applied: a factor s on the central pitch inertia is
/// realised by stretching the body's mass distribution fore-aft about its COM. With the
/// central second moments S = sum m r r^T (S_xx = (Iyy + Izz - Ixx) / 2, ...), Iyy_scale sets
/// S_xx' = s Iyy - S_zz and keeps S_yy, S_zz; Ixx_scale sets S_yy' = s Ixx - S_zz. The
/// stretch factor k = sqrt(S_xx' / S_xx) of the x coordinates scales the products S_xy and
/// S_xz by k (a flat distribution, S_xx = 0, has S_xy = S_xz = 0 already). So Ixx stays
/// (Iyy) and the inertia stays that of a real body for every s >= S_zz / Iyy.
///
/// It runs when a vehicle is read (after its bodies, before its extensions) and whenever a
/// calibration writes mass parameters into a spec (calibration/parameter_map.h).
#include "bench/vehicle_spec.h"

namespace forkbench {

/// Mass properties of a solid part after its mass changed to `mass_kg`: a mesh's inertia
/// scales with its mass (same shape, another density).
void setPartMass(SolidPart& part, double mass_kg);

/// The smallest Iyy_scale (axis 1) or Ixx_scale (axis 0) a body's assembled mass allows:
/// S_zz / Iyy (S_zz / Ixx), where the body's mass has been squeezed onto the plane x = x_G
/// (y = y_G).
double inertiaScaleLimit(const MassProperties& assembled, int axis);

/// `assembled` with its central roll and pitch inertia scaled as above.
/// @throws InputError "Iyy_scale 0.3 is below its limit 0.41 (= S_zz / Iyy ...)" (no
/// file: callers prefix where it came from).
MassProperties scaleCentralInertia(const MassProperties& assembled, double Ixx_scale, double Iyy_scale);

/// A body's mass properties from its parts (or its explicit values) with its inertia scales.
/// @throws InputError prefixed by `where` for a scale below its limit or an unphysical result.
void assembleBodyMass(BodySpec& body, const std::string& where);

/// Realises a body's inertia scales in its parts: every part's offset from the body's COM
/// and its own second moments stretched by the factors scaleCentralInertia applies to the
/// whole (boxes keep their shape, stretched; other solids become "mesh" parts carrying
/// their stretched inertia), the scales reset to 1 and the mass reassembled. The body's
/// mass, COM and inertia stay what they were, so the parts can then be split between
/// bodies (chassis_flex). No-op for unscaled bodies. @throws InputError as
/// scaleCentralInertia, quoting `where`.
void stretchPartsToScales(BodySpec& body, const std::string& where);

/// The COM x the balance holds [m], vehicle frame.
double heldComX_m(const VehicleSpec& spec);

/// Solves the spec's mass balance (if it has one) and rebuilds every body's mass properties.
/// @throws InputError naming the vehicle file and the mass_balance field: a solved part the
/// bodies lack, two solved parts at the same x, a solved mass <= 0 (with the values).
void updateMassProperties(VehicleSpec& spec);

}  // namespace forkbench
