// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Full episodes of random programs, then the very same motor-signal sequences driven
// open loop: both step the same physics through the same states, so their speed
// ratio is the cost of everything that is not ODE.

#include "app/bench_command.hpp"

#include "app/config_options.hpp"
#include "app/episode_report.hpp"
#include "app/json.hpp"
#include "app/usage_error.hpp"
#include "control/episode.hpp"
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

struct BenchOptions {
    int episodes = 20;
    std::uint64_t seed = 1;
    ConfigOptions config;
    bool json = false;
};

double seconds_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void run_physics_bench(const BenchOptions& opt) {
    if (opt.episodes < 1 || opt.episodes > 100000) {
        throw UsageError("--episodes " + std::to_string(opt.episodes) + ": must be in 1…100000");
    }
    const io::Config config = opt.config.load();
    const lgp::RegisterLayout& layout = lgp::ode_layout();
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
        std::vector<std::int8_t> signals;
        control::EpisodeOptions options;
        options.signals = &signals;

        auto start = std::chrono::steady_clock::now();
        const control::EpisodeResult result = control::evaluate(decoded, config.episode, options);
        episode_seconds += seconds_since(start);

        start = std::chrono::steady_clock::now();
        const std::uint64_t bare_hash =
            control::drive_open_loop(signals, result.steps, config.episode);
        bare_seconds += seconds_since(start);

        steps += result.steps;
        same_final_state += bare_hash == result.state_hash ? 1 : 0;
    }
    const double episode_rate = static_cast<double>(steps) / episode_seconds;
    const double bare_rate = static_cast<double>(steps) / bare_seconds;
    if (opt.json) {
        std::cout << JsonObject()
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
        "Run full ODE-mode episodes of random 128-instruction programs (VRM, sensors, energy, "
        "fitness, termination: everything), then drive the same robot open loop with the "
        "motor signals each episode produced, for as many steps: bare ODE stepping through the "
        "same states. Prints both speeds in steps per second and their ratio (the share of the "
        "time that is ODE), and how many open-loop runs ended in the episode's exact final state.");
    physics->add_option("--episodes", opt->episodes, "number of episodes (default 20)")
        ->type_name("N");
    physics->add_option("--seed", opt->seed, "seed of the random programs (default 1)")
        ->type_name("S");
    add_config_options(*physics, opt->config);
    physics->add_flag("--json", opt->json,
                      "print one JSON object: episode_steps_per_s, bare_steps_per_s, ratio, ...");
    physics->callback([opt] { run_physics_bench(*opt); });
}

} // namespace strider::app
