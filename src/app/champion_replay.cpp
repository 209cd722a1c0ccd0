// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Replaying a subject: a run's champion loaded from its file, one episode in its mode.

#include "app/champion_replay.hpp"

#include "app/episode_report.hpp"
#include "app/episode_setup.hpp"
#include "app/json.hpp"
#include "app/run_champion.hpp"
#include "control/evodyn_episode.hpp"
#include "io/run_file.hpp"
#include "lgp/register_layout.hpp"
#include "lgp/text_format.hpp"

namespace strider::app {

ReplaySubject champion_subject(const std::string& file, std::optional<int> deme,
                               const std::vector<std::string>& sets) {
    const io::RunContents run = io::read_run_file(file);
    const io::ChampionRecord& champion = chosen_champion(run, deme, file);
    io::Config config = io::load_config_text(run.metadata.config_toml, file, sets);
    // With the support annealed, the champion was evaluated under its stage's share.
    sim::TorsoSupport& support = config.episode.torso_support;
    support = support.scaled(config.evolution.support_schedule.scale(champion.tournament));
    return {std::move(config), champion.individual.program, champion.individual.reals,
            champion.individual.fitness()};
}

control::EpisodeResult replay_episode(const ReplaySubject& subject,
                                      const control::EpisodeOptions& options) {
    const control::EpisodeConfig& episode = subject.config.episode;
    return io::evodyn_mode(subject.config)
               ? control::evaluate_evodyn(subject.program, subject.reals, episode, options)
               : control::evaluate(subject.program, episode, options);
}

std::map<std::string, std::string> trajectory_attributes(const ReplaySubject& subject,
                                                         const control::EpisodeResult& result) {
    const io::Config& config = subject.config;
    std::map<std::string, std::string> meta = {
        {"program", lgp::format_program_text(subject.program, io::mode_layout(config))},
        {"config", io::format_config(config)},
        {"result", episode_json(result)}};
    if (io::evodyn_mode(config)) {
        std::string reals;
        for (const double x : subject.reals) {
            reals += json_number(x) + "\n";
        }
        meta.emplace("reals", reals);
    }
    return meta;
}

} // namespace strider::app
