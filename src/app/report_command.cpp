// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// `strider report RUN.h5 [RUN.h5 ...] [--json|--csv]`: one run's summary, or a sweep's
// Table 5.

#include "app/report_command.hpp"

#include "app/episode_report.hpp"
#include "app/json.hpp"
#include "app/sweep_table.hpp"
#include "app/usage_error.hpp"

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>
#include <set>
#include <span>
#include <string>
#include <vector>

namespace strider::app {

namespace {

struct ReportOptions {
    std::vector<std::string> files;
    bool json = false;
    bool csv = false;
};

std::string json_value(const io::ConfigValue& value) {
    if (std::holds_alternative<std::monostate>(value)) {
        return "null";
    }
    if (const auto* b = std::get_if<bool>(&value)) {
        return *b ? "true" : "false";
    }
    if (const auto* i = std::get_if<std::int64_t>(&value)) {
        return std::to_string(*i);
    }
    if (const auto* d = std::get_if<double>(&value)) {
        // A float key stays a float in JSON: 0.0, not the integer 0.
        std::string text = json_number(*d);
        if (text.find_first_of(".eEnN") == std::string::npos) {
            text += ".0";
        }
        return text;
    }
    return json_string(std::get<std::string>(value));
}

// A value as a person (or a CSV reader) reads it: 0.8, 128, quick, none.
std::string plain_value(const io::ConfigValue& value) {
    if (const auto* s = std::get_if<std::string>(&value)) {
        return *s;
    }
    return io::format_value(value);
}

std::string parameters_json(const std::vector<std::pair<std::string, io::ConfigValue>>& p) {
    std::string out = "{";
    for (std::size_t i = 0; i < p.size(); ++i) {
        out += (i ? ", " : "");
        out += json_string(p[i].first);
        out += ": ";
        out += json_value(p[i].second);
    }
    return out + "}";
}

const io::ChampionRecord* champion_of(const io::RunContents& run) {
    return run.has_champion ? &run.champion : nullptr;
}

std::string champion_json(const io::ChampionRecord& c) {
    const deme::Individual& ind = c.individual;
    return episode_json_object(ind.result)
        .add("deme", static_cast<std::int64_t>(c.deme))
        .add("tournament", c.tournament)
        .add("id", static_cast<std::int64_t>(ind.id))
        .add("origin_deme", static_cast<std::int64_t>(ind.origin_deme))
        .add("length", static_cast<std::int64_t>(ind.program.size()))
        .str();
}

std::string run_json(const RunSummary& run) {
    const io::RunContents& c = run.contents;
    std::vector<std::size_t> demes(c.stats.size());
    for (std::size_t k = 0; k < demes.size(); ++k) {
        demes[k] = k;
    }
    const std::string demes_json =
        json_array_of(std::span<const std::size_t>(demes), [&](std::size_t k) {
            const deme::StatsRecord& last = c.stats[k].back();
            return JsonObject()
                .add("deme", static_cast<std::int64_t>(k))
                .add("tournament", last.tournament)
                .add("generation", last.generation)
                .add("evaluations", last.evaluations)
                .add("simulated_steps", last.simulated_steps)
                .add("reused_steps", last.reused_steps)
                .add("wall_seconds", last.wall_seconds)
                .add("best", last.best)
                .add("mean", last.mean)
                .add("mean_length", last.mean_length)
                .add("mean_effective_length", last.mean_effective_length)
                .add("migrants_in", last.migrants_in)
                .add("migrants_out", last.migrants_out)
                .add("late_migrants", c.late_migrants[k])
                .add("rejected_messages", c.rejected_messages[k])
                .str();
        });
    const io::ChampionRecord* champion = champion_of(c);
    return JsonObject()
        .add("file", run.file)
        .add("status", io::run_status_name(c.status))
        .add("mode", c.metadata.mode)
        .add_raw("seed", std::to_string(c.metadata.seed)) // a uint64, beyond int64
        .add("ranks", static_cast<std::int64_t>(c.metadata.ranks))
        .add("tournaments", run.tournaments)
        .add("f_max", run.f_max)
        .add("f_avg", run.f_avg)
        .add("migrations", static_cast<std::int64_t>(c.migrations.size()))
        .add_raw("demes", demes_json)
        .add_raw("champion", champion ? champion_json(*champion) : "null")
        .str();
}

std::string setting_json(const Setting& s, const std::vector<RunSummary>& runs) {
    std::string best = "{";
    for (std::size_t i = 0; i < s.best_in.size(); ++i) {
        best += (i ? ", " : "");
        best += json_string(s.best_in[i].first);
        best += ": ";
        best += json_array(s.best_in[i].second);
    }
    best += "}";
    return JsonObject()
        .add_raw("parameters", parameters_json(s.parameters))
        .add_raw("runs", json_array_of(std::span<const std::size_t>(s.runs),
                                       [&](std::size_t r) { return json_string(runs[r].file); }))
        .add("n", static_cast<std::int64_t>(s.runs.size()))
        .add("max_f_max", s.max_f_max)
        .add("mean_f_max", s.mean_f_max)
        .add_raw("s_f_max", json_number_or_null(s.s_f_max))
        .add("mean_f_avg", s.mean_f_avg)
        .add_raw("partitions", json_array(s.partitions))
        .add_raw("best_in", best)
        .str();
}

std::string report_json(const std::vector<RunSummary>& runs, const SweepTable& table) {
    return JsonObject()
        .add_raw("runs", json_array_of(std::span<const RunSummary>(runs), run_json))
        .add_raw("varied", json_array(table.varied))
        .add_raw("defaults", parameters_json(table.defaults))
        .add_raw("settings", json_array_of(std::span<const Setting>(table.settings),
                                           [&](const Setting& s) { return setting_json(s, runs); }))
        .str();
}

std::string format(const char* pattern, double value) {
    char text[64];
    std::snprintf(text, sizeof text, pattern, value);
    return text;
}

// A CSV field: quoted when it holds a comma, a quote or a line break.
std::string csv_field(const std::string& text) {
    if (text.find_first_of(",\"\n\r") == std::string::npos) {
        return text;
    }
    std::string out = "\"";
    for (const char c : text) {
        out += c;
        if (c == '"') {
            out += '"';
        }
    }
    return out + "\"";
}

std::string run_csv(const RunSummary& run) {
    std::string out = "deme,tournament,generation,evaluations,best,mean,mean_length,"
                      "mean_effective_length,migrants_in,migrants_out,late_migrants,"
                      "rejected_messages\n";
    const io::RunContents& c = run.contents;
    for (std::size_t k = 0; k < c.stats.size(); ++k) {
        const deme::StatsRecord& s = c.stats[k].back();
        out += std::to_string(k) + "," + std::to_string(s.tournament) + ",";
        out += std::to_string(s.generation) + "," + std::to_string(s.evaluations) + ",";
        out += json_number(s.best) + "," + json_number(s.mean) + ",";
        out += json_number(s.mean_length) + "," + json_number(s.mean_effective_length) + ",";
        out += std::to_string(s.migrants_in) + "," + std::to_string(s.migrants_out) + ",";
        out += std::to_string(c.late_migrants[k]) + "," + std::to_string(c.rejected_messages[k]);
        out += "\n";
    }
    return out;
}

std::string sweep_csv(const SweepTable& table) {
    std::string out;
    for (const std::string& key : table.varied) {
        out += csv_field(key) + ",";
    }
    out += "n,max_f_max,mean_f_max,s_f_max,mean_f_avg\n";
    for (const Setting& s : table.settings) {
        for (const auto& [key, value] : s.parameters) {
            out += csv_field(plain_value(value)) + ",";
        }
        out += std::to_string(s.runs.size()) + "," + json_number(s.max_f_max) + ",";
        out += json_number(s.mean_f_max) + ",";
        out += (s.s_f_max ? json_number(*s.s_f_max) : std::string()) + ",";
        out += json_number(s.mean_f_avg) + "\n";
    }
    return out;
}

std::string run_text(const RunSummary& run) {
    const io::RunContents& c = run.contents;
    const io::RunMetadata& m = c.metadata;
    std::string out = run.file + ": " + m.mode + " mode, seed " + std::to_string(m.seed) + ", ";
    out += std::to_string(m.ranks) + (m.ranks == 1 ? " rank, " : " ranks, ");
    out += std::string(io::run_status_name(c.status)) + "; Strider " + m.strider_version;
    out += ", " + std::to_string(c.migrations.size()) + " migrant arrivals\n";
    out += "deme  tournament  generation  evaluations          best          mean   length  "
           "effective  migrants in/out  late  rejected\n";
    char line[256];
    for (std::size_t k = 0; k < c.stats.size(); ++k) {
        const deme::StatsRecord& s = c.stats[k].back();
        std::snprintf(line, sizeof line,
                      "%4zu  %10lld  %10lld  %11lld  %12.6g  %12.6g  %7.1f  %9.1f  %7lld/%-7lld  "
                      "%4lld  %8lld\n",
                      k, static_cast<long long>(s.tournament), static_cast<long long>(s.generation),
                      static_cast<long long>(s.evaluations), s.best, s.mean, s.mean_length,
                      s.mean_effective_length, static_cast<long long>(s.migrants_in),
                      static_cast<long long>(s.migrants_out),
                      static_cast<long long>(c.late_migrants[k]),
                      static_cast<long long>(c.rejected_messages[k]));
        out += line;
    }
    if (const io::ChampionRecord* champion = champion_of(c)) {
        const deme::Individual& ind = champion->individual;
        const control::EpisodeResult& r = ind.result;
        std::snprintf(line, sizeof line,
                      "champion  deme %d, id %llu (born in deme %d), fitness %.6g at tournament "
                      "%lld, %zu instructions\n"
                      "          %.3f s (%lld steps), %.4f m at %.4f m/s, energy %.4g J, ended "
                      "by %s\n",
                      champion->deme, static_cast<unsigned long long>(ind.id), ind.origin_deme,
                      r.fitness, static_cast<long long>(champion->tournament), ind.program.size(),
                      r.duration_s, static_cast<long long>(r.steps), r.distance_m, r.mean_speed_mps,
                      r.energy_j, std::string(sim::termination_name(r.termination)).c_str());
        out += line;
    } else {
        out += "champion  none yet\n";
    }
    return out;
}

// Table 5's layout: a block per partition (the paper's five), '*' marking the best
// value of each column in its block.
std::string sweep_text(const std::vector<RunSummary>& runs, const SweepTable& table) {
    std::string out = "Table 5 over " + std::to_string(runs.size()) + " runs in " +
                      std::to_string(table.settings.size()) + " settings";
    if (table.varied.empty()) {
        out += "; no configuration key differs between them\n";
    } else {
        out += "; default setting:";
        for (const auto& [key, value] : table.defaults) {
            out += " " + key + " = " + plain_value(value);
        }
        out += "\n";
    }
    std::string header = "  max(f_max)   mean f_max     s(f_max)   mean f_avg  runs";
    for (const std::string& key : table.varied) {
        header += "  " + key;
    }
    const auto row = [&](const Setting& s, const std::vector<std::string>& best) {
        const auto mark = [&](const char* column) {
            return std::find(best.begin(), best.end(), column) != best.end() ? "*" : " ";
        };
        std::string text = format("%12.6g", s.max_f_max) + mark("max_f_max");
        text += format("%12.6g", s.mean_f_max) + mark("mean_f_max");
        text += s.s_f_max ? format("%12.6g", *s.s_f_max) + " " : std::string("           – ");
        text += format("%12.6g", s.mean_f_avg) + mark("mean_f_avg");
        text += format("%5.0f", static_cast<double>(s.runs.size()));
        for (const auto& [key, value] : s.parameters) {
            text += "  " + plain_value(value);
        }
        return text + "\n";
    };
    std::set<const Setting*> shown;
    for (const std::string& key : table.varied) {
        out += "\n" + key + " varied (* best of the partition)\n" + header + "\n";
        for (const Setting& s : table.settings) {
            const auto it = std::find_if(s.best_in.begin(), s.best_in.end(),
                                         [&](const auto& b) { return b.first == key; });
            if (it != s.best_in.end()) {
                out += row(s, it->second);
                shown.insert(&s);
            }
        }
    }
    std::string rest;
    for (const Setting& s : table.settings) {
        if (!shown.count(&s)) {
            rest += row(s, {});
        }
    }
    if (!rest.empty()) {
        out += "\n";
        out += table.varied.empty() ? "" : "settings in no partition\n";
        out += header + "\n" + rest;
    }
    return out;
}

void run_report(const ReportOptions& opt) {
    if (opt.json && opt.csv) {
        throw UsageError("give --json or --csv, not both");
    }
    std::vector<RunSummary> runs;
    std::set<std::string> seen;
    for (const std::string& file : opt.files) {
        if (!seen.insert(file).second) {
            throw UsageError(file + " is given twice");
        }
        runs.push_back(summarise_run(file));
    }
    const SweepTable table = make_sweep_table(runs);
    if (opt.json) {
        std::cout << report_json(runs, table) << "\n";
    } else if (opt.csv) {
        std::cout << (runs.size() == 1 ? run_csv(runs.front()) : sweep_csv(table));
    } else if (runs.size() == 1) {
        std::cout << run_text(runs.front());
    } else {
        std::cout << sweep_text(runs, table);
    }
}

} // namespace

void add_report_command(CLI::App& app) {
    auto opt = std::make_shared<ReportOptions>();
    CLI::App* sub = app.add_subcommand(
        "report",
        "Summarise run files. One run: per deme its last statistics (tournaments, best and mean "
        "fitness, evaluations, program lengths, migrants) and the champion's metrics. Several "
        "runs (a sweep): the paper's Table 5 — the runs are grouped into settings by the "
        "configuration keys that differ between them (run.seed and run.output aside), and each "
        "setting gets max(f_max), the mean f_max and sample standard deviation s(f_max) over "
        "its runs, and the mean f_avg, where a run's f_max is its best fitness and f_avg its "
        "population's mean fitness at its last statistics row. As in Table 5, a partition "
        "varies one key from the default setting (each key's most common value); '*' marks "
        "the best of each partition.");
    sub->add_option("RUN.h5", opt->files, "run files written by strider evolve")
        ->required()
        ->type_name("");
    sub->add_flag("--json", opt->json,
                  "print one JSON object {\"runs\": [...], \"varied\": [...], \"defaults\": {...}, "
                  "\"settings\": [...]} (docs/report.md); numbers read back exactly");
    sub->add_flag("--csv", opt->csv,
                  "print CSV: one run, a row per deme; several, a row per setting (the varied "
                  "keys, n, max_f_max, mean_f_max, s_f_max, mean_f_avg)");
    sub->callback([opt] { run_report(*opt); });
}

} // namespace strider::app
