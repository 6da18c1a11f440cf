#pragma once
/// What a load-case report asserts about its run, each from physics or the design, never
/// from the run itself: the tyre loads at rest carry the weight; a held lift's pressure is
/// the lifted weight over the piston area through the chain ratio; chains only pull; the
/// carriage moves twice the stage (chains over a sheave on the stage); an end stop only
/// absorbs work. And the one-sentence summary the title page opens with.
#include "reports/load_case_inputs.h"

#include <string>
#include <vector>

namespace forkbench {

struct LoadCaseCheck {
    std::string what;      ///< e.g. "lift pressure at rest = hand statics"
    std::string measured;  ///< the run's figure(s), formatted
    std::string expected;  ///< the physics or design value and the tolerance
    bool pass = false;
};

std::vector<LoadCaseCheck> checkLoadCase(const LoadCaseInputs& inputs);

/// Whether every check passed (the title page's box and the verdict line say so when not).
bool allChecksPass(const std::vector<LoadCaseCheck>& checks);

/// E.g. "Braking from 16.0 km/h with 4000 kg: stops after 4.00 m in 1.65 s, ...".
std::string summariseLoadCase(const LoadCaseInputs& inputs);

}  // namespace forkbench
