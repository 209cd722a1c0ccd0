// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// `strider replay --program FILE`: one episode (ODE or EvoDyn mode), its metrics, and on
// request its trajectory.

#include "app/replay_command.hpp"

#include "app/champion_replay.hpp"
#include "app/config_options.hpp"
#include "app/episode_report.hpp"
#include "app/episode_setup.hpp"
#include "app/json.hpp"
#include "app/perturbations.hpp"
#include "app/real_lines.hpp"
#include "app/usage_error.hpp"
#include "control/episode.hpp"
#include "io/config.hpp"
#include "io/trajectory_file.hpp"

#include <bit>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace strider::app {

namespace {

// Longest replay: a day of simulated time (the paper's best walkers went on for 20 minutes).
constexpr double max_seconds = 86400.0;

struct ReplayOptions {
    std::string program;
    std::string reals;
    std::string from;
    std::optional<int> deme;
    ConfigOptions config;
    std::optional<double> seconds;
    bool no_budget = false;
    std::string stepper;
    std::optional<double> dt;
    std::optional<double> mass_scale;
    std::optional<double> friction_scale;
    std::vector<std::string> pushes;
    std::string record;
    std::int64_t record_every = 1;
    bool json = false;
};

// The program and configuration to replay: a program file with --config, or a run's
// champion with the configuration stored in its run file.
ReplaySubject subject_of(const ReplayOptions& opt) {
    if (opt.from.empty() == opt.program.empty()) {
        throw UsageError("give either --program FILE or --from RUN.h5");
    }
    if (opt.program.empty()) {
        if (!opt.config.file.empty() || !opt.reals.empty()) {
            throw UsageError(std::string(opt.reals.empty() ? "--config" : "--reals") +
                             " goes with --program; --from uses the run's stored config and "
                             "champion");
        }
        return champion_subject(opt.from, opt.deme, opt.config.sets);
    }
    if (opt.deme) {
        throw UsageError("--deme goes with --from");
    }
    io::Config config = opt.config.load();
    if (!io::evodyn_mode(config) && !opt.reals.empty()) {
        throw UsageError("--reals goes with run.mode = \"evodyn\"; ODE mode has no reals");
    }
    lgp::Program program = load_mode_program(opt.program, io::mode_layout(config).name);
    std::vector<double> reals;
    if (io::evodyn_mode(config)) {
        // --reals wins over the program file's own '# real' lines, which are then not read.
        std::optional<std::vector<double>> own;
        if (opt.reals.empty()) {
            own = read_real_lines(opt.program);
        }
        if (opt.reals.empty() && !own) {
            throw UsageError("run.mode = \"evodyn\" needs the 84 reals of the program's "
                             "individual (A_i, k_i, δ_i and their rates c): --reals FILE, or "
                             "'# real NAME = VALUE' lines in " +
                             opt.program + " as strider export writes them");
        }
        reals = own ? std::move(*own) : load_reals_file(opt.reals);
    }
    return {std::move(config), std::move(program), std::move(reals), std::nullopt};
}

void run_replay(const ReplayOptions& opt) {
    ReplaySubject subject = subject_of(opt);
    io::Config& config = subject.config;
    control::EpisodeConfig& episode = config.episode;
    if (!opt.stepper.empty()) {
        episode.world.stepper = opt.stepper == "world" ? sim::Stepper::world : sim::Stepper::quick;
    }
    if (opt.dt) {
        app::change_step_length(episode, *opt.dt); // the checked one
    }
    if (opt.mass_scale) {
        scale_mass(episode, *opt.mass_scale);
    }
    if (opt.friction_scale) {
        scale_friction(episode, *opt.friction_scale);
    }
    for (const std::string& text : opt.pushes) {
        episode.pushes.push_back(parse_push(text));
    }
    if (opt.seconds && !(*opt.seconds > 0.0 && *opt.seconds <= max_seconds)) {
        throw UsageError("--seconds " + std::to_string(*opt.seconds) + ": must be in (0, " +
                         std::to_string(static_cast<int>(max_seconds)) + "] s");
    }
    if (opt.record_every < 1) {
        throw UsageError("--record-every " + std::to_string(opt.record_every) +
                         ": must be at least 1");
    }
    if (!opt.record.empty()) {
        io::check_writable(opt.record); // before the episode, not after it
    }

    control::EpisodeOptions options;
    options.seconds = opt.seconds;
    options.no_budget = opt.no_budget;
    sim::FootLifts feet;
    options.foot_lifts = &feet;
    std::optional<double> fell_after_t;
    options.fell_after_t_s = &fell_after_t;
    std::optional<double> xcom_margin;
    options.xcom_margin_at_end_m = &xcom_margin;
    sim::Trajectory trajectory;
    if (!opt.record.empty()) {
        options.record = &trajectory;
        options.record_every = opt.record_every;
    }
    const control::EpisodeResult result = replay_episode(subject, options);
    if (!opt.record.empty()) {
        io::write_trajectory(opt.record, trajectory, trajectory_attributes(subject, result));
    }
    JsonObject json = episode_json_object(result)
                          .add("foot_lifts", feet.lifts)
                          .add("max_foot_lift_m", feet.highest_m)
                          .add("foot_lifts_ahead", feet.lifts_ahead)
                          .add_raw("step_lengths_m", json_array(feet.step_lengths_m))
                          .add_raw("weight_shifts_m", json_array(feet.weight_shifts_m))
                          .add_raw("fell_after_t_s", json_number_or_null(fell_after_t))
                          .add_raw("xcom_margin_at_end_m", json_number_or_null(xcom_margin));
    char feet_line[128];
    std::snprintf(feet_line, sizeof feet_line,
                  "feet         %lld lifts (highest %.4f m), %lld set down ahead of the other "
                  "foot\n",
                  static_cast<long long>(feet.lifts), feet.highest_m,
                  static_cast<long long>(feet.lifts_ahead));
    std::string text = episode_text(result) + feet_line;
    if (!feet.step_lengths_m.empty()) {
        const auto signed_list = [](const std::vector<double>& values) {
            std::string list;
            for (const double v : values) {
                char one[32];
                std::snprintf(one, sizeof one, " %+.3f", v);
                list += one;
            }
            return list;
        };
        text += "steps, m    " + signed_list(feet.step_lengths_m) + "\n";
        text += "weight, m   " + signed_list(feet.weight_shifts_m) +
                " (toward the stance foot, at each lift)\n";
    }
    if (fell_after_t) {
        char line[96];
        std::snprintf(line, sizeof line,
                      "after T      fell at %.3f s (fitness.fall_watch_s: F as for a fall)\n",
                      *fell_after_t);
        text += line;
    }
    if (xcom_margin) {
        char line[128];
        std::snprintf(line, sizeof line, "at the end   XCoM %.3f m %s the feet's support%s\n",
                      std::abs(*xcom_margin), *xcom_margin > 0.0 ? "inside" : "outside",
                      *xcom_margin > 0.0 || !subject.config.episode.gated_speed.balanced_end
                          ? ""
                          : " (fitness.balanced_end: F as for a fall)");
        text += line;
    }
    if (subject.recorded_fitness) {
        // A run's champion must come out as the run recorded it, bit for bit.
        const bool same = std::bit_cast<std::uint64_t>(result.fitness) ==
                          std::bit_cast<std::uint64_t>(*subject.recorded_fitness);
        json.add("recorded_fitness", *subject.recorded_fitness).add("reproduced", same);
        text += "recorded     " + json_number(*subject.recorded_fitness) +
                (same ? " (reproduced exactly)\n" : " (NOT reproduced)\n");
    }
    std::cout << (opt.json ? json.str() + "\n" : text);
}

} // namespace

void add_replay_command(CLI::App& app) {
    auto opt = std::make_shared<ReplayOptions>();
    CLI::App* sub = app.add_subcommand(
        "replay",
        "Run one episode. ODE mode (§3.1): the program drives the 26-DOF humanoid from the "
        "start pose, every K steps reading joint angles and sensors and setting motor "
        "directions, until the time limit T, a fall, the energy budget E_i, the early stop of "
        "Eq. 2 or a numerical blow-up ends it. EvoDyn mode (§3.2, run.mode = \"evodyn\", "
        "e.g. --config configs/paper-evodyn.toml): the program and its 84 reals drive the "
        "14-DOF biped with the torques A_i sin(k_i t + δ_i) of Eq. 6, the program setting "
        "the rates of A_i, k_i, δ_i (Eq. 7) every K steps, until T, a fall, the upper body "
        "below the waist, an optional limit or a blow-up ends it. Prints the fitness "
        "(Eq. 5 or 8) and metrics.");
    sub->add_option("--program", opt->program,
                    "program file for the configuration's layout: ode or evodyn, or either with "
                    "sensor extensions such as ode+tilt+clock or evodyn+tilt (see strider "
                    "program --help); a file without a '# layout:' header is read as the "
                    "configuration's. In "
                    "EvoDyn mode without --reals, its '# real NAME = VALUE' lines (strider "
                    "export --format text writes them) give the 84 reals")
        ->type_name("FILE");
    sub->add_option("--reals", opt->reals,
                    "EvoDyn mode: the individual's 84 reals, one number per line ('#' starts a "
                    "comment): A_1…A_14, k_1…k_14, δ_1…δ_14, then their rate constants c in the "
                    "same order (docs/episode.md); used instead of the program file's '# real' "
                    "lines when it has them")
        ->type_name("FILE");
    sub->add_option("--from", opt->from,
                    "replay the champion of this run file with the configuration stored in it "
                    "(instead of --program, --reals and --config); the JSON then adds "
                    "recorded_fitness and reproduced")
        ->type_name("RUN.h5");
    sub->add_option("--deme", opt->deme, "with --from: the champion of deme k instead of the run's")
        ->type_name("k");
    add_config_options(*sub, opt->config);
    sub->add_option("--seconds", opt->seconds,
                    "simulate this long instead of T (may be far longer than T, up to a day)")
        ->type_name("S");
    sub->add_flag("--no-budget", opt->no_budget,
                  "turn off the energy budget E_i and the early stop of Eq. 2, for long replays "
                  "(ODE mode; EvoDyn mode has neither)");
    sub->add_option("--stepper", opt->stepper,
                    "ODE stepper: quick (dWorldQuickStep) or world (dWorldStep)")
        ->check(CLI::IsMember({"quick", "world"}))
        ->type_name("quick|world");
    sub->add_option("--dt", opt->dt,
                    "step length in s; the control interval (K·dt) and the contact spring and "
                    "damper stay as they are, so the physics and the control rate do not change")
        ->type_name("X");
    sub->add_option("--mass-scale", opt->mass_scale,
                    "the robot's mass (model.mass, every segment with it) times X, in [0.1, "
                    "10]: does a gait survive ±5 % (0.95, 1.05)?")
        ->type_name("X");
    sub->add_option("--friction-scale", opt->friction_scale,
                    "the ground's Coulomb friction μ (world.contact.friction) times X, in [0, "
                    "100]: does it survive 0.7–1.3?")
        ->type_name("X");
    sub->add_option("--push", opt->pushes,
                    "push the torso with a horizontal force of FX, FY newtons (world x forward, "
                    "y left) for 0.1 s from T s, e.g. --push 5:200,0; repeat for more")
        ->type_name("T:FX,FY");
    sub->add_option("--record", opt->record,
                    "write the trajectory (centre of mass, pelvis, feet, joint angles, foot "
                    "contacts, and every body's position and joint's anchor for stick figures) "
                    "to this HDF5 file, H5MD style (docs/trajectory-format.md)")
        ->type_name("traj.h5");
    sub->add_option("--record-every", opt->record_every, "record every N steps (default 1)")
        ->type_name("N");
    sub->add_flag("--json", opt->json,
                  "print one JSON object: fitness, steps, duration_s, distance_m, "
                  "mean_speed_mps, energy_j, termination, fell, blew_up, state_hash, "
                  "first_step_ahead_s (when the first lift came down more than 5 cm ahead of "
                  "the other foot, s; null without one), weight_over_foot_s (the seconds "
                  "with the centre of mass over a foot while both feet were down, each "
                  "counted by its share of the way from the feet's midpoint), foot_lifts, "
                  "max_foot_lift_m, foot_lifts_ahead (lifts set down more than 5 cm ahead of "
                  "the other foot), step_lengths_m (each lift's touchdown x less the other "
                  "foot's), weight_shifts_m (each lift's centre of mass, when the foot rose, "
                  "along y from the feet's midpoint toward the other foot) and fell_after_t_s "
                  "(with fitness.fall_watch_s, when the robot fell "
                  "in the seconds watched after T; else null) and xcom_margin_at_end_m (how "
                  "far inside its feet's support the extrapolated centre of mass was at the "
                  "end, m, negative outside, what fitness.balanced_end reads; null after an "
                  "early end or a fall in the watch)");
    sub->callback([opt] { run_replay(*opt); });
}

} // namespace strider::app
