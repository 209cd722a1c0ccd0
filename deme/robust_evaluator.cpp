// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// The perturbed worlds of robust evaluation, and the score over them.

#include "deme/robust_evaluator.hpp"

#include "control/episode.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace strider::deme {

std::vector<control::EpisodeConfig> robust_trials(const control::EpisodeConfig& nominal,
                                                  const RobustConfig& robust) {
    const auto fail = [](const std::string& message) { throw std::invalid_argument(message); };
    if (robust.trials < 0 || robust.trials > max_robust_trials) {
        fail("robust.trials = " + std::to_string(robust.trials) + ": must be in 0 … " +
             std::to_string(max_robust_trials));
    }
    if (!robust_trials_in_range(robust)) {
        fail(robust_range_error(robust));
    }
    for (const double share : {robust.mass_share, robust.friction_share}) {
        if (!(share >= 0.0 && share < 1.0)) {
            fail("robust.mass_share and robust.friction_share must be in [0, 1), not " +
                 std::to_string(share));
        }
    }
    if (!(robust.push_n >= 0.0 && std::isfinite(robust.push_n) && robust.push_at_s >= 0.0 &&
          std::isfinite(robust.push_at_s))) {
        fail("robust.push_n and robust.push_at_s must be finite and not negative");
    }
    std::vector<control::EpisodeConfig> trials(1, nominal);
    for (int k = robust.first_trial; k < robust.first_trial + robust.trials; ++k) {
        control::EpisodeConfig c = nominal;
        const double push = robust.push_n;
        switch (k) {
        case 1:
            c.humanoid.mass *= 1.0 + robust.mass_share;
            break;
        case 2:
            c.humanoid.mass *= 1.0 - robust.mass_share;
            break;
        case 3:
            c.world.contact.friction *= 1.0 - robust.friction_share;
            break;
        case 4:
            c.world.contact.friction *= 1.0 + robust.friction_share;
            break;
        case 5:
            c.pushes.push_back({robust.push_at_s, push, 0.0});
            break;
        case 6:
            c.pushes.push_back({robust.push_at_s, -push, 0.0});
            break;
        case 7:
            c.pushes.push_back({robust.push_at_s, 0.0, push});
            break;
        case 8:
            c.world.stepper =
                c.world.stepper == sim::Stepper::quick ? sim::Stepper::world : sim::Stepper::quick;
            break;
        default:
            control::change_step_length(c, 0.5 * c.world.dt);
            break;
        }
        trials.push_back(std::move(c));
    }
    return trials;
}

RobustEvaluator::RobustEvaluator(const control::EpisodeConfig& nominal, const RobustConfig& robust,
                                 const Factory& make)
    : score_(robust.score) {
    for (const control::EpisodeConfig& world : robust_trials(nominal, robust)) {
        trials_.push_back(make(world));
    }
}

control::EpisodeResult RobustEvaluator::evaluate(const lgp::Program& effective,
                                                 const std::vector<double>& reals) {
    control::EpisodeResult chosen = trials_.front()->evaluate(effective, reals);
    double sum = chosen.fitness;
    for (std::size_t k = 1; k < trials_.size(); ++k) {
        control::EpisodeResult r = trials_[k]->evaluate(effective, reals);
        sum += r.fitness;
        if (score_ == RobustScore::worst && r.fitness < chosen.fitness) {
            chosen = std::move(r);
        }
    }
    if (score_ == RobustScore::mean) {
        chosen.fitness = sum / static_cast<double>(trials_.size());
    }
    return chosen;
}

void RobustEvaluator::set_support_scale(double factor) {
    for (const std::unique_ptr<Evaluator>& trial : trials_) {
        trial->set_support_scale(factor);
    }
}

} // namespace strider::deme
