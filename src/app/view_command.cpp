// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// `strider view RUN.h5 | TRAJ.h5`: the episode replayed or read, written as the viewer's page.

#include "app/view_command.hpp"

#include "app/champion_replay.hpp"
#include "app/episode_report.hpp"
#include "app/usage_error.hpp"
#include "app/viewer_page.hpp"
#include "io/atomic_file.hpp"
#include "io/trajectory_file.hpp"

#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#ifndef STRIDER_THREE_JS
#define STRIDER_THREE_JS "/usr/share/javascript/three/three.min.js"
#endif

namespace strider::app {

namespace {

struct ViewOptions {
    std::string input;
    std::optional<int> deme;
    std::string compare;
    std::optional<int> compare_deme;
    std::string out = "walk.html";
    double fps = 60.0;
    std::string three_js = STRIDER_THREE_JS;
};

// What a file holds, as the viewer shows it: a trajectory as recorded, or a run's champion
// (deme `deme`'s with it) replayed here with a sample about every 1/fps s.
ViewedEpisode episode_of(const std::string& file, std::optional<int> deme, double fps) {
    if (io::is_trajectory_file(file)) {
        if (deme) {
            throw UsageError("--deme goes with a run file; " + file + " is a trajectory");
        }
        std::map<std::string, std::string> attributes;
        ViewedEpisode e{file, io::read_trajectory(file, &attributes), ""};
        if (const auto result = attributes.find("result"); result != attributes.end()) {
            e.result_json = result->second;
        }
        return e;
    }
    const ReplaySubject subject = champion_subject(file, deme, {});
    control::EpisodeOptions options;
    ViewedEpisode e;
    options.record = &e.trajectory;
    const double dt = subject.config.episode.world.dt;
    options.record_every = std::max<std::int64_t>(1, std::llround(1.0 / (fps * dt)));
    const control::EpisodeResult result = replay_episode(subject, options);
    e.label = (deme ? "deme " + std::to_string(*deme) + "'s champion of " : "champion of ") + file;
    e.result_json = episode_json(result);
    return e;
}

std::string read_text(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    if (!in || text.str().empty()) {
        throw UsageError("cannot read three.js from " + path +
                         " (Debian's libjs-three; scripts/setup.sh installs it, or give "
                         "--three-js FILE)");
    }
    return text.str();
}

void run_view(const ViewOptions& opt) {
    if (!(opt.fps > 0.0 && opt.fps <= 1000.0)) {
        throw UsageError("--fps " + std::to_string(opt.fps) + ": must be in (0, 1000]");
    }
    if (opt.compare_deme && opt.compare.empty()) {
        throw UsageError("--compare-deme goes with --compare");
    }
    io::check_writable(opt.out); // before any episode runs
    const std::string three = read_text(opt.three_js);
    std::vector<ViewedEpisode> episodes;
    episodes.push_back(episode_of(opt.input, opt.deme, opt.fps));
    std::string title = "strider view " + opt.input;
    if (!opt.compare.empty()) {
        episodes.push_back(episode_of(opt.compare, opt.compare_deme, opt.fps));
        title += " --compare " + opt.compare;
    }
    const std::string page = viewer_page(episodes, three, title);
    io::replace_file(opt.out, [&](const std::filesystem::path& temporary) {
        io::write_bytes(temporary, page, opt.out);
    });
    std::cout << "wrote " << opt.out << " (" << (page.size() + 512) / 1024 << " KiB";
    for (const ViewedEpisode& e : episodes) {
        const auto& s = e.trajectory.samples;
        std::cout << "; " << e.label << ": " << s.size() << " samples, "
                  << (s.empty() ? 0.0 : s.back().time) << " s";
    }
    std::cout << ")\n";
}

} // namespace

void add_view_command(CLI::App& app) {
    auto opt = std::make_shared<ViewOptions>();
    CLI::App* sub = app.add_subcommand(
        "view",
        "Write a 3-D gait viewer: one self-contained HTML file (three.js inlined, the "
        "trajectory embedded; it needs no network) that plays the episode with every body's "
        "shape and orientation, the ground with distance marks, the feet coloured while they "
        "touch, the centre of mass and its track, play/pause, speed ¼×…4×, a timeline, a "
        "following or fixed camera, and beside it the feet heights h(t) with the support "
        "phases and the distance d(t). A run file's champion is replayed here (its fitness, "
        "distance, speed and termination shown); a trajectory file (replay --record) is shown "
        "as recorded, as a stick figure when it has no orientations. walk.html#t=2.5 opens "
        "paused at 2.5 s.");
    sub->add_option("input", opt->input,
                    "a run file (evolve) or a trajectory file (replay --record)")
        ->required()
        ->type_name("RUN.h5|TRAJ.h5");
    sub->add_option("--deme", opt->deme, "with a run file: deme k's champion instead of the run's")
        ->type_name("k");
    sub->add_option("--compare", opt->compare,
                    "a second run or trajectory file, shown side by side with the first")
        ->type_name("RUN2.h5|TRAJ2.h5");
    sub->add_option("--compare-deme", opt->compare_deme,
                    "with --compare RUN2.h5: deme k's champion of that run")
        ->type_name("k");
    sub->add_option("--out", opt->out, "the HTML file to write (default walk.html)")
        ->type_name("walk.html");
    sub->add_option("--fps", opt->fps,
                    "a replayed run's samples per second of simulated time (default 60; "
                    "trajectory files keep their own)")
        ->type_name("N");
    sub->add_option("--three-js", opt->three_js,
                    "three.js to inline (default " STRIDER_THREE_JS ", Debian's libjs-three)")
        ->type_name("FILE");
    sub->callback([opt] { run_view(*opt); });
}

} // namespace strider::app
