// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// VRM speed: nanoseconds per executed instruction of random 128-instruction programs,
// each run many times in a row as in an episode, full versus effective code.

#include "lgp/effective.hpp"
#include "lgp/random.hpp"
#include "lgp/register_layout.hpp"
#include "lgp/variation.hpp"
#include "lgp/vrm.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

namespace {

using namespace strider::lgp;

constexpr int program_length = 128;   // ⟨L_i⟩ of the paper's default setting
constexpr int programs = 32;          // different random programs, one "episode" each
constexpr int runs_per_episode = 500; // T / (dt · K) = 36 s / (0.009 s · 8) in ODE mode
constexpr int input_vectors = runs_per_episode;

// How the robot's readings change from one run of the program to the next.
enum class Inputs {
    gait,   // as in an episode: each reading a slow sinusoid, sampled every K·dt = 72 ms
    random, // each reading drawn afresh every run: the worst case for branch prediction
};

struct Workload {
    std::vector<DecodedProgram> full;
    std::vector<DecodedProgram> effective;
    std::vector<std::vector<double>> inputs;
};

Workload make_workload(const RegisterLayout& layout, Inputs inputs) {
    Rng rng(2007);
    Workload w;
    for (int k = 0; k < programs; ++k) {
        Program p;
        for (int i = 0; i < program_length; ++i) {
            p.push_back(random_instruction(layout, rng));
        }
        w.full.emplace_back(p, layout);
        w.effective.emplace_back(effective_program(p, layout), layout);
    }
    // Joint angles within ±1.5 rad, sensor readings within ±10 m/s², as a moving robot gives.
    std::vector<double> amplitude(static_cast<std::size_t>(layout.count), 0.0);
    std::vector<double> period(amplitude.size(), 1.0);
    std::vector<double> phase(amplitude.size(), 0.0);
    const auto readings = [&](const RegisterRange& range, double scale) {
        for (int i = range.first; i <= range.last; ++i) {
            const auto k = static_cast<std::size_t>(i - 1);
            amplitude[k] = scale * rng.uniform01();
            period[k] = 0.5 + 1.5 * rng.uniform01(); // a stride takes 0.5–2 s
            phase[k] = 6.283185307179586 * rng.uniform01();
        }
    };
    readings(layout.io, 1.5);
    readings(layout.sensors, 10.0);
    constexpr double control_interval = 0.009 * 8; // dt · K of Table 2
    for (int t = 0; t < input_vectors; ++t) {
        std::vector<double> r(amplitude.size(), 0.0);
        for (std::size_t k = 0; k < r.size(); ++k) {
            if (amplitude[k] == 0.0) {
                continue;
            }
            r[k] =
                inputs == Inputs::gait
                    ? amplitude[k] *
                          std::sin(6.283185307179586 * t * control_interval / period[k] + phase[k])
                    : amplitude[k] * (2.0 * rng.uniform01() - 1.0);
        }
        w.inputs.push_back(std::move(r));
    }
    return w;
}

void run_episodes(benchmark::State& state, const RegisterLayout& layout, bool effective,
                  Inputs inputs) {
    const Workload w = make_workload(layout, inputs);
    const std::vector<DecodedProgram>& code = effective ? w.effective : w.full;
    std::vector<double> r(static_cast<std::size_t>(layout.count));
    std::size_t executed = 0;
    std::size_t runs = 0;
    std::size_t program = 0;
    for (auto _ : state) {
        const DecodedProgram& p = code[program];
        for (int k = 0; k < runs_per_episode; ++k) {
            r = w.inputs[static_cast<std::size_t>(k)];
            load_registers(layout, r);
            executed += run(p, r);
            benchmark::DoNotOptimize(r.data());
        }
        runs += runs_per_episode;
        program = (program + 1) % code.size();
    }
    state.counters["per_instruction"] = benchmark::Counter(
        static_cast<double>(executed), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
    state.counters["per_run"] = benchmark::Counter(
        static_cast<double>(runs), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
    state.counters["instructions_per_run"] =
        static_cast<double>(executed) / static_cast<double>(runs);
}

void BM_FullProgram_Ode(benchmark::State& s) {
    run_episodes(s, ode_layout(), false, Inputs::gait);
}
void BM_EffectiveProgram_Ode(benchmark::State& s) {
    run_episodes(s, ode_layout(), true, Inputs::gait);
}
void BM_FullProgram_EvoDyn(benchmark::State& s) {
    run_episodes(s, evodyn_layout(), false, Inputs::gait);
}
void BM_EffectiveProgram_EvoDyn(benchmark::State& s) {
    run_episodes(s, evodyn_layout(), true, Inputs::gait);
}
void BM_FullProgram_Ode_RandomInputs(benchmark::State& s) {
    run_episodes(s, ode_layout(), false, Inputs::random);
}
void BM_EffectiveProgram_Ode_RandomInputs(benchmark::State& s) {
    run_episodes(s, ode_layout(), true, Inputs::random);
}

BENCHMARK(BM_FullProgram_Ode);
BENCHMARK(BM_EffectiveProgram_Ode);
BENCHMARK(BM_FullProgram_EvoDyn);
BENCHMARK(BM_EffectiveProgram_EvoDyn);
BENCHMARK(BM_FullProgram_Ode_RandomInputs);
BENCHMARK(BM_EffectiveProgram_Ode_RandomInputs);

} // namespace

BENCHMARK_MAIN();
