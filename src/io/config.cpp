// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Loading a configuration (defaults, TOML file, --set overrides) and writing it back as TOML.

#include "io/config.hpp"

#include "control/evodyn_controller.hpp"
#include "control/ode_controller.hpp"

#include "io/config_keys.hpp"
#include "sim/build_model.hpp"
#include "sim/errors.hpp"
#include "sim/world.hpp"
#include "sim/world_config.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <sstream>
#include <system_error>
#include <utility>

namespace strider::io {
namespace {

namespace fs = std::filesystem;

// Where a setting came from, as the start of its error messages: "config FILE" or "--set".
using Origin = std::string;

[[noreturn]] void fail(const Origin& origin, const std::string& message) {
    throw ConfigError(origin + ": " + message);
}

// The TOML value as it was written, for error messages.
std::string node_text(const toml::node& node) {
    switch (node.type()) {
    case toml::node_type::string:
        return format_value(ConfigValue{std::string(*node.value<std::string_view>())});
    case toml::node_type::integer:
        return format_value(ConfigValue{*node.value_exact<std::int64_t>()});
    case toml::node_type::floating_point:
        return format_value(ConfigValue{*node.value_exact<double>()});
    case toml::node_type::boolean:
        return format_value(ConfigValue{*node.value_exact<bool>()});
    case toml::node_type::table:
        return "{...}";
    case toml::node_type::array:
        return "[...]";
    default:
        break;
    }
    // Dates and times: toml++ prints them as TOML.
    std::ostringstream out;
    node.visit([&out](const auto& value) { out << value; });
    return out.str();
}

[[noreturn]] void bad_value(const Origin& origin, const ConfigKey& key, const toml::node& node,
                            const std::string& why) {
    fail(origin, key.name + " = " + node_text(node) + ": " + why);
}

// `node` checked against `key`'s type and range; throws ConfigError naming both.
ConfigValue check_value(const ConfigKey& key, const toml::node& node, const Origin& origin) {
    if (key.optional && node.value_exact<std::string>() == "none") {
        return ConfigValue{};
    }
    switch (key.type) {
    case KeyType::boolean:
        if (const auto x = node.value_exact<bool>()) {
            return ConfigValue{*x};
        }
        break;
    case KeyType::integer:
        // A float is refused even when whole: 8.0 steps is a typo more often than not.
        if (const auto x = node.value_exact<std::int64_t>()) {
            if (*x < key.int_min || *x > key.int_max) {
                bad_value(origin, key, node, "must be " + allowed_values(key));
            }
            return ConfigValue{*x};
        }
        break;
    case KeyType::number: {
        std::optional<double> x = node.value_exact<double>();
        if (const auto i = node.value_exact<std::int64_t>()) {
            x = static_cast<double>(*i); // an integer is a fine number: dt = 1
        }
        if (!x) {
            break;
        }
        // Written so that NaN fails too.
        const bool above_min = key.num_min_open ? *x > key.num_min : *x >= key.num_min;
        const bool below_max = key.num_max_open ? *x < key.num_max : *x <= key.num_max;
        if (!(above_min && below_max)) {
            bad_value(origin, key, node, "must be " + allowed_values(key));
        }
        return ConfigValue{*x};
    }
    case KeyType::choice:
        if (const auto x = node.value_exact<std::string>()) {
            if (std::find(key.choices.begin(), key.choices.end(), *x) == key.choices.end()) {
                bad_value(origin, key, node, "must be " + allowed_values(key));
            }
            return ConfigValue{*x};
        }
        break;
    case KeyType::text:
        if (const auto x = node.value_exact<std::string>()) {
            if (x->empty()) {
                bad_value(origin, key, node, "must be " + allowed_values(key));
            }
            return ConfigValue{*x};
        }
        break;
    }
    bad_value(origin, key, node, expected_type(key));
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) {
        row[j] = j;
    }
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t above = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
            diagonal = above;
        }
    }
    return row[b.size()];
}

std::string_view last_part(std::string_view name) {
    const auto dot = name.rfind('.');
    return dot == std::string_view::npos ? name : name.substr(dot + 1);
}

// Every table name ("world", "world.contact", ...), for suggestions.
std::vector<std::string> table_names() {
    std::vector<std::string> tables;
    for (const ConfigKey& key : config_keys()) {
        for (auto dot = key.name.find('.'); dot != std::string::npos;
             dot = key.name.find('.', dot + 1)) {
            std::string table = key.name.substr(0, dot);
            if (std::find(tables.begin(), tables.end(), table) == tables.end()) {
                tables.push_back(std::move(table));
            }
        }
    }
    return tables;
}

// "unknown key 'world.dtt' (did you mean 'world.dt'?)": a near spelling of a key or
// table, or else the one key of that name in another table.
std::string unknown_key(const std::string& name) {
    std::vector<std::string> candidates = table_names();
    std::vector<std::string> same_last;
    for (const ConfigKey& key : config_keys()) {
        candidates.push_back(key.name);
        if (last_part(key.name) == last_part(name)) {
            same_last.push_back(key.name);
        }
    }
    const std::string* nearest = nullptr;
    std::size_t best = std::numeric_limits<std::size_t>::max();
    for (const std::string& candidate : candidates) {
        if (const std::size_t d = edit_distance(name, candidate); d < best) {
            best = d;
            nearest = &candidate;
        }
    }
    std::string message = "unknown key '" + name + "'";
    if (best <= 2) {
        message += " (did you mean '" + *nearest + "'?)";
    } else if (same_last.size() == 1) {
        message += " (did you mean '" + same_last.front() + "'?)";
    }
    return message;
}

// True when some key lies under the table `name` ("world", "world.contact").
bool is_table(std::string_view name) {
    const auto& keys = config_keys();
    return std::any_of(keys.begin(), keys.end(), [&](const ConfigKey& key) {
        return key.name.size() > name.size() && key.name.starts_with(name) &&
               key.name[name.size()] == '.';
    });
}

// A value of one source (the file, or one override), checked, to be applied.
struct Assignment {
    const ConfigKey* key;
    ConfigValue value;
};

// Every key of `table` (named `prefix`), checked; unknown keys and tables are errors.
void collect(const toml::table& table, const std::string& prefix, const Origin& origin,
             std::vector<Assignment>& out) {
    for (const auto& [toml_key, node] : table) {
        const std::string name = prefix.empty() ? std::string(toml_key.str())
                                                : prefix + "." + std::string(toml_key.str());
        if (const ConfigKey* key = find_config_key(name)) {
            out.push_back({key, check_value(*key, node, origin)});
        } else if (is_table(name)) {
            const toml::table* sub = node.as_table();
            if (sub == nullptr) {
                fail(origin, name + " = " + node_text(node) + ": expected a table [" + name + "]");
            }
            collect(*sub, name, origin, out);
        } else {
            fail(origin, unknown_key(name));
        }
    }
}

// K for an interval given in seconds, as a double so that no cast can overflow.
double steps_of(double interval_s, double dt) {
    return std::round(interval_s / dt);
}

// "K = round(0.072 / 0.009) = 8", for messages.
std::string k_formula(double interval_s, double dt) {
    const double k = steps_of(interval_s, dt);
    const std::string k_text =
        k < 1e15 ? std::to_string(static_cast<long long>(k)) : format_value(ConfigValue{k});
    return "K = round(" + format_value(ConfigValue{interval_s}) + " / " +
           format_value(ConfigValue{dt}) + ") = " + k_text;
}

// Applies one source's values in table order, not file order, so that a key that
// overrides another (control.interval_steps drops control.interval_s) behaves the same
// however the file is written; then checks that K given both ways agrees.
void apply(std::vector<Assignment> assignments, const Origin& origin, Config& config) {
    // Keys are rows of one vector: pointer order is table order.
    std::stable_sort(assignments.begin(), assignments.end(),
                     [](const Assignment& a, const Assignment& b) { return a.key < b.key; });
    for (const Assignment& a : assignments) {
        a.key->set(config, a.value);
    }
    const auto given = [&](std::string_view name) {
        return std::any_of(assignments.begin(), assignments.end(),
                           [&](const Assignment& a) { return a.key->name == name; });
    };
    const auto& control = config.episode.control;
    if (given("control.interval_steps") && given("control.interval_s") && control.interval_s) {
        const double k = steps_of(*control.interval_s, config.episode.world.dt);
        if (k != static_cast<double>(control.interval_steps)) {
            fail(origin, "control.interval_steps = " + std::to_string(control.interval_steps) +
                             " disagrees with control.interval_s = " +
                             format_value(ConfigValue{*control.interval_s}) + " (" +
                             k_formula(*control.interval_s, config.episode.world.dt) +
                             "): give one of them");
        }
    }
}

std::string read_text(const fs::path& file) {
    const auto cannot = [&](const std::string& why) {
        throw ConfigError("cannot read config " + file.string() + ": " + why);
    };
    std::error_code ec;
    if (fs::is_directory(file, ec)) {
        cannot("is a directory");
    }
    std::ifstream in(file, std::ios::binary);
    if (!in) {
        cannot(std::strerror(errno));
    }
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) {
        cannot(std::strerror(errno));
    }
    return text.str();
}

std::vector<Assignment> parse_text(const std::string& text, const std::string& source,
                                   const Origin& origin) {
    toml::table table;
    try {
        table = toml::parse(std::string_view(text), std::string_view(source));
    } catch (const toml::parse_error& e) {
        throw ConfigError(origin + ":" + std::to_string(e.source().begin.line) + ":" +
                          std::to_string(e.source().begin.column) + ": " +
                          std::string(e.description()));
    }
    std::vector<Assignment> out;
    collect(table, "", origin, out);
    return out;
}

std::vector<Assignment> parse_file(const fs::path& file, const Origin& origin) {
    return parse_text(read_text(file), file.string(), origin);
}

std::string_view trim(std::string_view text) {
    const auto first = text.find_first_not_of(" \t");
    if (first == std::string_view::npos) {
        return {};
    }
    const auto last = text.find_last_not_of(" \t");
    return text.substr(first, last - first + 1);
}

// "key=value": the value is TOML, or else (a bare word such as `world`) a string.
Assignment parse_override(const std::string& text, const Origin& origin) {
    const auto eq = text.find('=');
    const std::string name(trim(std::string_view(text).substr(0, eq)));
    if (eq == std::string::npos || name.empty()) {
        fail("--set " + text, "expected key=value");
    }
    const std::string value(trim(std::string_view(text).substr(eq + 1)));
    const ConfigKey* key = find_config_key(name);
    if (key == nullptr && is_table(name)) {
        const auto first =
            std::find_if(config_keys().begin(), config_keys().end(),
                         [&](const ConfigKey& k) { return k.name.starts_with(name + "."); });
        fail(origin, "'" + name + "' is a table: give one of its keys, e.g. '" + first->name + "'");
    }
    if (key == nullptr) {
        fail(origin, unknown_key(name));
    }
    // A value with a line break could smuggle in other keys: it is a string.
    if (value.find_first_of("\r\n") == std::string::npos) {
        try {
            const toml::table parsed = toml::parse(std::string_view("v = " + value));
            if (parsed.size() == 1 && parsed.contains("v")) {
                return {key, check_value(*key, *parsed.get("v"), origin)};
            }
        } catch (const toml::parse_error&) {
            // not TOML: taken as a string below
        }
    }
    return {key, check_value(*key, toml::value<std::string>(value), origin)};
}

// model.start_knee_deg against the DOFs' ranges (model.joint_range_scale): the model is
// built once in a world of its own, so that the ranges are the model's and a bend that
// does not fit is refused before any run file is opened.
void check_start_pose(const control::EpisodeConfig& episode) {
    if (episode.humanoid.start_knee_deg == 0.0) {
        return;
    }
    sim::World world(episode.world);
    sim::build_model(world, episode.model, episode.humanoid);
}

// Settings that depend on more than one key, once every source is applied.
void resolve(Config& config) {
    auto& control = config.episode.control;
    const double dt = config.episode.world.dt;
    if (control.interval_s) {
        const double steps = steps_of(*control.interval_s, dt);
        const ConfigKey& k_key = *find_config_key("control.interval_steps");
        if (!(steps >= 1.0 && steps <= static_cast<double>(k_key.int_max))) {
            throw ConfigError(
                "config: control.interval_s = " + format_value(ConfigValue{*control.interval_s}) +
                " with world.dt = " + format_value(ConfigValue{dt}) + " gives " +
                k_formula(*control.interval_s, dt) + ": K must be in [1, " +
                std::to_string(k_key.int_max) + "]");
        }
        control.interval_steps = static_cast<int>(steps);
    }
    try {
        sim::validate(config.episode.world);
        check_start_pose(config.episode);
    } catch (const sim::SettingError& e) {
        throw ConfigError(std::string("config: ") + e.what());
    }
    const deme::EvolutionConfig& evolution = config.evolution;
    // A generation must breed at least one child (checked whatever the scheme, so that
    // a stored config never holds an elite it could not keep).
    if (evolution.elitism >= evolution.population_size) {
        throw ConfigError(
            "config: evolution.elitism = " + std::to_string(evolution.elitism) +
            ": must be below population.size = " + std::to_string(evolution.population_size) +
            " (E best are kept, P − E children are made each generation)");
    }
    if (evolution.elite_niches != deme::EliteNiches::none &&
        evolution.replacement != deme::ReplacementScheme::generational) {
        throw ConfigError("config: evolution.elite_niches = \"time_and_step\" needs "
                          "evolution.replacement_scheme = \"generational\" (a steady-state "
                          "deme keeps no elite)");
    }
    // Each mode has its robot: the registers and the controller are made for it.
    const bool evodyn = config.run.mode == RunMode::evodyn;
    if (config.episode.model != (evodyn ? sim::Model::biped14 : sim::Model::humanoid26)) {
        throw ConfigError(
            "config: model.name = \"" + std::string(sim::model_name(config.episode.model)) +
            "\" with run.mode = \"" + std::string(run_mode_name(config.run.mode)) + "\": " +
            (evodyn ? "EvoDyn mode (§3.2) drives biped14" : "ODE mode (§3.1) drives humanoid26"));
    }
    // Joints return through the friction's motors: without friction there are none.
    if (evodyn && config.episode.evodyn.joint_return_s &&
        !(config.episode.evodyn.joint_friction > 0.0)) {
        throw ConfigError("config: evodyn.joint_return_s = " +
                          format_value(ConfigValue{*config.episode.evodyn.joint_return_s}) +
                          " needs evodyn.joint_friction > 0: the joints return through their "
                          "friction's motors");
    }
    // ODE mode's mirrored controller takes its half-period shift from the clock: without
    // one a standing robot's mirror image is itself, and both sides would do the same.
    // EvoDyn mode's mirrored legs shift their own sinusoids (control/evodyn_mirror.hpp).
    if (config.episode.control.symmetry == control::Symmetry::mirrored && !evodyn &&
        !config.episode.sensors.clock_period_s) {
        throw ConfigError("config: control.symmetry = \"mirrored\" needs "
                          "sensors.clock_period_s in ODE mode (the right side runs the "
                          "program half a clock period on)");
    }
    // Eq. 2's F_c and i_c are in the units of Eq. 5's sums (metres × steps); the gated
    // speed fitness is metres, and a stander earns nothing by it, so Eq. 2 would stop
    // every episode at step i_c.
    if (!evodyn && config.episode.fitness == sim::FitnessFunction::gated_speed &&
        config.episode.termination.early_stop) {
        throw ConfigError("config: fitness.function = \"gated_speed\" with "
                          "termination.early_stop = true: Eq. 2 is written for Eq. 5's sums; "
                          "set termination.early_stop = false");
    }
    if (!deme::robust_trials_in_range(evolution.robust)) {
        throw ConfigError("config: " + deme::robust_range_error(evolution.robust));
    }
    // Novelty search compares the episodes' behaviours: they are recorded only then.
    if (deme::uses_novelty(evolution.objectives)) {
        const double sample_s = evolution.novelty.sample_s;
        if (sample_s > config.episode.termination.duration_s) {
            throw ConfigError("config: novelty.sample_s = " + format_value(ConfigValue{sample_s}) +
                              ": must be at most termination.duration_s = " +
                              format_value(ConfigValue{config.episode.termination.duration_s}) +
                              " (a behaviour needs at least one sample)");
        }
        config.episode.behaviour_sample_s = sample_s;
        config.episode.behaviour = evolution.novelty.behaviour;
    } else {
        config.episode.behaviour_sample_s.reset();
    }
    const MigrationConfig& migration = config.migration;
    if (migration.migrants > config.evolution.population_size) {
        throw ConfigError("config: migration.migrants = " + std::to_string(migration.migrants) +
                          ": must be at most population.size = " +
                          std::to_string(config.evolution.population_size));
    }
    // Sync checkpoints are global ones, taken right after an epoch's exchange.
    if (migration.mode == MigrationMode::sync &&
        config.run.checkpoint_interval % migration.sync_interval != 0) {
        throw ConfigError(
            "config: run.checkpoint_interval = " + std::to_string(config.run.checkpoint_interval) +
            ": must be a multiple of migration.sync_interval = " +
            std::to_string(migration.sync_interval) +
            " in sync mode (checkpoints are taken at epoch boundaries)");
    }
}

// EvoDyn mode's values where they differ from the defaults, which are ODE mode's:
// "The time step length was 0.002 s, and the maximum simulation time was set to 20 s",
// K = 25, a moving average over 25 steps (§3.2.2), Eq. 8 (§3.2.4), the 14-DOF biped
// (§3.2.1). A config whose run.mode ends up "evodyn" starts from these; its own keys
// (file, then --set) override them.
std::vector<Assignment> evodyn_defaults() {
    const auto value = [](const char* name, ConfigValue v) {
        return Assignment{find_config_key(name), std::move(v)};
    };
    return {value("model.name", std::string("biped14")),
            value("world.dt", 0.002),
            value("sensors.moving_average", std::int64_t{25}),
            value("control.interval_steps", std::int64_t{25}),
            value("termination.duration_s", 20.0),
            value("fitness.function", std::string("eq8"))};
}

// The defaults of the mode (run.mode as the file and the overrides leave it), then the
// file's values, then each override in the order given: the last one wins.
Config load(const std::vector<Assignment>& file_values, const Origin& file_origin,
            const std::vector<std::string>& overrides) {
    const Origin set_origin = "--set";
    std::vector<Assignment> sets;
    for (const std::string& text : overrides) {
        sets.push_back(parse_override(text, set_origin));
    }
    Config config;
    std::string mode(run_mode_name(config.run.mode));
    for (const auto& source : {std::cref(file_values), std::cref(sets)}) {
        for (const Assignment& a : source.get()) {
            if (a.key->name == "run.mode") {
                mode = std::get<std::string>(a.value);
            }
        }
    }
    if (mode == "evodyn") {
        apply(evodyn_defaults(), "EvoDyn mode's defaults", config);
    }
    apply(file_values, file_origin, config);
    for (const Assignment& a : sets) {
        apply({a}, set_origin, config);
    }
    resolve(config);
    return config;
}

} // namespace

Config load_config(const std::optional<std::filesystem::path>& file,
                   const std::vector<std::string>& overrides) {
    if (!file) {
        return load({}, "config", overrides);
    }
    const Origin origin = "config " + file->string();
    return load(parse_file(*file, origin), origin, overrides);
}

Config load_config_text(const std::string& text, const std::string& source,
                        const std::vector<std::string>& overrides) {
    const Origin origin = "config " + source;
    return load(parse_text(text, source, origin), origin, overrides);
}

std::string format_config(const Config& config) {
    // Tables in the order their first key appears, so each [table] is written once.
    std::vector<std::string> tables;
    std::map<std::string, std::vector<const ConfigKey*>> keys_of;
    for (const ConfigKey& key : config_keys()) {
        const auto dot = key.name.rfind('.');
        const std::string table = dot == std::string::npos ? "" : key.name.substr(0, dot);
        if (!keys_of.contains(table)) {
            tables.push_back(table);
        }
        keys_of[table].push_back(&key);
    }
    std::string out = "# Strider configuration: every key with its value.\n"
                      "# Read back by `--config`; each comment says what the key is and allows.\n";
    for (const std::string& table : tables) {
        out += table.empty() ? "\n" : "\n[" + table + "]\n";
        for (const ConfigKey* key : keys_of[table]) {
            out += "# " + key->doc + "; " + allowed_values(*key) + "\n";
            out +=
                std::string(last_part(key->name)) + " = " + format_value(key->get(config)) + "\n";
        }
    }
    return out;
}

const lgp::RegisterLayout& mode_layout(const Config& config) {
    return evodyn_mode(config) ? control::evodyn_layout_for(config.episode)
                               : control::ode_layout_for(config.episode);
}

} // namespace strider::io
