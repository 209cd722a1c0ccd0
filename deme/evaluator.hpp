// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// What a deme asks of the simulation: the episode result of an individual's effective code.

#include "control/episode.hpp"
#include "control/episode_config.hpp"
#include "lgp/program.hpp"

#include <vector>

namespace strider::deme {

class Evaluator {
public:
    virtual ~Evaluator() = default;
    // `effective` is the effective program (introns removed) for the mode's layout.
    virtual control::EpisodeResult evaluate(const lgp::Program& effective,
                                            const std::vector<double>& reals) = 0;
    // Evaluates from now on with `factor` (in [0, 1]) of the configured torso support
    // (shaping annealed over a run, deme/support_schedule.hpp). An evaluator without a
    // support ignores it.
    virtual void set_support_scale(double /*factor*/) {}

    // Episode reuse (evolution.prefix_reuse). Whether this evaluator can record its
    // episodes; the episode with its recording (control/episode_recording.hpp); and
    // whether a program's episode is a recorded one (its signals on the recorded
    // inputs equal the recorded signals). An evaluator that cannot record says no.
    virtual bool records() const { return false; }
    virtual control::EpisodeResult evaluate(const lgp::Program& effective,
                                            const std::vector<double>& reals,
                                            control::EpisodeRecording& /*recording*/) {
        return evaluate(effective, reals);
    }
    virtual bool replays_alike(const lgp::Program& /*effective*/,
                               const std::vector<double>& /*reals*/,
                               const control::EpisodeRecording& /*recording*/) {
        return false;
    }
};

// ODE mode: one episode of control::evaluate per call.
class OdeEvaluator final : public Evaluator {
public:
    explicit OdeEvaluator(const control::EpisodeConfig& config)
        : config_(config), support_(config.torso_support) {}
    control::EpisodeResult evaluate(const lgp::Program& effective,
                                    const std::vector<double>& reals) override;
    void set_support_scale(double factor) override {
        config_.torso_support = support_.scaled(factor);
    }
    bool records() const override { return true; }
    control::EpisodeResult evaluate(const lgp::Program& effective, const std::vector<double>& reals,
                                    control::EpisodeRecording& recording) override;
    bool replays_alike(const lgp::Program& effective, const std::vector<double>& reals,
                       const control::EpisodeRecording& recording) override;

private:
    control::EpisodeConfig config_;
    sim::TorsoSupport support_; // as configured
};

// EvoDyn mode (§3.2): one episode of control::evaluate_evodyn per call, the 84 reals
// being the initial A_i, k_i, δ_i and their rates c (control/evodyn_genome.hpp).
class EvoDynEvaluator final : public Evaluator {
public:
    explicit EvoDynEvaluator(const control::EpisodeConfig& config)
        : config_(config), support_(config.torso_support) {}
    control::EpisodeResult evaluate(const lgp::Program& effective,
                                    const std::vector<double>& reals) override;
    void set_support_scale(double factor) override {
        config_.torso_support = support_.scaled(factor);
    }

private:
    control::EpisodeConfig config_;
    sim::TorsoSupport support_; // as configured
};

} // namespace strider::deme
