// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// The evaluators of both modes: one real episode per call.

#include "deme/evaluator.hpp"

#include "control/evodyn_controller.hpp"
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

control::EpisodeResult OdeEvaluator::evaluate(const lgp::Program& effective,
                                              const std::vector<double>& /*reals*/,
                                              control::EpisodeRecording& recording) {
    control::EpisodeOptions options;
    options.recording = &recording;
    return control::evaluate(lgp::DecodedProgram(effective, control::ode_layout_for(config_)),
                             config_, options);
}

bool OdeEvaluator::replays_alike(const lgp::Program& effective,
                                 const std::vector<double>& /*reals*/,
                                 const control::EpisodeRecording& recording) {
    return control::replays_alike(lgp::DecodedProgram(effective, control::ode_layout_for(config_)),
                                  config_, recording);
}

control::EpisodeResult EvoDynEvaluator::evaluate(const lgp::Program& effective,
                                                 const std::vector<double>& reals) {
    return control::evaluate_evodyn(
        lgp::DecodedProgram(effective, control::evodyn_layout_for(config_)), reals, config_);
}

} // namespace strider::deme
