// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// `strider survey`: N random programs (or a run's population or champions) run under one
// configuration, and how their episodes end: terminations, time upright, F at step i_c
// against F_c (Eq. 2), energy, distance, the share that lasts T.

#include "app/survey_command.hpp"

#include "app/config_options.hpp"
#include "app/episode_setup.hpp"
#include "app/json.hpp"
#include "app/run_champion.hpp"
#include "app/usage_error.hpp"
#include "control/episode.hpp"
#include "control/evodyn_episode.hpp"
#include "control/evodyn_genome.hpp"
#include "deme/real_variation.hpp"
#include "io/checkpoint.hpp"
#include "io/config.hpp"
#include "io/run_file.hpp"
#include "island/progress.hpp"
#include "lgp/random.hpp"
#include "lgp/register_layout.hpp"
#include "lgp/variation.hpp"
#include "sim/foot_lifts.hpp"
#include "sim/termination.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace strider::app {

namespace {

// More would be a typo rather than a survey (and its programs alone would take gigabytes).
constexpr std::int64_t max_programs = 100000;

struct SurveyOptions {
    ConfigOptions config;
    std::int64_t programs = 100;
    std::optional<std::int64_t> seed;
    std::string from;
    bool champions = false;
    bool json = false;
};

// One individual to run: a program and, in EvoDyn mode, its 84 reals.
struct Subject {
    lgp::Program program;
    std::vector<double> reals;
    // The share of the torso support it is surveyed under: with the support annealed,
    // that of the stage it was evaluated in (its deme's checkpoint, or the tournament it
    // became a champion), as replay --from does; else 1.
    double support_scale = 1.0;
};

// What is surveyed, under which configuration, in words for the report's first line.
struct Survey {
    io::Config config;
    std::vector<Subject> subjects;
    std::string what;
};

// N random individuals drawn as deme 0 draws its initial population (stream (seed, 0),
// program then reals per individual), so the first P are that population.
Survey random_survey(const SurveyOptions& opt) {
    Survey survey{opt.config.load(), {}, {}};
    if (!(opt.programs >= 1 && opt.programs <= max_programs)) {
        throw UsageError("--programs " + std::to_string(opt.programs) + ": must be in [1, " +
                         std::to_string(max_programs) + "]");
    }
    const io::Config& config = survey.config;
    const std::uint64_t seed = static_cast<std::uint64_t>(opt.seed.value_or(config.run.seed));
    if (opt.seed && *opt.seed < 0) {
        throw UsageError("--seed " + std::to_string(*opt.seed) + ": must be at least 0");
    }
    const lgp::RegisterLayout& layout = io::mode_layout(config);
    std::vector<deme::RealGene> genes;
    if (io::evodyn_mode(config)) {
        const auto ranges = control::evodyn_real_ranges(config.episode.evodyn.max_torque,
                                                        config.episode.evodyn.amplitude_share,
                                                        config.episode.evodyn.rate_crossing_s);
        genes.assign(ranges.begin(), ranges.end());
    }
    lgp::Rng rng(seed, 0);
    for (std::int64_t k = 0; k < opt.programs; ++k) {
        Subject subject;
        subject.program = lgp::random_program(layout, config.evolution.initial_length, rng);
        subject.reals = deme::random_reals(genes, rng);
        survey.subjects.push_back(std::move(subject));
    }
    survey.what = std::to_string(opt.programs) +
                  " random programs (⟨L_i⟩ = " + std::to_string(config.evolution.initial_length) +
                  ", seed " + std::to_string(seed) + ")";
    return survey;
}

// A run's last population (each deme's committed checkpoint) or its champions, under the
// run's stored configuration with --set applied on top.
Survey run_survey(const SurveyOptions& opt) {
    if (!opt.config.file.empty()) {
        throw UsageError("--config goes without --from; --from uses the run's stored config "
                         "(--set still applies on top of it)");
    }
    const io::RunContents run = io::read_run_file(opt.from);
    Survey survey{
        io::load_config_text(run.metadata.config_toml, opt.from, opt.config.sets), {}, {}};
    const deme::SupportSchedule& schedule = survey.config.evolution.support_schedule;
    if (opt.champions) {
        for (const auto& deme : run.champions) {
            for (const io::ChampionRecord& record : deme) {
                survey.subjects.push_back({record.individual.program, record.individual.reals,
                                           schedule.scale(record.tournament)});
            }
        }
        if (survey.subjects.empty()) {
            throw UsageError(opt.from + " holds no champion yet");
        }
        survey.what = std::to_string(survey.subjects.size()) + " champions of " + opt.from;
        return survey;
    }
    const lgp::RegisterLayout& layout = io::mode_layout(survey.config);
    for (std::size_t deme = 0; deme < run.checkpoints.size(); ++deme) {
        const Population population =
            last_population(run, static_cast<int>(deme), opt.from, layout);
        for (const deme::Individual& individual : population.individuals) {
            survey.subjects.push_back(
                {individual.program, individual.reals, schedule.scale(population.tournament)});
        }
    }
    survey.what = "the population of " + std::to_string(run.checkpoints.size()) + " deme" +
                  (run.checkpoints.size() == 1 ? "" : "s") + " (" +
                  std::to_string(survey.subjects.size()) + " individuals) of " + opt.from;
    return survey;
}

// One episode's outcome, with F(i_c) when it lasted i_c steps.
struct Outcome {
    control::EpisodeResult result;
    std::optional<double> fitness_at_ic;
    sim::FootLifts feet;
    std::optional<double> xcom_margin; // EpisodeOptions::xcom_margin_at_end_m
};

// Quartiles and extremes of `values` (linear interpolation between order statistics).
struct Spread {
    std::size_t count = 0;
    std::array<double, 5> q{}; // min, p25, median, p75, max
    double mean = 0.0;
};

Spread spread_of(std::vector<double> values) {
    Spread s;
    s.count = values.size();
    if (values.empty()) {
        return s;
    }
    std::sort(values.begin(), values.end());
    double sum = 0.0;
    for (const double v : values) {
        sum += v;
    }
    s.mean = sum / static_cast<double>(values.size());
    const std::array<double, 5> at = {0.0, 0.25, 0.5, 0.75, 1.0};
    for (std::size_t k = 0; k < at.size(); ++k) {
        const double pos = at[k] * static_cast<double>(values.size() - 1);
        const auto lo = static_cast<std::size_t>(std::floor(pos));
        const std::size_t hi = std::min(lo + 1, values.size() - 1);
        s.q[k] = values[lo] + (pos - static_cast<double>(lo)) * (values[hi] - values[lo]);
    }
    return s;
}

std::string spread_json(const Spread& s) {
    JsonObject o;
    o.add("count", static_cast<std::int64_t>(s.count));
    if (s.count > 0) {
        o.add("mean", s.mean)
            .add("min", s.q[0])
            .add("p25", s.q[1])
            .add("median", s.q[2])
            .add("p75", s.q[3])
            .add("max", s.q[4]);
    }
    return o.str();
}

std::string spread_line(const char* name, const Spread& s) {
    char text[256];
    if (s.count == 0) {
        std::snprintf(text, sizeof text, "%-22s (none)\n", name);
    } else {
        std::snprintf(text, sizeof text, "%-22s %10.4g %10.4g %10.4g %10.4g %10.4g %10.4g\n", name,
                      s.q[0], s.q[1], s.q[2], s.q[3], s.q[4], s.mean);
    }
    return text;
}

std::string share_text(std::size_t part, std::size_t whole) {
    char text[64];
    std::snprintf(text, sizeof text, "%zu (%.1f %%)", part,
                  whole ? 100.0 * static_cast<double>(part) / static_cast<double>(whole) : 0.0);
    return text;
}

void run_survey_command(const SurveyOptions& opt) {
    if (opt.from.empty() && opt.champions) {
        throw UsageError("--champions goes with --from");
    }
    if (!opt.from.empty() && opt.seed) {
        throw UsageError("--seed goes without --from; it seeds the random programs");
    }
    Survey survey = opt.from.empty() ? random_survey(opt) : run_survey(opt);
    const control::EpisodeConfig& episode = survey.config.episode;
    const bool evodyn = io::evodyn_mode(survey.config);
    const std::int64_t ic = episode.termination.early_stop_ic;
    const double fc = episode.termination.early_stop_fc;
    const std::int64_t full_steps = control::steps_for(episode.termination.duration_s, episode);

    std::vector<Outcome> outcomes;
    outcomes.reserve(survey.subjects.size());
    const auto total = static_cast<std::int64_t>(survey.subjects.size());
    island::Progress progress(0, total, "episode");
    double best = -INFINITY;
    double sum = 0.0;
    std::vector<double> trace;
    control::EpisodeConfig staged = episode; // the support of a subject's stage
    for (const Subject& subject : survey.subjects) {
        staged.torso_support = episode.torso_support.scaled(subject.support_scale);
        trace.clear();
        control::EpisodeOptions options;
        options.fitness_trace = &trace;
        Outcome outcome;
        options.foot_lifts = &outcome.feet;
        options.xcom_margin_at_end_m = &outcome.xcom_margin;
        outcome.result =
            evodyn ? control::evaluate_evodyn(subject.program, subject.reals, staged, options)
                   : control::evaluate(subject.program, staged, options);
        if (static_cast<std::int64_t>(trace.size()) >= ic) {
            outcome.fitness_at_ic = trace[static_cast<std::size_t>(ic - 1)];
        }
        best = std::max(best, outcome.result.fitness);
        sum += outcome.result.fitness;
        outcomes.push_back(outcome);
        const auto done = static_cast<std::int64_t>(outcomes.size());
        if (progress.due(done)) {
            progress.show(done, done, best, sum / static_cast<double>(done), std::nullopt);
        }
    }
    progress.finish();

    // The distributions; blow-ups (worst fitness, no metrics) are counted, not spread.
    std::array<std::size_t, sim::termination_count> ended{};
    std::vector<double> fitness, duration, fall_time, distance, energy, at_ic, lifts, lift_height;
    // Each lifting episode's first lift: where its weight was (sim::FootLifts).
    std::vector<double> first_shift;
    std::vector<double> over_foot; // each episode's seconds with the weight over a foot
    std::size_t passed_ic = 0;
    std::size_t lifted = 0; // episodes with at least one foot lifted and set down
    // Episodes with a step forward (a lift set down ahead of the other foot), and those of
    // them that lasted T: §4.2's robot, upright for 20 s after "one or a few" steps.
    std::size_t stepped_ahead = 0;
    std::size_t lasted_stepping_ahead = 0;
    for (const Outcome& o : outcomes) {
        const control::EpisodeResult& r = o.result;
        ++ended[static_cast<std::size_t>(r.termination)];
        if (r.blew_up) {
            continue;
        }
        fitness.push_back(r.fitness);
        duration.push_back(r.duration_s);
        if (r.fell) {
            fall_time.push_back(r.duration_s);
        }
        distance.push_back(r.distance_m);
        energy.push_back(r.energy_j);
        lifts.push_back(static_cast<double>(o.feet.lifts));
        lift_height.push_back(o.feet.highest_m);
        lifted += o.feet.lifts > 0 ? 1 : 0;
        if (!o.feet.weight_shifts_m.empty()) {
            first_shift.push_back(o.feet.weight_shifts_m.front());
        }
        over_foot.push_back(r.weight_over_foot_s);
        if (o.feet.lifts_ahead > 0) {
            ++stepped_ahead;
            lasted_stepping_ahead += r.termination == sim::Termination::time_limit ? 1 : 0;
        }
        if (o.fitness_at_ic) {
            at_ic.push_back(*o.fitness_at_ic);
            passed_ic += *o.fitness_at_ic >= fc ? 1 : 0;
        }
    }
    const std::size_t n = outcomes.size();
    const std::size_t lasted = ended[static_cast<std::size_t>(sim::Termination::time_limit)];

    if (opt.json) {
        JsonObject terminations;
        for (std::size_t k = 0; k < ended.size(); ++k) {
            terminations.add(sim::termination_names[k], static_cast<std::int64_t>(ended[k]));
        }
        std::vector<std::string> rows;
        for (const Outcome& o : outcomes) {
            JsonObject row;
            row.add("fitness", o.result.fitness)
                .add("steps", o.result.steps)
                .add("duration_s", o.result.duration_s)
                .add("distance_m", o.result.distance_m)
                .add("energy_j", o.result.energy_j)
                .add("foot_lifts", o.feet.lifts)
                .add("max_foot_lift_m", o.feet.highest_m)
                .add("foot_lifts_ahead", o.feet.lifts_ahead)
                .add_raw("weight_shifts_m", json_array(o.feet.weight_shifts_m))
                .add_raw("first_step_ahead_s", json_number_or_null(o.result.first_step_ahead_s))
                .add("weight_over_foot_s", o.result.weight_over_foot_s)
                .add_raw("xcom_margin_at_end_m", json_number_or_null(o.xcom_margin))
                .add("termination", sim::termination_name(o.result.termination));
            if (o.fitness_at_ic) {
                row.add("fitness_at_ic", *o.fitness_at_ic);
            } else {
                row.add_raw("fitness_at_ic", "null");
            }
            rows.push_back(row.str());
        }
        std::cout << JsonObject()
                         .add("surveyed", survey.what)
                         .add("mode", io::run_mode_name(survey.config.run.mode))
                         .add("count", static_cast<std::int64_t>(n))
                         .add("duration_s", episode.termination.duration_s)
                         .add("full_steps", full_steps)
                         .add("lasted", static_cast<std::int64_t>(lasted))
                         .add("lasted_share", n ? static_cast<double>(lasted) / n : 0.0)
                         .add_raw("terminations", terminations.str())
                         .add("i_c", ic)
                         .add("F_c", fc)
                         .add("reached_ic", static_cast<std::int64_t>(at_ic.size()))
                         .add("passed_ic", static_cast<std::int64_t>(passed_ic))
                         .add("lifted", static_cast<std::int64_t>(lifted))
                         .add("stepped_ahead", static_cast<std::int64_t>(stepped_ahead))
                         .add("lasted_stepping_ahead",
                              static_cast<std::int64_t>(lasted_stepping_ahead))
                         .add_raw("fitness", spread_json(spread_of(fitness)))
                         .add_raw("duration", spread_json(spread_of(duration)))
                         .add_raw("fall_time", spread_json(spread_of(fall_time)))
                         .add_raw("distance", spread_json(spread_of(distance)))
                         .add_raw("energy", spread_json(spread_of(energy)))
                         .add_raw("fitness_at_ic", spread_json(spread_of(at_ic)))
                         .add_raw("foot_lifts", spread_json(spread_of(lifts)))
                         .add_raw("max_foot_lift", spread_json(spread_of(lift_height)))
                         .add_raw("first_weight_shift", spread_json(spread_of(first_shift)))
                         .add_raw("weight_over_foot", spread_json(spread_of(over_foot)))
                         .add_raw("episodes", json_array_of(std::span<const std::string>(rows),
                                                            [](const std::string& s) { return s; }))
                         .str()
                  << "\n";
        return;
    }
    std::cout << "surveyed    " << survey.what << ", " << io::run_mode_name(survey.config.run.mode)
              << " mode\n";
    std::cout << "lasted T    " << share_text(lasted, n) << " of " << n
              << " lasted T = " << episode.termination.duration_s << " s (" << full_steps
              << " steps)\n";
    std::cout << "ended by   ";
    for (std::size_t k = 0; k < ended.size(); ++k) {
        if (ended[k] > 0) {
            std::cout << " " << sim::termination_names[k] << " " << share_text(ended[k], n);
        }
    }
    std::cout << "\n";
    if (!evodyn) {
        std::cout << "Eq. 2       " << at_ic.size() << " reached step i_c = " << ic << ", "
                  << passed_ic << " of them with F(i_c) >= F_c = " << fc << "\n";
    }
    std::cout << "feet        " << share_text(lifted, n) << " lifted a foot by "
              << sim::FootLiftMeter::lift_m * 100 << " cm or more and set it down; "
              << stepped_ahead << " set one down more than " << sim::FootLiftMeter::ahead_m * 100
              << " cm ahead of the other, " << lasted_stepping_ahead << " of them lasting T\n";
    std::cout << "\n                              min        p25     median        p75        max"
                 "       mean\n";
    std::cout << spread_line("fitness F", spread_of(fitness))
              << spread_line("duration, s", spread_of(duration))
              << spread_line("time to a fall, s", spread_of(fall_time))
              << spread_line("distance, m", spread_of(distance))
              << spread_line("energy at the end, J", spread_of(energy))
              << spread_line("foot lifts", spread_of(lifts))
              << spread_line("highest foot lift, m", spread_of(lift_height))
              << spread_line("first lift's weight, m", spread_of(first_shift))
              << spread_line("weight over a foot, s", spread_of(over_foot));
    if (!evodyn) {
        std::cout << spread_line("F(i_c)", spread_of(at_ic));
    }
}

} // namespace

void add_survey_command(CLI::App& app) {
    auto opt = std::make_shared<SurveyOptions>();
    CLI::App* sub = app.add_subcommand(
        "survey",
        "Run many episodes under one configuration and report how they end: the share of "
        "each termination (fall, energy budget E_i, Eq. 2's early stop, T, blow-up), the "
        "share that lasts T, time to a fall, F at step i_c against F_c (Eq. 2), energy at the "
        "end, distance, and how often and how high the feet were lifted (steps, not shuffles), as "
        "quartiles. The subjects are N random programs drawn as deme 0 "
        "draws its initial population (expected length ⟨L_i⟩ = population.initial_length), or "
        "with --from a run's last population or its champions. For comparing readings of the "
        "paper (--set) before any evolution is run.");
    add_config_options(*sub, opt->config);
    sub->add_option("--programs", opt->programs,
                    "how many random programs (default 100); the first P are deme 0's initial "
                    "population for the same seed")
        ->type_name("N");
    sub->add_option("--seed", opt->seed, "seed of the random programs (default: run.seed)")
        ->type_name("S");
    sub->add_option("--from", opt->from,
                    "survey this run's last population (every deme's committed checkpoint) "
                    "under its stored configuration, --set applied on top; with the support "
                    "annealed (shaping.anneal_tournaments), each under the share of its "
                    "stage, as replay --from replays a champion")
        ->type_name("RUN.h5");
    sub->add_flag("--champions", opt->champions,
                  "with --from: every champion the run recorded instead of its population");
    sub->add_flag("--json", opt->json,
                  "print one JSON object: the counts, each distribution (count, mean, min, p25, "
                  "median, p75, max) and every episode");
    sub->callback([opt] { run_survey_command(*opt); });
}

} // namespace strider::app
