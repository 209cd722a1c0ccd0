// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// The paper's Table 5 over a sweep of run files: runs grouped into settings by the
// configuration keys that differ between them, each setting's max(f_max), mean f_max,
// s(f_max) and mean f_avg, and the best of each partition (§4.1).

#include "io/config_keys.hpp"
#include "io/run_file.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace strider::app {

// One run as Table 5 sees it: where it ended and what it reached.
struct RunSummary {
    std::string file;
    io::RunContents contents;
    // The run's configuration, key by key in config_keys() order.
    std::vector<std::pair<std::string, io::ConfigValue>> parameters;
    std::int64_t tournaments = 0; // tournaments done by its slowest deme (last stats row)
    double f_max = 0.0;           // the best fitness of any deme's last stats row
    double f_avg = 0.0;           // the population's mean fitness then: the demes' means averaged
};

// Reads `file` (io::read_run_file) and its stored configuration. Throws io::RunFileError
// or UsageError for a file without statistics.
RunSummary summarise_run(const std::string& file);

// The keys that tell runs of one setting apart and are no parameter of the setting.
bool is_run_identity_key(const std::string& key);

// One setting: the runs whose varied parameters are equal.
struct Setting {
    std::vector<std::pair<std::string, io::ConfigValue>> parameters; // the varied keys only
    std::vector<std::size_t> runs;                                   // indices into the summaries
    double max_f_max = 0.0;
    double mean_f_max = 0.0;
    std::optional<double> s_f_max; // sample standard deviation (n − 1); none for one run
    double mean_f_avg = 0.0;
    // The varied keys whose partition holds this setting, and for each the columns
    // ("max_f_max", "mean_f_max", "mean_f_avg") where it is that partition's best.
    std::vector<std::string> partitions;
    std::vector<std::pair<std::string, std::vector<std::string>>> best_in;
};

// Table 5 of a sweep. The default setting takes, for every varied key, its most common
// value among the settings (ties: the smaller value); a key's partition is the settings
// that differ from the default in that key at most, as each of the paper's five
// partitions varies one parameter of Table 4.
struct SweepTable {
    std::vector<std::string> varied; // config keys whose values differ, config_keys() order
    std::vector<Setting> settings;   // ordered by their varied values, key by key
    std::vector<std::pair<std::string, io::ConfigValue>> defaults; // the default setting
};

SweepTable make_sweep_table(const std::vector<RunSummary>& runs);

// Orders two values of one key: numbers by value, strings by text, none first.
bool value_less(const io::ConfigValue& a, const io::ConfigValue& b);

} // namespace strider::app
