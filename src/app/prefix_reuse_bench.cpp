// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// How much of an offspring's episode is its parent's: episodes are deterministic, so a
// child whose motor signals (ODE mode) or held torques (EvoDyn mode) equal a parent's
// for the first d control updates has that parent's episode, bit for bit, for its first
// d·K steps; only the rest would need simulating. A real deme evolves (its cache off,
// so that every child is simulated and recorded) and each child is compared with both
// of its parents.

#include "app/prefix_reuse_bench.hpp"

#include "app/config_options.hpp"
#include "app/episode_setup.hpp"
#include "app/json.hpp"
#include "control/episode.hpp"
#include "control/evodyn_episode.hpp"
#include "deme/evaluation_cache.hpp"
#include "island/deme_setup.hpp"
#include "lgp/effective.hpp"
#include "lgp/vrm.hpp"
#include "sim/biped14.hpp"
#include "sim/humanoid26.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace strider::app {

namespace {

struct PrefixOptions {
    ConfigOptions config;
    std::int64_t tournaments = 0; // 0: the config's budget
    bool json = false;
};

// What an episode fed into the physics at each control update, and how long it ran.
struct Trace {
    std::vector<std::int8_t> signals; // ODE mode: humanoid26_dofs per update
    std::vector<double> torques;      // EvoDyn mode: biped14_dofs per update
    std::int64_t steps = 0;
};

// The mode's episodes, each recorded under the key of its effective code and reals.
class RecordingEvaluator final : public deme::Evaluator {
public:
    RecordingEvaluator(const io::Config& config, const lgp::RegisterLayout& layout)
        : episode_(config.episode), support_(config.episode.torso_support), layout_(layout),
          evodyn_(io::evodyn_mode(config)) {}

    control::EpisodeResult evaluate(const lgp::Program& effective,
                                    const std::vector<double>& reals) override {
        Trace trace;
        control::EpisodeOptions options;
        control::EpisodeResult result;
        const lgp::DecodedProgram program(effective, layout_);
        if (evodyn_) {
            options.torques = &trace.torques;
            result = control::evaluate_evodyn(program, reals, episode_, options);
        } else {
            options.signals = &trace.signals;
            result = control::evaluate(program, episode_, options);
        }
        trace.steps = result.steps;
        traces_[deme::EvaluationCache::key(effective, reals)] = std::move(trace);
        return result;
    }
    void set_support_scale(double factor) override {
        episode_.torso_support = support_.scaled(factor);
        traces_.clear(); // episodes under another support are other episodes
    }

    const Trace* find(std::uint64_t key) const {
        const auto it = traces_.find(key);
        return it == traces_.end() ? nullptr : &it->second;
    }
    // Keeps the traces of `keys` only (the population's: the parents to come).
    void keep(const std::set<std::uint64_t>& keys) {
        std::erase_if(traces_, [&](const auto& entry) { return !keys.contains(entry.first); });
    }

private:
    control::EpisodeConfig episode_;
    sim::TorsoSupport support_;
    const lgp::RegisterLayout& layout_;
    bool evodyn_;
    std::map<std::uint64_t, Trace> traces_;
};

// The first control update at which `child` fed the physics something else than
// `parent`; the child's number of updates when it never did.
template <typename T>
std::size_t first_difference(const std::vector<T>& child, const std::vector<T>& parent,
                             std::size_t width) {
    const std::size_t common = std::min(child.size(), parent.size());
    for (std::size_t i = 0; i < common; ++i) {
        if (child[i] != parent[i]) {
            return i / width;
        }
    }
    return child.size() / width;
}

// Snapshot spacings M (control updates) reported: reuse restores the snapshot at or
// before the divergence, so a child reuses ⌊d / M⌋ · M · K steps.
constexpr std::array<std::size_t, 3> spacings{1, 10, 50};

struct Tally {
    std::int64_t children = 0;
    std::int64_t steps = 0;                             // the children's world steps
    std::array<std::int64_t, spacings.size()> reused{}; // at each spacing, best parent
    std::int64_t reused_first_parent = 0;               // M = 1, parent 1 only
    std::int64_t reused_whole = 0; // by children whose whole episode is a parent's
    // Divergence update d: 0, 1, 2–9, 10–99, ≥ 100, never (the whole episode).
    std::array<std::int64_t, 6> by_update{};
    // Share of the child's steps reusable (M = 1): 0, (0, ¼], (¼, ½], (½, ¾], (¾, 1].
    std::array<std::int64_t, 5> by_share{};
};

void count(Tally& t, std::int64_t child_steps, std::size_t d, std::size_t d_first, bool whole,
           int interval) {
    ++t.children;
    t.steps += child_steps;
    t.reused_whole += whole ? child_steps : 0;
    for (std::size_t m = 0; m < spacings.size(); ++m) {
        const auto updates = static_cast<std::int64_t>(d / spacings[m] * spacings[m]);
        t.reused[m] += whole ? child_steps : std::min(child_steps, updates * interval);
    }
    t.reused_first_parent += std::min(child_steps, static_cast<std::int64_t>(d_first) * interval);
    const std::size_t bucket = whole ? 5 : d == 0 ? 0 : d == 1 ? 1 : d < 10 ? 2 : d < 100 ? 3 : 4;
    ++t.by_update[bucket];
    const double share =
        child_steps > 0
            ? static_cast<double>(
                  whole ? child_steps
                        : std::min(child_steps, static_cast<std::int64_t>(d) * interval)) /
                  static_cast<double>(child_steps)
            : 0.0;
    const std::size_t s = share <= 0.0    ? 0
                          : share <= 0.25 ? 1
                          : share <= 0.5  ? 2
                          : share <= 0.75 ? 3
                                          : 4;
    ++t.by_share[s];
}

double ratio(std::int64_t a, std::int64_t b) {
    return b > 0 ? static_cast<double>(a) / static_cast<double>(b) : 0.0;
}

JsonObject tally_json(const Tally& t) {
    JsonObject o;
    o.add("children", t.children).add("steps", t.steps);
    for (std::size_t m = 0; m < spacings.size(); ++m) {
        const std::string name = "saved_share_every_" + std::to_string(spacings[m]);
        o.add(name, ratio(t.reused[m], t.steps));
    }
    o.add("saved_share_first_parent", ratio(t.reused_first_parent, t.steps));
    o.add("saved_share_whole_episodes", ratio(t.reused_whole, t.steps));
    const char* updates[] = {"0", "1", "2-9", "10-99", "100+", "never"};
    JsonObject u;
    for (std::size_t i = 0; i < t.by_update.size(); ++i) {
        u.add(updates[i], t.by_update[i]);
    }
    const char* shares[] = {"0", "0-25%", "25-50%", "50-75%", "75-100%"};
    JsonObject s;
    for (std::size_t i = 0; i < t.by_share.size(); ++i) {
        s.add(shares[i], t.by_share[i]);
    }
    return o.add_raw("divergence_update", u.str()).add_raw("reusable_share", s.str());
}

void print_tally(const char* title, const Tally& t) {
    std::printf("%s: %lld children, %lld world steps\n", title, static_cast<long long>(t.children),
                static_cast<long long>(t.steps));
    std::printf("  steps saved, snapshot every 1 / 10 / 50 updates: %.1f %% / %.1f %% / %.1f %%"
                " (parent 1 only, every update: %.1f %%)\n",
                100.0 * ratio(t.reused[0], t.steps), 100.0 * ratio(t.reused[1], t.steps),
                100.0 * ratio(t.reused[2], t.steps), 100.0 * ratio(t.reused_first_parent, t.steps));
    std::printf("  of which by children whose whole episode is a parent's: %.1f %%\n",
                100.0 * ratio(t.reused_whole, t.steps));
    std::printf("  first differing update: 0: %lld, 1: %lld, 2-9: %lld, 10-99: %lld, 100+: %lld,"
                " never: %lld\n",
                static_cast<long long>(t.by_update[0]), static_cast<long long>(t.by_update[1]),
                static_cast<long long>(t.by_update[2]), static_cast<long long>(t.by_update[3]),
                static_cast<long long>(t.by_update[4]), static_cast<long long>(t.by_update[5]));
    std::printf("  share of the episode reusable: 0: %lld, to 25 %%: %lld, to 50 %%: %lld, "
                "to 75 %%: %lld, to 100 %%: %lld\n",
                static_cast<long long>(t.by_share[0]), static_cast<long long>(t.by_share[1]),
                static_cast<long long>(t.by_share[2]), static_cast<long long>(t.by_share[3]),
                static_cast<long long>(t.by_share[4]));
}

void run_prefix_bench(const PrefixOptions& opt) {
    io::Config config = opt.config.load();
    config.evolution.cache = false; // every child simulated, and so recorded
    if (opt.tournaments > 0) {
        config.evolution.tournaments = opt.tournaments;
        config.evolution.generations = opt.tournaments;
    }
    island::set_real_genes(config);
    const lgp::RegisterLayout& layout = io::mode_layout(config);
    RecordingEvaluator evaluator(config, layout);
    const std::unique_ptr<deme::DemeCore> deme = island::make_deme(config, layout, 0, evaluator);
    const bool evodyn = io::evodyn_mode(config);
    const std::size_t width = evodyn ? sim::biped14_dofs : sim::humanoid26_dofs;
    const int interval = control::control_interval_steps(config.episode);
    const auto key_of = [&](const deme::Individual& i) {
        return deme::EvaluationCache::key(lgp::effective_program(i.program, layout), i.reals);
    };

    deme->initialise();
    Tally all;     // every child
    Tally changed; // children whose effective code or reals differ from both parents'
    std::int64_t missing = 0;
    while (!deme->budget_spent()) {
        std::map<std::uint64_t, std::uint64_t> before; // id → key, the parents to be
        for (const deme::Individual& i : deme->population()) {
            before.emplace(i.id, key_of(i));
        }
        deme->step();
        std::set<std::uint64_t> keys;
        for (const deme::Individual& child : deme->population()) {
            const std::uint64_t key = key_of(child);
            keys.insert(key);
            if (before.contains(child.id)) {
                continue;
            }
            const Trace* c = evaluator.find(key);
            std::array<const Trace*, 2> parents{};
            std::array<std::uint64_t, 2> parent_keys{};
            for (std::size_t k = 0; k < 2; ++k) {
                const auto it = before.find(child.parents[k]);
                if (it != before.end()) {
                    parent_keys[k] = it->second;
                    parents[k] = evaluator.find(it->second);
                }
            }
            if (c == nullptr || parents[0] == nullptr || parents[1] == nullptr) {
                ++missing; // a support stage emptied the traces
                continue;
            }
            std::array<std::size_t, 2> d{};
            for (std::size_t k = 0; k < 2; ++k) {
                d[k] = evodyn ? first_difference(c->torques, parents[k]->torques, width)
                              : first_difference(c->signals, parents[k]->signals, width);
            }
            const std::size_t best = std::max(d[0], d[1]);
            const std::size_t updates = (evodyn ? c->torques.size() : c->signals.size()) / width;
            const bool whole = best >= updates;
            count(all, c->steps, best, d[0], whole, interval);
            if (key != parent_keys[0] && key != parent_keys[1]) {
                count(changed, c->steps, best, d[0], whole, interval);
            }
        }
        evaluator.keep(keys);
        if (!opt.json && deme->counters().tournaments % 100 == 0) {
            std::fprintf(stderr, "tournament %lld: %.1f %% of %lld children's steps reusable\n",
                         static_cast<long long>(deme->counters().tournaments),
                         100.0 * ratio(all.reused[0], all.steps),
                         static_cast<long long>(all.children));
        }
    }
    if (opt.json) {
        std::cout << JsonObject()
                         .add("mode", evodyn ? "evodyn" : "ode")
                         .add("tournaments", deme->counters().tournaments)
                         .add("interval_steps", static_cast<std::int64_t>(interval))
                         .add("skipped", missing)
                         .add_raw("all", tally_json(all).str())
                         .add_raw("changed", tally_json(changed).str())
                         .str()
                  << "\n";
        return;
    }
    std::printf("%s mode, %lld tournaments, K = %d steps\n", evodyn ? "EvoDyn" : "ODE",
                static_cast<long long>(deme->counters().tournaments), interval);
    print_tally("every child", all);
    print_tally("children whose effective code differs from both parents'", changed);
}

} // namespace

void add_prefix_reuse_bench(CLI::App& bench) {
    auto opt = std::make_shared<PrefixOptions>();
    CLI::App* sub = bench.add_subcommand(
        "prefix-reuse",
        "Evolve one deme of the config (its cache off) and, for every child, find the first "
        "control update at which its motor signals (ODE mode) or held torques (EvoDyn mode) "
        "differ from each parent's: up to there the child's episode is the parent's, bit for "
        "bit. Prints the share of the children's world steps a snapshot every 1, 10 or 50 "
        "updates would let them reuse (the better parent; parent 1 alone), and how the first "
        "differing update and the reusable share are distributed.");
    sub->add_option("--tournaments", opt->tournaments,
                    "tournaments (steady state) or generations (generational) to run; default: "
                    "the config's budget")
        ->type_name("N");
    add_config_options(*sub, opt->config);
    sub->add_flag("--json", opt->json,
                  "print one JSON object: mode, tournaments, interval_steps, skipped, and for "
                  "all children and for those that differ from both parents: children, steps, "
                  "saved_share_every_1/10/50, saved_share_first_parent, "
                  "saved_share_whole_episodes, divergence_update and reusable_share counts");
    sub->callback([opt] { run_prefix_bench(*opt); });
}

} // namespace strider::app
