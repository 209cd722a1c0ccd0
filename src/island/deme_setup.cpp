// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// A configuration's deme and evaluator.

#include "island/deme_setup.hpp"

#include "control/evodyn_genome.hpp"
#include "deme/generational_deme.hpp"
#include "deme/robust_evaluator.hpp"
#include "deme/steady_state_deme.hpp"

namespace strider::island {

void set_real_genes(io::Config& config) {
    if (config.run.mode != io::RunMode::evodyn) {
        return;
    }
    const auto ranges = control::evodyn_real_ranges(config.episode.evodyn.max_torque,
                                                    config.episode.evodyn.amplitude_share,
                                                    config.episode.evodyn.rate_crossing_s);
    config.evolution.real_genes.assign(ranges.begin(), ranges.end());
}

std::unique_ptr<deme::Evaluator> make_evaluator(io::Config& config) {
    set_real_genes(config);
    const bool evodyn = config.run.mode == io::RunMode::evodyn;
    const auto make =
        [evodyn](const control::EpisodeConfig& episode) -> std::unique_ptr<deme::Evaluator> {
        if (evodyn) {
            return std::make_unique<deme::EvoDynEvaluator>(episode);
        }
        return std::make_unique<deme::OdeEvaluator>(episode);
    };
    if (config.evolution.robust.trials == 0) {
        return make(config.episode);
    }
    return std::make_unique<deme::RobustEvaluator>(config.episode, config.evolution.robust, make);
}

std::unique_ptr<deme::DemeCore> make_deme(const io::Config& config,
                                          const lgp::RegisterLayout& layout, int deme_id,
                                          deme::Evaluator& evaluator) {
    deme::EvolutionConfig evolution = config.evolution;
    evolution.objectives = deme::objectives_of_deme(config.evolution, deme_id);
    if (evolution.replacement == deme::ReplacementScheme::steady_state) {
        return std::make_unique<deme::SteadyStateDeme>(evolution, layout, deme_id, config.run.seed,
                                                       evaluator);
    }
    return std::make_unique<deme::GenerationalDeme>(evolution, layout, deme_id, config.run.seed,
                                                    evaluator);
}

} // namespace strider::island
