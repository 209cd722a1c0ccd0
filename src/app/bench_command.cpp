// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Full episodes of random programs (and, in EvoDyn mode, random reals), then the very
// same motor signals or torques driven open loop: both step the same physics through
// the same states, so their speed ratio is the cost of everything that is not ODE.

#include "app/bench_command.hpp"

#include "app/config_options.hpp"
#include "app/episode_report.hpp"
#include "app/episode_setup.hpp"
#include "app/json.hpp"
#include "app/prefix_reuse_bench.hpp"
#include "app/usage_error.hpp"
#include "control/episode.hpp"
#include "control/evodyn_episode.hpp"
#include "control/evodyn_genome.hpp"
#include "io/config.hpp"
#include "lgp/effective.hpp"
#include "lgp/random.hpp"
#include "lgp/register_layout.hpp"
#include "lgp/variation.hpp"
#include "lgp/vrm.hpp"

#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace strider::app {

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

struct BenchOptions {
    int episodes = 20;
    std::uint64_t seed = 1;
    std::string model;
    ConfigOptions config;
    bool json = false;
};

// One episode and its open-loop double, timed.
struct Timed {
    std::int64_t steps = 0;
    double episode_seconds = 0.0;
    double bare_seconds = 0.0;
    bool same_final_state = false;
};

// Runs `episode(recording)` (which fills `recording` with what drove the robot), then
// `bare(recording, steps)` (which drives a fresh robot with it, returning the hash).
template <class Recording, class Episode, class Bare>
Timed timed(Episode&& episode, Bare&& bare) {
    Recording recording;
    Timed t;
    auto start = std::chrono::steady_clock::now();
    const control::EpisodeResult result = episode(recording);
    t.episode_seconds = seconds_since(start);
    start = std::chrono::steady_clock::now();
    const std::uint64_t bare_hash = bare(recording, result.steps);
    t.bare_seconds = seconds_since(start);
    t.steps = result.steps;
    t.same_final_state = bare_hash == result.state_hash;
    return t;
}

// The config, with --model's mode first among the overrides: humanoid26 is ODE mode,
// biped14 EvoDyn mode (whose defaults then apply where the file gives no value).
io::Config bench_config(const BenchOptions& opt) {
    ConfigOptions config = opt.config;
    if (!opt.model.empty()) {
        config.sets.insert(config.sets.begin(),
                           opt.model == "biped14" ? "run.mode=evodyn" : "run.mode=ode");
    }
    return config.load();
}

void run_physics_bench(const BenchOptions& opt) {
    if (opt.episodes < 1 || opt.episodes > 100000) {
        throw UsageError("--episodes " + std::to_string(opt.episodes) + ": must be in 1…100000");
    }
    const io::Config config = bench_config(opt);
    const control::EpisodeConfig& episode = config.episode;
    const bool evodyn = io::evodyn_mode(config);
    const lgp::RegisterLayout& layout = io::mode_layout(config);
    lgp::Rng rng(opt.seed);

    std::int64_t steps = 0;
    double episode_seconds = 0.0;
    double bare_seconds = 0.0;
    int same_final_state = 0;
    for (int e = 0; e < opt.episodes; ++e) {
        // A random program of exactly 128 instructions (⟨L_i⟩ of Table 4's default).
        lgp::Program program;
        for (int k = 0; k < 128; ++k) {
            program.push_back(lgp::random_instruction(layout, rng));
        }
        const lgp::DecodedProgram decoded(lgp::effective_program(program, layout), layout);
        Timed t;
        if (evodyn) {
            // And random reals from the ranges the EA starts from.
            const std::vector<double> reals = control::random_evodyn_reals(
                rng, episode.evodyn.max_torque, episode.evodyn.amplitude_share,
                episode.evodyn.rate_crossing_s);
            t = timed<std::vector<double>>(
                [&](std::vector<double>& torques) {
                    control::EpisodeOptions options;
                    options.torques = &torques;
                    return control::evaluate_evodyn(decoded, reals, episode, options);
                },
                [&](const std::vector<double>& torques, std::int64_t n) {
                    return control::drive_open_loop_torques(torques, n, episode);
                });
        } else {
            t = timed<std::vector<std::int8_t>>(
                [&](std::vector<std::int8_t>& signals) {
                    control::EpisodeOptions options;
                    options.signals = &signals;
                    return control::evaluate(decoded, episode, options);
                },
                [&](const std::vector<std::int8_t>& signals, std::int64_t n) {
                    return control::drive_open_loop(signals, n, episode);
                });
        }
        steps += t.steps;
        episode_seconds += t.episode_seconds;
        bare_seconds += t.bare_seconds;
        same_final_state += t.same_final_state ? 1 : 0;
    }
    const double episode_rate = static_cast<double>(steps) / episode_seconds;
    const double bare_rate = static_cast<double>(steps) / bare_seconds;
    if (opt.json) {
        std::cout << JsonObject()
                         .add("model", std::string(sim::model_name(episode.model)))
                         .add("episodes", static_cast<std::int64_t>(opt.episodes))
                         .add("steps", steps)
                         .add("episode_steps_per_s", episode_rate)
                         .add("bare_steps_per_s", bare_rate)
                         .add("ratio", episode_rate / bare_rate)
                         .add("same_final_state", static_cast<std::int64_t>(same_final_state))
                         .str()
                  << "\n";
        return;
    }
    std::printf("model               %s\n", std::string(sim::model_name(episode.model)).c_str());
    std::printf("episodes            %d (%lld steps)\n", opt.episodes,
                static_cast<long long>(steps));
    std::printf("episode steps/s     %.0f\n", episode_rate);
    std::printf("bare steps/s        %.0f\n", bare_rate);
    std::printf("ratio               %.4f\n", episode_rate / bare_rate);
    std::printf("same final state    %d of %d\n", same_final_state, opt.episodes);
}

} // namespace

void add_bench_command(CLI::App& app) {
    CLI::App* bench = app.add_subcommand("bench", "Measure Strider's speed on this machine.");
    bench->require_subcommand(1);
    auto opt = std::make_shared<BenchOptions>();
    CLI::App* physics = bench->add_subcommand(
        "physics",
        "Run full episodes of random 128-instruction programs (VRM, sensors, energy, fitness, "
        "termination: everything; in EvoDyn mode with random reals too), then drive the same "
        "robot open loop with the motor signals (ODE mode) or torques (EvoDyn mode) each "
        "episode produced, for as many steps: bare ODE stepping through the same states. "
        "Prints both speeds in steps per second and their ratio (the share of the time that is "
        "ODE), and how many open-loop runs ended in the episode's exact final state.");
    physics->add_option("--episodes", opt->episodes, "number of episodes (default 20)")
        ->type_name("N");
    physics->add_option("--seed", opt->seed, "seed of the random programs (default 1)")
        ->type_name("S");
    physics
        ->add_option("--model", opt->model,
                     "humanoid26: ODE mode's episodes; biped14: EvoDyn mode's (run.mode = "
                     "\"evodyn\" and its defaults, §3.2); default: the config's run.mode")
        ->check(CLI::IsMember({"humanoid26", "biped14"}))
        ->type_name("humanoid26|biped14");
    add_config_options(*physics, opt->config);
    physics->add_flag("--json", opt->json,
                      "print one JSON object: model, episodes, steps, episode_steps_per_s, "
                      "bare_steps_per_s, ratio, same_final_state");
    physics->callback([opt] { run_physics_bench(*opt); });
    add_prefix_reuse_bench(*bench);
}

} // namespace strider::app
