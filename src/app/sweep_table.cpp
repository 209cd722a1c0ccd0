// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Table 5 of a sweep, from the run files alone.

#include "app/sweep_table.hpp"

#include "app/usage_error.hpp"
#include "io/config.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace strider::app {

namespace {

using Parameters = std::vector<std::pair<std::string, io::ConfigValue>>;

// The varied keys of one run, in `varied` order.
Parameters varied_parameters(const RunSummary& run, const std::vector<std::string>& varied) {
    Parameters out;
    for (const std::string& key : varied) {
        const auto it = std::find_if(run.parameters.begin(), run.parameters.end(),
                                     [&](const auto& p) { return p.first == key; });
        out.emplace_back(key, it->second);
    }
    return out;
}

bool parameters_less(const Parameters& a, const Parameters& b) {
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (value_less(a[i].second, b[i].second)) {
            return true;
        }
        if (value_less(b[i].second, a[i].second)) {
            return false;
        }
    }
    return false;
}

// For every varied key, the value most settings share (ties: the smallest).
Parameters default_setting(const std::vector<Setting>& settings,
                           const std::vector<std::string>& varied) {
    Parameters out;
    for (std::size_t k = 0; k < varied.size(); ++k) {
        std::vector<std::pair<io::ConfigValue, int>> counts;
        for (const Setting& s : settings) {
            const io::ConfigValue& v = s.parameters[k].second;
            const auto it = std::find_if(counts.begin(), counts.end(),
                                         [&](const auto& c) { return c.first == v; });
            if (it == counts.end()) {
                counts.emplace_back(v, 1);
            } else {
                ++it->second;
            }
        }
        std::sort(counts.begin(), counts.end(), [](const auto& a, const auto& b) {
            return a.second != b.second ? a.second > b.second : value_less(a.first, b.first);
        });
        out.emplace_back(varied[k], counts.front().first);
    }
    return out;
}

void mark_partitions(std::vector<Setting>& settings, const Parameters& defaults) {
    for (std::size_t k = 0; k < defaults.size(); ++k) {
        std::vector<Setting*> members;
        for (Setting& s : settings) {
            bool member = true;
            for (std::size_t j = 0; j < defaults.size(); ++j) {
                member = member && (j == k || s.parameters[j].second == defaults[j].second);
            }
            if (member) {
                members.push_back(&s);
                s.partitions.push_back(defaults[k].first);
            }
        }
        const std::pair<const char*, double Setting::*> columns[] = {
            {"max_f_max", &Setting::max_f_max},
            {"mean_f_max", &Setting::mean_f_max},
            {"mean_f_avg", &Setting::mean_f_avg}};
        for (Setting* s : members) {
            std::vector<std::string> best;
            for (const auto& [name, column] : columns) {
                const bool is_best = std::all_of(members.begin(), members.end(), [&](Setting* o) {
                    return o->*column <= s->*column;
                });
                if (is_best) {
                    best.emplace_back(name);
                }
            }
            s->best_in.emplace_back(defaults[k].first, std::move(best));
        }
    }
}

void compute_figures(Setting& s, const std::vector<RunSummary>& runs) {
    std::vector<double> f_max;
    double f_avg_sum = 0.0;
    for (const std::size_t r : s.runs) {
        f_max.push_back(runs[r].f_max);
        f_avg_sum += runs[r].f_avg;
    }
    const double n = static_cast<double>(f_max.size());
    s.max_f_max = *std::max_element(f_max.begin(), f_max.end());
    s.mean_f_max = std::accumulate(f_max.begin(), f_max.end(), 0.0) / n;
    s.mean_f_avg = f_avg_sum / n;
    if (f_max.size() > 1) {
        // The paper's s(f_max) is the sample deviation: Table 5's first row (max 5728,
        // mean 4635, s 1777) admits three fitness values only with n − 1.
        double squares = 0.0;
        for (const double f : f_max) {
            squares += (f - s.mean_f_max) * (f - s.mean_f_max);
        }
        s.s_f_max = std::sqrt(squares / (n - 1.0));
    }
}

} // namespace

bool value_less(const io::ConfigValue& a, const io::ConfigValue& b) {
    const auto number = [](const io::ConfigValue& v) -> std::optional<double> {
        if (const auto* i = std::get_if<std::int64_t>(&v)) {
            return static_cast<double>(*i);
        }
        if (const auto* d = std::get_if<double>(&v)) {
            return *d;
        }
        if (const auto* b = std::get_if<bool>(&v)) {
            return *b ? 1.0 : 0.0;
        }
        return std::nullopt;
    };
    const auto na = number(a);
    const auto nb = number(b);
    if (na && nb) {
        return *na < *nb;
    }
    if (a.index() != b.index()) {
        return a.index() < b.index(); // none, then numbers, then strings
    }
    return io::format_value(a) < io::format_value(b);
}

bool is_run_identity_key(const std::string& key) {
    return key == "run.seed" || key == "run.output";
}

RunSummary summarise_run(const std::string& file) {
    RunSummary run;
    run.file = file;
    run.contents = io::read_run_file(file);
    const io::Config config = io::load_config_text(run.contents.metadata.config_toml, file);
    for (const io::ConfigKey& key : io::config_keys()) {
        run.parameters.emplace_back(key.name, key.get(config));
    }
    const auto& stats = run.contents.stats;
    if (stats.empty() ||
        std::any_of(stats.begin(), stats.end(), [](const auto& rows) { return rows.empty(); })) {
        throw UsageError(file + ": a deme has no statistics yet; nothing to report");
    }
    run.tournaments = stats.front().back().tournament;
    run.f_max = stats.front().back().best;
    double mean_sum = 0.0;
    for (const auto& rows : stats) {
        run.tournaments = std::min(run.tournaments, rows.back().tournament);
        run.f_max = std::max(run.f_max, rows.back().best);
        mean_sum += rows.back().mean;
    }
    run.f_avg = mean_sum / static_cast<double>(stats.size());
    return run;
}

SweepTable make_sweep_table(const std::vector<RunSummary>& runs) {
    SweepTable table;
    for (const io::ConfigKey& key : io::config_keys()) {
        if (is_run_identity_key(key.name) || runs.empty()) {
            continue;
        }
        const auto value_of = [&](const RunSummary& r) {
            return std::find_if(r.parameters.begin(), r.parameters.end(),
                                [&](const auto& p) { return p.first == key.name; })
                ->second;
        };
        const io::ConfigValue first = value_of(runs.front());
        if (std::any_of(runs.begin(), runs.end(),
                        [&](const RunSummary& r) { return !(value_of(r) == first); })) {
            table.varied.push_back(key.name);
        }
    }
    for (std::size_t r = 0; r < runs.size(); ++r) {
        Parameters p = varied_parameters(runs[r], table.varied);
        const auto it = std::find_if(table.settings.begin(), table.settings.end(),
                                     [&](const Setting& s) { return s.parameters == p; });
        if (it == table.settings.end()) {
            Setting setting;
            setting.parameters = std::move(p);
            setting.runs = {r};
            table.settings.push_back(std::move(setting));
        } else {
            it->runs.push_back(r);
        }
    }
    std::stable_sort(table.settings.begin(), table.settings.end(),
                     [](const Setting& a, const Setting& b) {
                         return parameters_less(a.parameters, b.parameters);
                     });
    for (Setting& s : table.settings) {
        compute_figures(s, runs);
    }
    table.defaults = default_setting(table.settings, table.varied);
    mark_partitions(table.settings, table.defaults);
    return table;
}

} // namespace strider::app
