#pragma once
/// Linearised modes about the static equilibrium.
///
/// Simbody has no modal tool: the state derivative f(x) = [qdot; udot] is central-
/// differenced about the equilibrium in x = [elastic q; free u] (coordinates.h), the
/// eigenproblem of A = df/dx is solved with Eigen, and each mode below the cut-off is
/// described by the vertical motion of the hub sensors and the chassis' heave, roll and
/// pitch. Labels come from the shape alone: bounce (front and rear hubs in phase), pitch
/// (front against rear), roll (left against right), exactly one each; the rest "other".
/// A label's score is the share of the hub motion in its pattern times the share of the
/// mode's kinetic energy in the whole truck's matching rigid motion (heave, pitch, roll
/// about its centre of mass), counted only where the rigid plane fitted through the hubs
/// moves the same way as the chassis. The rigid motion is the M-orthogonal projection of the
/// mode's velocities onto the chassis' six free ones (every other joint locked): the rigid
/// twist with the mode's momentum. So a light local mode (rear axle swing, hub hop) holds
/// little of it, a chassis bending mode pitches the chassis against its hubs, and a load
/// bouncing on the lift's columns against the truck cancels its momentum: none of them can
/// take a body-mode label, while a raised load that rolls or pitches with the truck counts
/// in its rigid motion. A tilting mast adds the output "mast_tilt" (its pivot angle) and the
/// label "mast_tilt": the mode, at any frequency, in which the mast's rotation about its pivot
/// holds the largest share of the kinetic energy, if that share is at least half (its
/// subtree inertia about the pin, M_uu of the pin's mobility, times the tilt amplitude
/// squared at unit modal mass). A mast with a lateral sway (mast.lateral) adds the output
/// "mast_lateral" (its sway angle about the fore-aft axis through the pivot) and the label
/// "mast_lateral", chosen the same way from the sway's share. A running lift adds the outputs "lift_stage" and
/// "lift_carriage" (the slides) and the label "mast_lift": the lowest unlabelled mode with at
/// least half its kinetic energy in the two slides (their 2 x 2 block of the mass matrix), the
/// stage and carriage bouncing on the lift cylinders' columns (above it the chains' own mode,
/// stage against carriage, is the slides' too).
#include <map>
#include <string>
#include <vector>

namespace SimTK {
class State;
}

namespace forkbench {

class ForkliftModel;

struct Mode {
    std::string label;  ///< "bounce", "pitch", "roll", "mast_tilt", "mast_lateral", "mast_lift" or "other"
    double frequency_hz = 0;            ///< damped: |Im(lambda)| / 2 pi
    double undamped_hz = 0;             ///< |lambda| / 2 pi
    double damping_ratio = 0;           ///< -Re(lambda) / |lambda|
    /// Real shape after phase alignment, scaled so the largest hub entry is 1:
    /// "<sensor>_z" for each hub sensor, "chassis_z", "chassis_roll", "chassis_pitch".
    std::map<std::string, double> shape;
};

/// Plain linear model, no Simbody or Eigen types (the two must not meet in one file).
struct LinearisedModel {
    int size = 0;                       ///< n = number of positions + velocities
    int positions = 0;                  ///< the first `positions` states are q's
    std::vector<double> A;              ///< n x n, row-major
    std::vector<double> massMatrix;     ///< velocities x velocities, row-major
    std::vector<std::string> outputNames;
    std::vector<double> outputs;        ///< outputs x positions (dy/dq), row-major
    std::vector<std::string> hubOutputs;   ///< names of the hub "<sensor>_z" outputs
    std::vector<int> hubFront;             ///< +1 front axle, -1 rear, per hub output
    std::vector<int> hubLeft;              ///< +1 left, -1 right, per hub output
    std::vector<double> hubX, hubY;        ///< hub sensor positions at rest (Ground) [m]
    /// The whole truck as one rigid body moving with the chassis (every joint locked), to
    /// weigh a mode's heave, roll and pitch: the first of the chassis' six free velocities
    /// (angular, then its origin's linear, both in Ground) in the velocity block (-1: the
    /// chassis is held), the truck's mass, its COM from the chassis' mobilizer origin (Ground)
    /// and its central roll and pitch inertias {kg, m x3, kg m^2 x2}.
    int chassisVelocity = -1;
    double truckMass = 0;
    double truckCentreOffset[3] = {0, 0, 0};
    double truckRollInertia = 0, truckPitchInertia = 0;
    /// A tilting mast: the index of its "mast_tilt" output (-1: none) and the inertia about
    /// its pin of everything it carries [kg m^2].
    int mastTiltOutput = -1;
    double mastTiltInertia = 0;
    /// A mast with a lateral sway: its "mast_lateral" output (-1: none) and the inertia about
    /// the fore-aft axis through the pivot [kg m^2].
    int mastLateralOutput = -1;
    double mastLateralInertia = 0;
    /// A running lift: the index of its "lift_stage" output ("lift_carriage" follows, then a
    /// triplex's "lift_middle"; -1: none) and the slides' mass-matrix block in that order.
    int liftOutput = -1;
    int liftSlides = 0;                 ///< 2, a triplex 3 ("lift_middle" after the carriage)
    std::vector<double> liftMass;       ///< liftSlides x liftSlides, row-major
};

/// @param state the static equilibrium (realized or not).
LinearisedModel linearise(const ForkliftModel& model, const SimTK::State& equilibrium);

/// Eigen-decomposition and labelling; modes sorted by frequency, oscillating pairs only:
/// those with frequency_hz below `maxFrequency_hz`, and a labelled mast mode above it.
std::vector<Mode> calcModes(const LinearisedModel& linear, double maxFrequency_hz = 30.0);

}  // namespace forkbench
