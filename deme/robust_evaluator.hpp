// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// Robust evaluation (not in the paper): an individual's fitness is that of its episodes
// in a few perturbed worlds beside the nominal one, the worst or the mean, so that a
// gait that only works in the one world it evolved in does not pay. The perturbations
// are those of `strider replay --mass-scale / --friction-scale / --push / --stepper`.

#include "control/episode_config.hpp"
#include "deme/evaluator.hpp"
#include "deme/evolution_config.hpp"

#include <functional>
#include <memory>
#include <vector>

namespace strider::deme {

// The trials' worlds: `nominal` first, then robust.trials perturbed copies of it in the
// order of RobustConfig, from robust.first_trial on. Throws std::invalid_argument for
// trials outside 0 … 9 or running past the last, a share outside [0, 1), or a push
// force or time negative or not finite.
std::vector<control::EpisodeConfig> robust_trials(const control::EpisodeConfig& nominal,
                                                  const RobustConfig& robust);

class RobustEvaluator final : public Evaluator {
public:
    // One evaluator per trial, each made by `make` from its world.
    using Factory = std::function<std::unique_ptr<Evaluator>(const control::EpisodeConfig&)>;
    RobustEvaluator(const control::EpisodeConfig& nominal, const RobustConfig& robust,
                    const Factory& make);

    // Every trial's episode, then robust.score's result: the worst trial's (the first
    // of equal F, the nominal one first), or the nominal one's with the mean F.
    control::EpisodeResult evaluate(const lgp::Program& effective,
                                    const std::vector<double>& reals) override;
    // The support scale reaches every trial.
    void set_support_scale(double factor) override;

private:
    RobustScore score_;
    std::vector<std::unique_ptr<Evaluator>> trials_;
};

} // namespace strider::deme
