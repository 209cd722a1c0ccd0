// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// Strider's configuration: defaults (the paper's), a TOML file, then `--set key=value`
// overrides, checked key by key; and the resolved configuration as TOML text.

#include "control/episode_config.hpp"
#include "deme/evolution_config.hpp"
#include "lgp/register_layout.hpp"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace strider::io {

// Bad configuration: one line naming where (the file, "--set", or "config" for checks
// across keys), the key, the value and what is allowed, e.g.
// "config paper.toml: world.dt = -0.01: must be in [1e-06, 0.1]",
// "config paper.toml:3:7: <TOML syntax error>", "--set: unknown key 'world.dtt'".
class ConfigError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Which of the paper's two implementations a run is (run.mode).
enum class RunMode {
    ode,    // "ode": the 26-DOF humanoid driven by motor directions (§3.1)
    evodyn, // "evodyn": the 14-DOF biped driven by sinusoidal torques (§3.2)
};

// The name run.mode and the run file give the mode: "ode" or "evodyn".
constexpr std::string_view run_mode_name(RunMode mode) {
    return mode == RunMode::evodyn ? "evodyn" : "ode";
}

// Whether rank 0 holds demes besides the run file (run.collector_rank).
enum class CollectorRank {
    shared,    // rank 0 evolves demes and keeps the run file
    dedicated, // rank 0 keeps the run file only; the demes go to ranks 1 … N−1
};

// How a run is driven: its seed, output and the rhythm of records and checkpoints.
struct RunConfig {
    std::uint64_t seed = 1;            // run.seed: deme k draws from Rng(seed, k)
    RunMode mode = RunMode::ode;       // run.mode
    std::string output = "run.h5";     // run.output: the HDF5 run file (--out overrides)
    std::int64_t stats_interval = 100; // run.stats_interval: S, tournaments between stats rows
    std::int64_t checkpoint_interval = 1000; // run.checkpoint_interval: C, tournaments
    int demes = 0; // run.demes: D, the run's demes, dealt to the ranks (0: one per rank)
    CollectorRank collector_rank = CollectorRank::shared; // run.collector_rank
    double flush_interval_s = 0.0; // run.flush_interval_s: least s between commit writes
};

// How demes exchange migrants (migration.mode).
enum class MigrationMode {
    async, // sent and taken as they come: timing dependent
    sync,  // exchanged at fixed tournament epochs: a whole run is reproducible
};

// The island model's migration (§2.3: demes exchange individuals with low probability).
struct MigrationConfig {
    MigrationMode mode = MigrationMode::async; // migration.mode: "async" or "sync"
    double probability = 0.01;                 // migration.probability: p_mig per tournament
    int migrants = 1;                  // migration.migrants: individuals per migration event
    std::string topology = "ring";     // migration.topology: deme r sends to r + 1 mod N
    std::string selection = "best";    // migration.selection: best | tournament | random
    std::string replacement = "worst"; // migration.replacement: worst | tournament | random
    std::int64_t sync_interval = 100;  // migration.sync_interval: tournaments per sync epoch
};

// The whole configuration.
struct Config {
    control::EpisodeConfig episode;
    deme::EvolutionConfig evolution;
    RunConfig run;
    MigrationConfig migration;
};

// Whether the configuration is EvoDyn mode's (run.mode = "evodyn"): its programs come
// with 84 reals and run on biped14.
inline bool evodyn_mode(const Config& config) {
    return config.run.mode == RunMode::evodyn;
}

// The register layout of the configuration's programs: the mode's layout with the sensor
// registers the configuration asks for (control::ode_layout_for, control::evodyn_layout_for).
const lgp::RegisterLayout& mode_layout(const Config& config);

// Defaults, then the file (when given), then each override "key=value" in order
// (the value is TOML; a bare word such as `world` is a string). The defaults are ODE
// mode's (the paper's Table 2); when run.mode, as the file and the overrides leave it,
// is "evodyn", EvoDyn mode's replace them first (§3.2: model.name = "biped14",
// world.dt = 0.002, sensors.moving_average = 25, control.interval_steps = 25,
// termination.duration_s = 20, fitness.function = "eq8"). Every key is checked for
// existence, type and range; then control.interval_s (if given) sets K, sim::validate
// checks the world, and model.name must be the mode's robot. Throws ConfigError, also
// for an unreadable file.
Config load_config(const std::optional<std::filesystem::path>& file,
                   const std::vector<std::string>& overrides = {});

// The same from TOML text (e.g. the config stored in a run file); `source` names it
// in messages.
Config load_config_text(const std::string& text, const std::string& source,
                        const std::vector<std::string>& overrides = {});

// Every key with its resolved value, as TOML that load_config reads back to the same Config.
std::string format_config(const Config& config);

} // namespace strider::io
