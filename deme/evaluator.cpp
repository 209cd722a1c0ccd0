// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// The evaluators of both modes: one real episode per call.

#include "deme/evaluator.hpp"

#include "control/evodyn_episode.hpp"
#include "control/ode_controller.hpp"
#include "lgp/register_layout.hpp"
#include "lgp/vrm.hpp"

namespace strider::deme {

control::EpisodeResult OdeEvaluator::evaluate(const lgp::Program& effective,
                                              const std::vector<double>& /*reals*/) {
    // The program is already effective: decoding it directly skips a second
    // intron removal. ODE mode has no real chromosome.
    return control::evaluate(lgp::DecodedProgram(effective, control::ode_layout_for(config_)),
                             config_);
}

control::EpisodeResult EvoDynEvaluator::evaluate(const lgp::Program& effective,
                                                 const std::vector<double>& reals) {
    return control::evaluate_evodyn(lgp::DecodedProgram(effective, lgp::evodyn_layout()), reals,
                                    config_);
}

} // namespace strider::deme
