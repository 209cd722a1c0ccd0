// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Random programs under random valid configurations, both modes: every episode must end
// with finite metrics (a blow-up flagged, at its worst fitness), never NaN, Inf or a crash.
//
// Usage: random_episodes --episodes N --seed S [--mode ode|evodyn|both] [--only K] [--show]
// Each episode: every key of the config table kept at the mode's default or drawn in its
// allowed range (half and half), loaded by io::load_config_text (a draw it refuses is
// drawn again and counted), T capped to a few seconds; a random program of the mode's
// layout and, in EvoDyn mode, random reals, some of them extreme but finite.
// Prints one JSON line of counts; exits 1 on a violation, after printing the seed, the
// episode and its configuration (as --set overrides) so that `--only K --show` reruns it.

#include "control/episode.hpp"
#include "control/evodyn_episode.hpp"
#include "control/evodyn_genome.hpp"
#include "io/config.hpp"
#include "io/config_keys.hpp"
#include "lgp/errors.hpp"
#include "lgp/random.hpp"
#include "lgp/register_layout.hpp"
#include "lgp/variation.hpp"
#include "sim/errors.hpp"
#include "sim/termination.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <iostream>
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <unistd.h>

namespace {

using strider::io::ConfigKey;
using strider::io::ConfigValue;
using strider::io::KeyType;
using strider::lgp::Rng;

// Episode cost is bounded by simulated time and by solver work, not by the key ranges:
// T and K in seconds at most this, and at most this many steps of 20 QuickStep iterations.
constexpr double max_seconds = 3.0;
constexpr double max_work_steps = 1500.0;

struct Options {
    std::int64_t episodes = 100;
    std::uint64_t seed = 1;
    std::string mode = "both";
    std::optional<std::int64_t> only; // rerun this episode alone
    bool show = false;                // print each episode's config before running it
};

[[noreturn]] void usage(const std::string& why) {
    std::cerr << "random_episodes: " << why
              << "\nusage: random_episodes --episodes N --seed S [--mode ode|evodyn|both] "
                 "[--only K] [--show]\n";
    std::exit(2);
}

Options parse(int argc, char** argv) {
    Options o;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--show") {
            o.show = true;
            continue;
        }
        if (i + 1 >= argc) {
            usage(arg + " needs a value");
        }
        const std::string value = argv[++i];
        try {
            if (arg == "--episodes") {
                o.episodes = std::stoll(value);
            } else if (arg == "--seed") {
                o.seed = std::stoull(value);
            } else if (arg == "--mode") {
                o.mode = value;
            } else if (arg == "--only") {
                o.only = std::stoll(value);
            } else {
                usage("unknown option " + arg);
            }
        } catch (const std::logic_error&) {
            usage(arg + " = " + value + ": not a number");
        }
    }
    if (o.mode != "ode" && o.mode != "evodyn" && o.mode != "both") {
        usage("--mode must be ode, evodyn or both");
    }
    return o;
}

// A number in [lo, hi] (ends excluded when open): mostly uniform, sometimes log-uniform
// over a wide positive range, sometimes an end itself or the nearest number inside it.
double draw_number(double lo, double hi, bool lo_open, bool hi_open, Rng& rng) {
    const double inf = std::numeric_limits<double>::infinity();
    const double first = lo_open ? std::nextafter(lo, inf) : lo;
    const double last = hi_open ? std::nextafter(hi, -inf) : hi;
    const double u = rng.uniform01();
    if (u < 0.05) {
        return first;
    }
    if (u < 0.10) {
        return last;
    }
    if (u < 0.40 && first > 0.0 && last / first > 100.0) {
        const double lo_log = std::log(std::max(first, last * 1e-9));
        return std::clamp(std::exp(lo_log + rng.uniform01() * (std::log(last) - lo_log)), first,
                          last);
    }
    return std::clamp(first + rng.uniform01() * (last - first), first, last);
}

std::int64_t draw_integer(std::int64_t lo, std::int64_t hi, Rng& rng) {
    const double u = rng.uniform01();
    if (u < 0.05) {
        return lo;
    }
    if (u < 0.10) {
        return hi;
    }
    const auto span = static_cast<std::uint64_t>(hi) - static_cast<std::uint64_t>(lo);
    if (u < 0.40 && span > 100) {
        // Log-uniform offset from lo, so that small values of wide ranges come up too.
        const double offset = std::exp(rng.uniform01() * std::log(static_cast<double>(span)));
        return lo + static_cast<std::int64_t>(std::min(offset, static_cast<double>(span)));
    }
    if (span == std::numeric_limits<std::uint64_t>::max()) {
        return static_cast<std::int64_t>(rng());
    }
    return lo + static_cast<std::int64_t>(rng.below(span + 1));
}

// One value for `key`, inside what the table allows; the mode fixes the keys that must
// agree with it, and time keys stay short.
ConfigValue draw_value(const ConfigKey& key, const std::string& mode, Rng& rng) {
    if (key.name == "run.mode") {
        return ConfigValue{mode};
    }
    if (key.name == "model.name") {
        return ConfigValue{std::string(mode == "evodyn" ? "biped14" : "humanoid26")};
    }
    // The evodyn layout has no tilt or clock registers; the ode layout has all three
    // extensions (lgp::ode_layout_with).
    if (mode == "evodyn" && key.name == "sensors.tilt") {
        return ConfigValue{false};
    }
    if (mode == "evodyn" && key.name == "sensors.clock_period_s") {
        return ConfigValue{};
    }
    if (key.optional && rng.bernoulli(0.5)) {
        return ConfigValue{};
    }
    switch (key.type) {
    case KeyType::boolean:
        return ConfigValue{rng.bernoulli(0.5)};
    case KeyType::integer:
        return ConfigValue{draw_integer(key.int_min, key.int_max, rng)};
    case KeyType::number: {
        double hi = key.num_max;
        bool hi_open = key.num_max_open;
        if (key.name == "termination.duration_s" || key.name == "control.interval_s" ||
            key.name == "fitness.fall_watch_s") {
            hi = std::min(hi, max_seconds);
            hi_open = false;
        }
        return ConfigValue{draw_number(key.num_min, hi, key.num_min_open, hi_open, rng)};
    }
    case KeyType::choice:
        return ConfigValue{key.choices[rng.below(key.choices.size())]};
    case KeyType::text:
        return ConfigValue{std::string("random-episodes.h5")};
    }
    return ConfigValue{};
}

struct Drawn {
    strider::io::Config config;
    std::vector<std::string> overrides;
    std::int64_t redrawn = 0; // configurations the loader refused before this one
};

// Every key drawn, then loaded through the real loader; draws that break a rule across
// keys ("config: ...") are drawn again. The loader refusing one key's value, which was
// drawn inside its range, is a disagreement between the table and the loader: thrown.
Drawn draw_config(const std::string& mode, Rng& rng) {
    Drawn d;
    for (;;) {
        d.overrides.clear();
        for (const ConfigKey& key : strider::io::config_keys()) {
            // Half the keys keep the mode's default: drawing every key from its whole
            // range would end nearly every episode in its first step (a fall height
            // of several metres), and the dynamics would go untested.
            const bool forced = key.name == "run.mode" || key.name == "model.name" ||
                                key.name.starts_with("sensors.t") ||
                                key.name == "sensors.clock_period_s";
            if (!forced && rng.bernoulli(0.5)) {
                continue;
            }
            std::string text = key.name;
            text += '=';
            text += strider::io::format_value(draw_value(key, mode, rng));
            d.overrides.push_back(std::move(text));
        }
        try {
            d.config = strider::io::load_config_text("", "random", d.overrides);
        } catch (const strider::io::ConfigError& x) {
            if (!std::string_view(x.what()).starts_with("config: ")) {
                throw;
            }
            ++d.redrawn;
            continue;
        }
        // Bound the episode's work: fewer seconds for a small dt or many iterations.
        auto& episode = d.config.episode;
        const double iterations = episode.world.stepper == strider::sim::Stepper::quick
                                      ? std::max(20, episode.world.quick_iterations)
                                      : 200.0; // dWorldStep costs about this much
        const double steps = max_work_steps * 20.0 / iterations;
        episode.termination.duration_s =
            std::min({episode.termination.duration_s, max_seconds, steps * episode.world.dt});
        // The watch after T (fitness.fall_watch_s) is more of the same work: at most T again.
        episode.gated_speed.fall_watch_s =
            std::min(episode.gated_speed.fall_watch_s, episode.termination.duration_s);
        return d;
    }
}

// 84 reals from their ranges, and in a third of episodes some replaced by extreme
// finite numbers: huge, tiny, subnormal, signed zeros.
std::vector<double> draw_reals(double max_torque, Rng& rng) {
    std::vector<double> reals = strider::control::random_evodyn_reals(rng, max_torque, 0.5, 4.0);
    if (rng.bernoulli(1.0 / 3.0)) {
        constexpr double big = std::numeric_limits<double>::max();
        const std::array<double, 10> extremes = {
            big, -big, 1e300, -1e300, 1e-300, std::numeric_limits<double>::denorm_min(),
            0.0, -0.0, 1e12,  -1e12};
        const int count = rng.uniform_int(1, 84);
        for (int i = 0; i < count; ++i) {
            reals[rng.below(reals.size())] = extremes[rng.below(extremes.size())];
        }
    }
    return reals;
}

std::string json_string(const std::string& text) {
    std::string out = "\"";
    for (const char ch : text) {
        if (ch == '"' || ch == '\\') {
            out += '\\';
        }
        out += ch;
    }
    return out + "\"";
}

struct Tally {
    std::map<std::string, std::int64_t> per_mode;
    std::int64_t blow_ups = 0;
    std::int64_t redrawn = 0;
    std::int64_t steps = 0;
    std::array<std::int64_t, strider::sim::termination_count> terminations{};
};

// The episode's configuration as --set overrides, and its reals.
void describe(const Drawn& drawn, const std::vector<double>& reals) {
    std::cerr << "config:";
    for (const std::string& text : drawn.overrides) {
        std::cerr << " --set '" << text << "'";
    }
    std::cerr << "\n(then termination.duration_s capped to "
              << strider::io::format_value(ConfigValue{drawn.config.episode.termination.duration_s})
              << ", fitness.fall_watch_s to "
              << strider::io::format_value(
                     ConfigValue{drawn.config.episode.gated_speed.fall_watch_s})
              << ")\n";
    if (!reals.empty()) {
        std::cerr << "reals:";
        std::cerr.precision(17);
        for (const double x : reals) {
            std::cerr << ' ' << x;
        }
        std::cerr << '\n';
    }
}

void report_violation(const Options& o, std::int64_t episode, const std::string& mode,
                      const Drawn& drawn, const std::vector<double>& reals,
                      const std::string& what) {
    std::cerr << "random_episodes: VIOLATION seed " << o.seed << " episode " << episode << " ("
              << mode << "): " << what << "\nrerun: random_episodes --seed " << o.seed << " --mode "
              << o.mode << " --only " << episode << " --show\n";
    describe(drawn, reals);
}

// A crash (an ODE assertion aborts, a fault) cannot be caught: the handler names the
// episode it happened in, from a line written before each episode. A test tool's one
// piece of global state, since a signal handler can reach nothing else.
char crash_line[256] = "random_episodes: crashed before the first episode\n";

extern "C" void on_crash(int signal) {
    const auto length = std::strlen(crash_line);
    [[maybe_unused]] const auto written = write(STDERR_FILENO, crash_line, length);
    std::signal(signal, SIG_DFL);
    std::raise(signal);
}

void set_crash_line(const Options& o, std::int64_t episode, const std::string& mode) {
    std::snprintf(crash_line, sizeof crash_line,
                  "random_episodes: VIOLATION (crash) seed %llu episode %lld (%s)\n"
                  "rerun: random_episodes --seed %llu --mode %s --only %lld --show\n",
                  static_cast<unsigned long long>(o.seed), static_cast<long long>(episode),
                  mode.c_str(), static_cast<unsigned long long>(o.seed), o.mode.c_str(),
                  static_cast<long long>(episode));
}

} // namespace

int main(int argc, char** argv) {
    namespace control = strider::control;
    namespace lgp = strider::lgp;
    const Options o = parse(argc, argv);
    const auto start = std::chrono::steady_clock::now();
    Tally tally;
    std::int64_t violations = 0;
    std::int64_t episodes = 0;

    for (const int signal : {SIGABRT, SIGSEGV, SIGFPE, SIGBUS, SIGILL}) {
        std::signal(signal, on_crash);
    }
    const std::int64_t first = o.only.value_or(0);
    const std::int64_t end = o.only ? *o.only + 1 : o.episodes;
    for (std::int64_t e = first; e < end; ++e) {
        // Each episode has its own stream, so that --only reproduces it alone.
        Rng rng(o.seed, static_cast<std::uint64_t>(e));
        const std::string mode = o.mode != "both" ? o.mode : (e % 2 == 0 ? "ode" : "evodyn");
        Drawn drawn;
        try {
            drawn = draw_config(mode, rng);
        } catch (const strider::io::ConfigError& x) {
            ++episodes;
            ++violations;
            report_violation(o, e, mode, drawn, {},
                             std::string("a value in range refused: ") + x.what());
            continue;
        }
        tally.redrawn += drawn.redrawn;
        const bool evodyn = mode == "evodyn";
        const lgp::RegisterLayout& layout = evodyn ? lgp::evodyn_layout() : lgp::ode_layout();
        const lgp::Program program = lgp::random_program(layout, rng.uniform_int(1, 150), rng);
        std::vector<double> reals;
        if (evodyn) {
            reals = draw_reals(drawn.config.episode.evodyn.max_torque, rng);
        }

        set_crash_line(o, e, mode);
        if (o.show) {
            std::cerr << "episode " << e << " (" << mode << ")\n";
            describe(drawn, reals);
        }

        std::string what;
        control::EpisodeResult result;
        try {
            result = evodyn ? control::evaluate_evodyn(program, reals, drawn.config.episode)
                            : control::evaluate(program, drawn.config.episode);
        } catch (const std::exception& x) {
            // A random program is valid, the reals finite and the config accepted by the
            // loader: even the documented exceptions mean a check is missing somewhere.
            what = std::string("exception: ") + x.what();
        }
        if (what.empty()) {
            for (const auto& [name, value] : control::real_metrics(result)) {
                if (!std::isfinite(value)) {
                    what += std::string(name) + " is not finite; ";
                }
            }
            if (result.blew_up != (result.termination == strider::sim::Termination::blow_up)) {
                what += "blew_up and the termination disagree; ";
            }
            if (result.blew_up && result.fitness != control::blow_up_fitness) {
                what += "a blow-up without the worst fitness; ";
            }
            if (!result.blew_up && !(result.fitness > control::blow_up_fitness)) {
                what += "a fitness at or below the blow-up fitness without a blow-up; ";
            }
        }
        ++episodes;
        ++tally.per_mode[mode];
        if (!what.empty()) {
            ++violations;
            report_violation(o, e, mode, drawn, reals, what);
            continue;
        }
        tally.blow_ups += result.blew_up ? 1 : 0;
        tally.steps += result.steps;
        ++tally.terminations.at(static_cast<std::size_t>(result.termination));
    }

    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::string line = "{\"episodes\": " + std::to_string(episodes);
    line += ", \"seed\": ";
    line += std::to_string(o.seed);
    line += ", \"per_mode\": {";
    bool comma = false;
    for (const auto& [mode, count] : tally.per_mode) {
        line += comma ? ", " : "";
        line += json_string(mode);
        line += ": ";
        line += std::to_string(count);
        comma = true;
    }
    line += "}, \"blow_ups\": ";
    line += std::to_string(tally.blow_ups);
    line += ", \"configs_redrawn\": ";
    line += std::to_string(tally.redrawn);
    line += ", \"steps\": ";
    line += std::to_string(tally.steps);
    line += ", \"terminations\": {";
    for (int t = 0; t < strider::sim::termination_count; ++t) {
        line += t == 0 ? "" : ", ";
        line += json_string(std::string(strider::sim::termination_names.at(t)));
        line += ": ";
        line += std::to_string(tally.terminations.at(t));
    }
    line += "}, \"violations\": ";
    line += std::to_string(violations);
    char seconds[32];
    std::snprintf(seconds, sizeof seconds, "%.2f", wall);
    line += ", \"wall_s\": ";
    line += seconds;
    line += "}";
    std::cout << line << std::endl;
    return violations == 0 ? 0 : 1;
}
