// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// The HDF5 run file (docs/hdf5-layout.md): records kept in memory, the whole file
// rewritten atomically on every flush, and read back for resume and analysis.

#include "io/run_file.hpp"

#include "io/atomic_file.hpp"
#include "io/hdf5.hpp"
#include "lgp/errors.hpp"
#include "lgp/register_layout.hpp"
#include "lgp/text_format.hpp"

#include <algorithm>
#include <atomic>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstring>
#include <deque>
#include <functional>
#include <limits>
#include <optional>
#include <stdexcept>
#include <type_traits>
#include <utility>

namespace strider::io {
namespace {

namespace fs = std::filesystem;

constexpr std::string_view format_name = "strider-run";
// More demes than ids can tell apart (DemeCore::make_id) means a corrupt attribute.
constexpr std::int64_t max_demes = 65536;

// Every member of these is a column (or checkpoint field): a new member needs one.
static_assert(sizeof(deme::StatsRecord) == (19 + sim::termination_count) * sizeof(std::int64_t),
              "a new StatsRecord member needs a column in /demes/<k>/stats");
static_assert(std::is_standard_layout_v<deme::StatsRecord>);
// behaviour (novelty search's) is not a column: checkpoints keep it, and a replay makes it.
static_assert(sizeof(control::EpisodeResult) ==
                  72 + sizeof(std::optional<double>) + sizeof(std::vector<double>),
              "a new EpisodeResult member needs a column in /demes/<k>/champions");
static_assert(sizeof(MigrationRecord) == 48,
              "a new MigrationRecord member needs a column in /migrations");

// ---------------------------------------------------------------------------------
// Checks, with messages that name the file, the object and the record.

std::string number_text(double value) {
    return std::isnan(value) ? "nan" : (value > 0 ? "inf" : "-inf");
}

// A stored number must be finite: NaN and ±Inf make every later statistic meaningless.
void require_finite(std::string_view verb, const fs::path& path, const std::string& where,
                    std::string_view what, double value) {
    if (!std::isfinite(value)) {
        throw IoError("cannot " + std::string(verb) + " " + path.string() + ": " + where + ": " +
                      std::string(what) + " is " + number_text(value) +
                      " (a run file stores finite numbers only)");
    }
}

void check_stats(std::string_view verb, const fs::path& path, const std::string& where,
                 const deme::StatsRecord& r) {
    const std::pair<const char*, double> values[] = {
        {"wall_seconds", r.wall_seconds},
        {"best", r.best},
        {"mean", r.mean},
        {"median", r.median},
        {"std", r.std},
        {"worst", r.worst},
        {"mean_length", r.mean_length},
        {"mean_effective_length", r.mean_effective_length}};
    for (const auto& [name, value] : values) {
        require_finite(verb, path, where, name, value);
    }
}

// The individual's numbers are finite and its program is valid for the run's layout.
void check_individual(std::string_view verb, const fs::path& path, const std::string& where,
                      const deme::Individual& individual, const lgp::RegisterLayout& layout) {
    // A run file names the bad value (nan, inf); the other problems read as everywhere.
    if (const std::optional<deme::NonFinite> bad = deme::first_non_finite(individual)) {
        require_finite(verb, path, where, bad->name, bad->value);
    }
    if (std::string problem = deme::individual_problem(individual, layout); !problem.empty()) {
        throw IoError("cannot " + std::string(verb) + " " + path.string() + ": " + where + ": " +
                      problem);
    }
}

// The programs' layout: named by the metadata's layout, or by its mode.
const lgp::RegisterLayout& layout_of_mode(std::string_view verb, const fs::path& path,
                                          const RunMetadata& metadata) {
    try {
        return lgp::layout_by_name(layout_name(metadata));
    } catch (const lgp::LayoutError& e) {
        throw IoError("cannot " + std::string(verb) + " " + path.string() + ": " +
                      (metadata.layout.empty() ? "mode '" : "layout '") + layout_name(metadata) +
                      "': " + e.what());
    }
}

std::string stats_where(int deme, std::int64_t tournament) {
    return "/demes/" + std::to_string(deme) + "/stats: tournament " + std::to_string(tournament);
}
std::string champion_where(int deme, std::int64_t tournament) {
    return "/demes/" + std::to_string(deme) + "/champions: tournament " +
           std::to_string(tournament);
}
std::string migration_where(const MigrationRecord& m) {
    return "/migrations: " + std::to_string(m.source) + " → " + std::to_string(m.destination) +
           " arriving at tournament " + std::to_string(m.arrival_tournament);
}

// What is wrong with a migration's demes and tournaments (in range), or "" when nothing is.
std::string migration_problem(const MigrationRecord& m) {
    if (m.source == m.destination) {
        return "source and destination are the same deme";
    }
    if (m.tournament < 0) {
        return "it left at tournament " + std::to_string(m.tournament) + ", a negative count";
    }
    if (m.arrival_tournament < 0) {
        return "the arrival tournament is negative";
    }
    return {};
}

std::string out_of_order(const MigrationRecord& m, std::int64_t last) {
    return migration_where(m) + " comes after tournament " + std::to_string(last) +
           " (a deme's arrival tournaments must not decrease)";
}

// ---------------------------------------------------------------------------------
// Row types of the tables: what the file stores, field by field.

// Files written before the EvoDyn-mode codes (5–7) have columns for the first five only.
constexpr int first_terminations = 5;

// The stats row of schema `schema` with columns for the first `terminations`
// termination reasons: version 1 had no generation column (its rows read with
// generation 0: every run then was steady state), versions 1 and 2 no reuse counts
// (read as 0: prefix reuse was then counted among the cache hits only).
hdf5::CompoundType stats_type(int schema = run_file_schema_version,
                              int terminations = sim::termination_count) {
    using deme::StatsRecord;
    hdf5::CompoundType t(sizeof(StatsRecord));
    t.field<std::int64_t>("tournament", offsetof(StatsRecord, tournament));
    if (schema >= 2) {
        t.field<std::int64_t>("generation", offsetof(StatsRecord, generation));
    }
    t.field<std::int64_t>("evaluations", offsetof(StatsRecord, evaluations))
        .field<std::int64_t>("simulated", offsetof(StatsRecord, simulated))
        .field<std::int64_t>("cache_hits", offsetof(StatsRecord, cache_hits))
        .field<std::int64_t>("simulated_steps", offsetof(StatsRecord, simulated_steps));
    if (schema >= 3) {
        t.field<std::int64_t>("reused_episodes", offsetof(StatsRecord, reused_episodes))
            .field<std::int64_t>("reused_steps", offsetof(StatsRecord, reused_steps));
    }
    t.field<double>("wall_seconds", offsetof(StatsRecord, wall_seconds))
        .field<double>("best", offsetof(StatsRecord, best))
        .field<double>("mean", offsetof(StatsRecord, mean))
        .field<double>("median", offsetof(StatsRecord, median))
        .field<double>("std", offsetof(StatsRecord, std))
        .field<double>("worst", offsetof(StatsRecord, worst))
        .field<double>("mean_length", offsetof(StatsRecord, mean_length))
        .field<double>("mean_effective_length", offsetof(StatsRecord, mean_effective_length));
    // One column per termination reason: a DataFrame cannot hold an array column.
    for (int i = 0; i < terminations; ++i) {
        const auto name = sim::termination_name(static_cast<sim::Termination>(i));
        t.field<std::int64_t>("terminations_" + std::string(name),
                              offsetof(StatsRecord, terminations) +
                                  static_cast<std::size_t>(i) * sizeof(std::int64_t));
    }
    t.field<std::int64_t>("blow_ups", offsetof(StatsRecord, blow_ups))
        .field<std::int64_t>("migrants_in", offsetof(StatsRecord, migrants_in))
        .field<std::int64_t>("migrants_out", offsetof(StatsRecord, migrants_out));
    return t;
}

// A row of /demes/<k>/champions; the genome's integers and reals are in their own
// datasets (champion_instructions, champion_reals), indexed by offsets.
struct ChampionRow {
    std::int64_t tournament;
    double fitness;
    std::uint64_t id;
    std::uint64_t parent_1;
    std::uint64_t parent_2;
    std::int64_t birth_tournament;
    std::int64_t origin_deme;
    std::int64_t steps;
    double duration_s;
    double distance_m;
    double mean_speed_mps;
    double energy_j;
    std::uint8_t termination;
    std::uint8_t fell;
    std::uint8_t blew_up;
    std::uint64_t state_hash;
    double first_step_ahead_s; // no_step_ahead without one
    double weight_over_foot_s;
    const char* program; // canonical program text
};

// first_step_ahead_s's value for an episode without a step forward: a run file stores
// finite numbers only, and a touchdown's time is never negative.
constexpr double no_step_ahead = -1.0;

double step_ahead_column(const control::EpisodeResult& r) {
    return r.first_step_ahead_s.value_or(no_step_ahead);
}
std::optional<double> step_ahead_of_column(double value) {
    return value >= 0.0 ? std::optional<double>(value) : std::nullopt;
}

// The champions row of schema `schema`: versions 1–3 had no first_step_ahead_s (read as
// no step forward: it was not measured), versions 1–4 no weight_over_foot_s (read as 0).
hdf5::CompoundType champion_type(int schema = run_file_schema_version) {
    hdf5::CompoundType t(sizeof(ChampionRow));
    t.field<std::int64_t>("tournament", offsetof(ChampionRow, tournament))
        .field<double>("fitness", offsetof(ChampionRow, fitness))
        .field<std::uint64_t>("id", offsetof(ChampionRow, id))
        .field<std::uint64_t>("parent_1", offsetof(ChampionRow, parent_1))
        .field<std::uint64_t>("parent_2", offsetof(ChampionRow, parent_2))
        .field<std::int64_t>("birth_tournament", offsetof(ChampionRow, birth_tournament))
        .field<std::int64_t>("origin_deme", offsetof(ChampionRow, origin_deme))
        .field<std::int64_t>("steps", offsetof(ChampionRow, steps))
        .field<double>("duration_s", offsetof(ChampionRow, duration_s))
        .field<double>("distance_m", offsetof(ChampionRow, distance_m))
        .field<double>("mean_speed_mps", offsetof(ChampionRow, mean_speed_mps))
        .field<double>("energy_j", offsetof(ChampionRow, energy_j))
        .field<std::uint8_t>("termination", offsetof(ChampionRow, termination))
        .field<std::uint8_t>("fell", offsetof(ChampionRow, fell))
        .field<std::uint8_t>("blew_up", offsetof(ChampionRow, blew_up))
        .field<std::uint64_t>("state_hash", offsetof(ChampionRow, state_hash));
    if (schema >= 4) {
        t.field<double>("first_step_ahead_s", offsetof(ChampionRow, first_step_ahead_s));
    }
    if (schema >= 5) {
        t.field<double>("weight_over_foot_s", offsetof(ChampionRow, weight_over_foot_s));
    }
    t.string_field("program", offsetof(ChampionRow, program));
    return t;
}

struct MigrationRow {
    std::int64_t tournament;
    std::int64_t source;
    std::int64_t destination;
    std::uint64_t id;
    double fitness;
    std::int64_t arrival_tournament;
    std::uint8_t produced_best; // 0 or 1
};

hdf5::CompoundType migration_type() {
    hdf5::CompoundType t(sizeof(MigrationRow));
    t.field<std::int64_t>("tournament", offsetof(MigrationRow, tournament))
        .field<std::int64_t>("source", offsetof(MigrationRow, source))
        .field<std::int64_t>("destination", offsetof(MigrationRow, destination))
        .field<std::uint64_t>("id", offsetof(MigrationRow, id))
        .field<double>("fitness", offsetof(MigrationRow, fitness))
        .field<std::int64_t>("arrival_tournament", offsetof(MigrationRow, arrival_tournament))
        .field<std::uint8_t>("produced_best", offsetof(MigrationRow, produced_best));
    return t;
}

std::vector<std::string> termination_names() {
    std::vector<std::string> names;
    for (int i = 0; i < sim::termination_count; ++i) {
        names.emplace_back(sim::termination_name(static_cast<sim::Termination>(i)));
    }
    return names;
}

// ---------------------------------------------------------------------------------
// Writing.

void write_metadata(const hdf5::Group& root, const RunContents& c) {
    const RunMetadata& m = c.metadata;
    root.write_attribute("format", format_name);
    root.write_attribute("schema_version", std::int64_t{run_file_schema_version});
    root.write_attribute("strider_version", m.strider_version);
    root.write_attribute("git_hash", m.git_hash);
    root.write_attribute("created", m.created);
    root.write_attribute("command_line", m.command_line);
    root.write_attribute("config", m.config_toml);
    root.write_attribute("mode", m.mode);
    if (!m.layout.empty() && m.layout != m.mode) {
        root.write_attribute("layout", m.layout); // only where it is not the mode's
    }
    root.write_attribute("seed", m.seed);
    root.write_attribute("ranks", std::int64_t{m.ranks});
    root.write_attribute("hosts", m.hosts);
    root.write_attribute("ode_version", m.ode_version);
    root.write_attribute("hdf5_version", m.hdf5_version);
    root.write_attribute("mpi_version", m.mpi_version);
    root.write_attribute("status", run_status_name(c.status));
    root.write_attribute("demes", static_cast<std::int64_t>(c.stats.size()));
}

// A program as the bytes of an N×4 dataset: src1, src2, op, dst per instruction.
std::vector<std::uint8_t> instruction_bytes(const std::vector<lgp::Instruction>& instructions) {
    std::vector<std::uint8_t> values;
    values.reserve(instructions.size() * 4);
    for (const lgp::Instruction& ins : instructions) {
        values.insert(values.end(), {ins.src1, ins.src2, ins.op, ins.dst});
    }
    return values;
}

// Writes `instructions` as the N×4 dataset `name`; `extendible` for one that grows by appends.
void write_instructions(const hdf5::Group& group, const std::string& name,
                        const std::vector<lgp::Instruction>& instructions, bool extendible) {
    const std::vector<std::uint8_t> values = instruction_bytes(instructions);
    const std::vector<hsize_t> dims{instructions.size(), 4};
    (extendible ? group.write_extendible<std::uint8_t>(name, values, dims, false)
                : group.write_dataset<std::uint8_t>(name, values, dims))
        .write_attribute("columns", std::vector<std::string>{"src1", "src2", "op", "dst"});
}

// The champions row of `record`, its program text at `text` (alive while the row is used).
ChampionRow champion_row_of(const ChampionRecord& record, const char* text) {
    const deme::Individual& in = record.individual;
    const control::EpisodeResult& r = in.result;
    return {record.tournament,
            r.fitness,
            in.id,
            in.parents[0],
            in.parents[1],
            in.birth_tournament,
            in.origin_deme,
            r.steps,
            r.duration_s,
            r.distance_m,
            r.mean_speed_mps,
            r.energy_j,
            static_cast<std::uint8_t>(r.termination),
            static_cast<std::uint8_t>(r.fell),
            static_cast<std::uint8_t>(r.blew_up),
            r.state_hash,
            step_ahead_column(r),
            r.weight_over_foot_s,
            text};
}

MigrationRow migration_row_of(const MigrationRecord& m) {
    return {m.tournament,
            m.source,
            m.destination,
            m.id,
            m.fitness,
            m.arrival_tournament,
            static_cast<std::uint8_t>(m.produced_best)};
}

// The columns of champion rows: the table's rows and the genomes' flat arrays, with the
// offset where each row's genome ends (counted from `instructions_before` and
// `reals_before`, where the rows before it end).
struct ChampionColumns {
    std::vector<std::string> texts; // the rows' program texts point into these
    std::vector<ChampionRow> rows;
    lgp::Program instructions;
    std::vector<double> reals;
    std::vector<std::int64_t> instruction_ends;
    std::vector<std::int64_t> real_ends;
};

template <class Records>
ChampionColumns champion_columns(const Records& records, const lgp::RegisterLayout& layout,
                                 std::int64_t instructions_before, std::int64_t reals_before) {
    ChampionColumns c;
    for (const ChampionRecord& record : records) {
        c.texts.push_back(lgp::format_program_text(record.individual.program, layout));
    }
    std::size_t i = 0;
    for (const ChampionRecord& record : records) {
        const deme::Individual& in = record.individual;
        c.rows.push_back(champion_row_of(record, c.texts[i++].c_str()));
        c.instructions.insert(c.instructions.end(), in.program.begin(), in.program.end());
        c.reals.insert(c.reals.end(), in.reals.begin(), in.reals.end());
        c.instruction_ends.push_back(instructions_before +
                                     static_cast<std::int64_t>(c.instructions.size()));
        c.real_ends.push_back(reals_before + static_cast<std::int64_t>(c.reals.size()));
    }
    return c;
}

// /demes/<k>'s champion datasets, extendible, holding `champions`.
void write_champions(const hdf5::Group& group, const std::vector<ChampionRecord>& champions,
                     const lgp::RegisterLayout& layout) {
    ChampionColumns c = champion_columns(champions, layout, 0, 0);
    c.instruction_ends.insert(c.instruction_ends.begin(), 0);
    c.real_ends.insert(c.real_ends.begin(), 0);
    const hdf5::CompoundType type = champion_type();
    group.write_table("champions", type, c.rows.data(), c.rows.size())
        .write_attribute("termination_names", termination_names());
    // The genomes' arrays grow by a champion at a time: not compressed (the table is).
    write_instructions(group, "champion_instructions", c.instructions, true);
    group.write_extendible<std::int64_t>("champion_instruction_offsets", c.instruction_ends,
                                         {c.instruction_ends.size()}, false);
    group.write_extendible<double>("champion_reals", c.reals, {c.reals.size()}, false);
    group.write_extendible<std::int64_t>("champion_real_offsets", c.real_ends, {c.real_ends.size()},
                                         false);
}

// Appends `champions` to /demes/<k>'s champion datasets (`group`), whose rows before end
// at `instructions_before` and `reals_before`.
template <class Records>
void append_champions(const hdf5::Group& group, const Records& champions,
                      const lgp::RegisterLayout& layout, std::int64_t instructions_before,
                      std::int64_t reals_before) {
    const ChampionColumns c =
        champion_columns(champions, layout, instructions_before, reals_before);
    group.open_dataset("champions").append_rows(champion_type(), c.rows.data(), c.rows.size());
    group.open_dataset("champion_instructions")
        .append<std::uint8_t>(instruction_bytes(c.instructions));
    group.open_dataset("champion_instruction_offsets").append<std::int64_t>(c.instruction_ends);
    group.open_dataset("champion_reals").append<double>(c.reals);
    group.open_dataset("champion_real_offsets").append<std::int64_t>(c.real_ends);
}

void write_champion_group(const hdf5::Group& root, const ChampionRecord& record,
                          const lgp::RegisterLayout& layout) {
    const hdf5::Group g = root.create_group("champion");
    const deme::Individual& in = record.individual;
    const control::EpisodeResult& r = in.result;
    g.write_attribute("deme", std::int64_t{record.deme});
    g.write_attribute("tournament", record.tournament);
    g.write_attribute("fitness", r.fitness);
    g.write_attribute("id", in.id);
    g.write_attribute("parent_1", in.parents[0]);
    g.write_attribute("parent_2", in.parents[1]);
    g.write_attribute("birth_tournament", in.birth_tournament);
    g.write_attribute("origin_deme", std::int64_t{in.origin_deme});
    g.write_attribute("steps", r.steps);
    g.write_attribute("duration_s", r.duration_s);
    g.write_attribute("distance_m", r.distance_m);
    g.write_attribute("mean_speed_mps", r.mean_speed_mps);
    g.write_attribute("energy_j", r.energy_j);
    g.write_attribute("termination", std::int64_t{static_cast<int>(r.termination)});
    g.write_attribute("termination_name", sim::termination_name(r.termination));
    g.write_attribute("fell", std::int64_t{r.fell});
    g.write_attribute("blew_up", std::int64_t{r.blew_up});
    g.write_attribute("state_hash", r.state_hash);
    g.write_attribute("first_step_ahead_s", step_ahead_column(r));
    g.write_attribute("weight_over_foot_s", r.weight_over_foot_s);
    g.write_attribute("program", lgp::format_program_text(in.program, layout));
    write_instructions(g, "instructions", in.program, false);
    g.write_dataset<double>("reals", in.reals, {in.reals.size()});
}

void write_contents(const hdf5::File& file, const RunContents& c,
                    const lgp::RegisterLayout& layout) {
    const hdf5::Group root = file.root();
    write_metadata(root, c);
    const hdf5::Group demes = root.create_group("demes");
    const hdf5::CompoundType stats = stats_type();
    for (std::size_t k = 0; k < c.stats.size(); ++k) {
        const hdf5::Group group = demes.create_group(std::to_string(k));
        group.write_attribute("checkpoint_tournament", c.checkpoints[k]);
        group.write_attribute("late_migrants", c.late_migrants[k]);
        group.write_attribute("rejected_messages", c.rejected_messages[k]);
        group.write_table("stats", stats, c.stats[k].data(), c.stats[k].size());
        write_champions(group, c.champions[k], layout);
    }
    std::vector<MigrationRow> migrations;
    migrations.reserve(c.migrations.size());
    for (const MigrationRecord& m : c.migrations) {
        migrations.push_back(migration_row_of(m));
    }
    root.write_table("migrations", migration_type(), migrations.data(), migrations.size());
    if (c.has_champion) {
        write_champion_group(root, c.champion, layout);
    }
}

// ---------------------------------------------------------------------------------
// Reading.

[[noreturn]] void unreadable(const fs::path& path, const std::string& reason) {
    throw IoError("cannot read " + path.string() + ": " + reason);
}

RunStatus parse_status(const fs::path& path, const std::string& text) {
    for (const RunStatus s : {RunStatus::running, RunStatus::interrupted, RunStatus::complete}) {
        if (run_status_name(s) == text) {
            return s;
        }
    }
    unreadable(path, "status '" + text + "' is not running, interrupted or complete");
}

// Offsets into a flat array: N + 1 of them, from 0, never decreasing, ending at its size.
void check_offsets(const fs::path& path, const std::string& name,
                   const std::vector<std::int64_t>& offsets, std::size_t rows, std::size_t values) {
    bool ok = offsets.size() == rows + 1 && offsets.front() == 0 &&
              offsets.back() == static_cast<std::int64_t>(values);
    for (std::size_t i = 1; ok && i < offsets.size(); ++i) {
        ok = offsets[i] >= offsets[i - 1];
    }
    if (!ok) {
        unreadable(path, name + " do not index its " + std::to_string(rows) + " rows");
    }
}

lgp::Program read_instructions(const fs::path& path, const hdf5::Group& group,
                               const std::string& name) {
    std::vector<hsize_t> dims;
    const std::vector<std::uint8_t> values = group.read_dataset<std::uint8_t>(name, dims);
    if (dims.size() != 2 || dims[1] != 4) {
        unreadable(path, group.where().path + "/" + name + " is not N×4");
    }
    lgp::Program program(values.size() / 4);
    for (std::size_t i = 0; i < program.size(); ++i) {
        program[i] = {values[4 * i], values[4 * i + 1], values[4 * i + 2], values[4 * i + 3]};
    }
    return program;
}

std::vector<double> read_reals(const fs::path& path, const hdf5::Group& group,
                               const std::string& name) {
    std::vector<hsize_t> dims;
    std::vector<double> values = group.read_dataset<double>(name, dims);
    if (dims.size() != 1) {
        unreadable(path, group.where().path + "/" + name + " is not one-dimensional");
    }
    return values;
}

// A per-deme count attribute: an integer ≥ `least` (-1 for "none yet", or 0).
std::int64_t read_count(const fs::path& path, const hdf5::Group& group, const std::string& name,
                        std::int64_t least) {
    const std::int64_t value = group.read_attribute<std::int64_t>(name);
    if (value < least) {
        unreadable(path, group.where().path + ": " + name + " = " + std::to_string(value) +
                             " is below " + std::to_string(least));
    }
    return value;
}

std::vector<std::int64_t> read_offsets(const hdf5::Group& group, const std::string& name) {
    std::vector<hsize_t> dims;
    return group.read_dataset<std::int64_t>(name, dims);
}

std::vector<ChampionRecord> read_champions(const fs::path& path, const hdf5::Group& group, int deme,
                                           const lgp::RegisterLayout& layout, int schema) {
    std::vector<ChampionRecord> records;
    std::vector<std::string> texts;
    group.read_table<ChampionRow>("champions", champion_type(schema), [&](const ChampionRow& row) {
        ChampionRecord record;
        record.deme = deme;
        record.tournament = row.tournament;
        deme::Individual& in = record.individual;
        in.id = row.id;
        in.parents = {row.parent_1, row.parent_2};
        in.birth_tournament = row.birth_tournament;
        in.origin_deme = static_cast<int>(row.origin_deme);
        control::EpisodeResult& r = in.result;
        r.fitness = row.fitness;
        r.steps = row.steps;
        r.duration_s = row.duration_s;
        r.distance_m = row.distance_m;
        r.mean_speed_mps = row.mean_speed_mps;
        r.energy_j = row.energy_j;
        r.termination = static_cast<sim::Termination>(row.termination);
        r.fell = row.fell != 0;
        r.blew_up = row.blew_up != 0;
        r.state_hash = row.state_hash;
        if (schema >= 4) {
            r.first_step_ahead_s = step_ahead_of_column(row.first_step_ahead_s);
        }
        if (schema >= 5) {
            r.weight_over_foot_s = row.weight_over_foot_s;
        }
        records.push_back(std::move(record));
        texts.emplace_back(row.program != nullptr ? row.program : "");
    });

    const lgp::Program instructions = read_instructions(path, group, "champion_instructions");
    const std::vector<double> reals = read_reals(path, group, "champion_reals");
    const std::vector<std::int64_t> instruction_offsets =
        read_offsets(group, "champion_instruction_offsets");
    const std::vector<std::int64_t> real_offsets = read_offsets(group, "champion_real_offsets");
    const std::string prefix = group.where().path + "/";
    check_offsets(path, prefix + "champion_instruction_offsets", instruction_offsets,
                  records.size(), instructions.size());
    check_offsets(path, prefix + "champion_real_offsets", real_offsets, records.size(),
                  reals.size());
    for (std::size_t i = 0; i < records.size(); ++i) {
        deme::Individual& in = records[i].individual;
        in.program.assign(instructions.begin() + instruction_offsets[i],
                          instructions.begin() + instruction_offsets[i + 1]);
        in.reals.assign(reals.begin() + real_offsets[i], reals.begin() + real_offsets[i + 1]);
        const std::string where = champion_where(deme, records[i].tournament);
        check_individual("read", path, where, in, layout);
        // The text is for people and notebooks; the integers are the genome. They agree.
        if (texts[i] != lgp::format_program_text(in.program, layout)) {
            unreadable(path, where + ": program text does not match champion_instructions");
        }
    }
    return records;
}

ChampionRecord read_champion_group(const fs::path& path, const hdf5::Group& root,
                                   const lgp::RegisterLayout& layout, int schema) {
    const hdf5::Group g = root.open_group("champion");
    ChampionRecord record;
    record.deme = static_cast<int>(g.read_attribute<std::int64_t>("deme"));
    record.tournament = g.read_attribute<std::int64_t>("tournament");
    deme::Individual& in = record.individual;
    in.id = g.read_attribute<std::uint64_t>("id");
    in.parents = {g.read_attribute<std::uint64_t>("parent_1"),
                  g.read_attribute<std::uint64_t>("parent_2")};
    in.birth_tournament = g.read_attribute<std::int64_t>("birth_tournament");
    in.origin_deme = static_cast<int>(g.read_attribute<std::int64_t>("origin_deme"));
    control::EpisodeResult& r = in.result;
    r.fitness = g.read_attribute<double>("fitness");
    r.steps = g.read_attribute<std::int64_t>("steps");
    r.duration_s = g.read_attribute<double>("duration_s");
    r.distance_m = g.read_attribute<double>("distance_m");
    r.mean_speed_mps = g.read_attribute<double>("mean_speed_mps");
    r.energy_j = g.read_attribute<double>("energy_j");
    const std::int64_t termination = g.read_attribute<std::int64_t>("termination");
    if (termination < 0 || termination >= sim::termination_count) {
        unreadable(path, "/champion: termination code " + std::to_string(termination) +
                             " is not one of 0…" + std::to_string(sim::termination_count - 1));
    }
    r.termination = static_cast<sim::Termination>(termination);
    r.fell = g.read_attribute<std::int64_t>("fell") != 0;
    r.blew_up = g.read_attribute<std::int64_t>("blew_up") != 0;
    r.state_hash = g.read_attribute<std::uint64_t>("state_hash");
    if (schema >= 4) {
        r.first_step_ahead_s = step_ahead_of_column(g.read_attribute<double>("first_step_ahead_s"));
    }
    if (schema >= 5) {
        r.weight_over_foot_s = g.read_attribute<double>("weight_over_foot_s");
    }
    in.program = read_instructions(path, g, "instructions");
    in.reals = read_reals(path, g, "reals");
    check_individual("read", path, "/champion", in, layout);
    if (g.read_string_attribute("program") != lgp::format_program_text(in.program, layout)) {
        unreadable(path, "/champion: program text does not match /champion/instructions");
    }
    return record;
}

RunMetadata read_metadata(const hdf5::Group& root) {
    RunMetadata m;
    m.strider_version = root.read_string_attribute("strider_version");
    m.git_hash = root.read_string_attribute("git_hash");
    m.created = root.read_string_attribute("created");
    m.command_line = root.read_string_attribute("command_line");
    m.config_toml = root.read_string_attribute("config");
    m.mode = root.read_string_attribute("mode");
    if (root.has_attribute("layout")) {
        m.layout = root.read_string_attribute("layout");
    }
    m.seed = root.read_attribute<std::uint64_t>("seed");
    m.ranks = static_cast<int>(root.read_attribute<std::int64_t>("ranks"));
    m.hosts = root.read_strings_attribute("hosts");
    m.ode_version = root.read_string_attribute("ode_version");
    m.hdf5_version = root.read_string_attribute("hdf5_version");
    m.mpi_version = root.read_string_attribute("mpi_version");
    return m;
}

// The best of all champion records by better_champion; false when there is none.
bool best_champion(const std::vector<std::vector<ChampionRecord>>& champions,
                   const deme::SupportSchedule& schedule, ChampionRecord& best) {
    const ChampionRecord* found = nullptr;
    for (const auto& deme : champions) {
        for (const ChampionRecord& record : deme) {
            if (found == nullptr || better_champion(record, *found, schedule)) {
                found = &record;
            }
        }
    }
    if (found != nullptr) {
        best = *found;
    }
    return found != nullptr;
}

} // namespace

std::string_view run_status_name(RunStatus status) {
    switch (status) {
    case RunStatus::running:
        return "running";
    case RunStatus::interrupted:
        return "interrupted";
    case RunStatus::complete:
        return "complete";
    }
    return "unknown";
}

bool better_champion(const ChampionRecord& a, const ChampionRecord& b,
                     const deme::SupportSchedule& schedule) {
    const int stage_a = schedule.stage(a.tournament);
    const int stage_b = schedule.stage(b.tournament);
    if (stage_a != stage_b) {
        return stage_a > stage_b;
    }
    if (a.individual.fitness() != b.individual.fitness()) {
        return a.individual.fitness() > b.individual.fitness();
    }
    if (a.tournament != b.tournament) {
        return a.tournament < b.tournament;
    }
    return a.deme < b.deme;
}

// ---------------------------------------------------------------------------------
// The writer's state: what the run holds, the rows the spare copy lacks, and what each
// copy holds.

namespace {

// The rows of a table from index `first` on (those before are in both copies).
template <class Row>
struct Tail {
    std::int64_t first = 0;
    std::deque<Row> rows;

    std::int64_t end() const { return first + static_cast<std::int64_t>(rows.size()); }
    // The rows from index `from` (≥ first) on. (A pair of iterators of its own: clang
    // with libstdc++ 12, the fuzz build's, cannot instantiate std::ranges::subrange here.)
    struct Rows {
        typename std::deque<Row>::const_iterator first, last;
        auto begin() const { return first; }
        auto end() const { return last; }
    };
    Rows from(std::int64_t from) const { return {rows.begin() + (from - first), rows.end()}; }
    void drop_before(std::int64_t index) {
        while (first < index && !rows.empty()) {
            rows.pop_front();
            ++first;
        }
    }
};

// A champion row and where its genome starts in champion_instructions and champion_reals.
struct ChampionEntry {
    ChampionRecord record;
    std::int64_t instructions_before = 0;
    std::int64_t reals_before = 0;
};

// One migration to a destination, as mark_produced_best needs it.
struct Arrival {
    std::int64_t row = 0; // in /migrations
    std::uint64_t id = 0;
    bool produced_best = false;
};

// What one copy of the file holds: every change stamped up to `edit`, and the rows below
// these counts.
struct Snapshot {
    std::uint64_t edit = 0;
    std::vector<std::int64_t> stats;
    std::vector<std::int64_t> champions;
    std::int64_t migrations = 0;

    friend bool operator==(const Snapshot&, const Snapshot&) = default;
};

// The chunk size of the run file's tables, for the bounds of what a write adds.
constexpr auto chunk_bytes = static_cast<std::int64_t>(hdf5::extendible_chunk_bytes);

// What a champion row and its genome take at most, uncompressed, with its program text.
std::int64_t champion_bytes(const ChampionRecord& c) {
    const deme::Individual& in = c.individual;
    return 256 + 64 * static_cast<std::int64_t>(in.program.size()) +
           8 * static_cast<std::int64_t>(in.reals.size());
}

std::atomic<bool> swap_names{true}; // set_name_swap_for_tests

// Swaps the names `a` and `b` in one step; false where the file system cannot.
bool exchange_names(const fs::path& a, const fs::path& b, const fs::path& shown) {
    if (!swap_names) {
        return false;
    }
    if (::renameat2(AT_FDCWD, a.c_str(), AT_FDCWD, b.c_str(), RENAME_EXCHANGE) == 0) {
        return true;
    }
    const int error = errno;
    if (error == EINVAL || error == ENOSYS || error == ENOTSUP || error == EOPNOTSUPP) {
        return false;
    }
    throw IoError("cannot write " + shown.string() + ": swap with " + a.filename().string() + ": " +
                  std::strerror(error));
}

// Reserves `bytes` past the end of `path`, so that HDF5's writes into it cannot meet a
// full disk (or a file-size limit): the reservation fails instead, before HDF5 opens it.
// HDF5 cuts the file back to its own end when it closes it.
void reserve_space(const fs::path& path, std::int64_t bytes, const fs::path& shown) {
    const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
    if (fd < 0) {
        throw IoError("cannot write " + shown.string() + ": open " + path.filename().string() +
                      ": " + std::strerror(errno));
    }
    struct stat st {};
    int error = ::fstat(fd, &st) == 0 ? 0 : errno;
    if (error == 0) {
        error = ::posix_fallocate(fd, st.st_size, bytes);
    }
    ::close(fd);
    if (error != 0) {
        throw IoError("cannot write " + shown.string() + ": " + std::strerror(error));
    }
}

} // namespace

struct RunFile::State {
    struct Deme {
        Tail<deme::StatsRecord> stats;
        Tail<ChampionEntry> champions;
        std::optional<std::int64_t> last_stats;    // the tournament of the last stats row
        std::optional<std::int64_t> last_champion; // and of the last champion
        std::int64_t instructions = 0;             // in champion_instructions, every champion's
        std::int64_t reals = 0;
        std::int64_t late = 0;
        std::int64_t rejected = 0;
        std::vector<Arrival> arrivals; // every migration to this deme, in order
        std::int64_t last_arrival = 0;
        std::uint64_t attributes_edit = 0; // the last change of the three counts
    };
    // A changed produced_best flag: deme `destination`'s arrival `index`.
    struct FlagEdit {
        std::uint64_t edit;
        int destination;
        std::size_t index;
    };

    fs::path path;
    fs::path spare;
    RunMetadata metadata;
    const lgp::RegisterLayout* layout = nullptr;
    deme::SupportSchedule schedule; // the champions' order (better_champion)
    RunStatus status = RunStatus::running;
    std::vector<Deme> demes;
    std::vector<std::int64_t> checkpoints; // per deme: its committed checkpoint
    Tail<MigrationRecord> migrations;
    std::vector<FlagEdit> flag_edits;
    bool has_champion = false;
    ChampionRecord champion;

    // Every change gets the next stamp; a copy holding stamp s needs the later ones.
    std::uint64_t edit = 0;
    std::uint64_t status_edit = 0;
    std::uint64_t champion_edit = 0;
    Snapshot main;                // what the file under the name holds
    std::optional<Snapshot> kept; // what the spare holds; none: unknown or absent

    Snapshot now() const {
        Snapshot s;
        s.edit = edit;
        for (const Deme& d : demes) {
            s.stats.push_back(d.stats.end());
            s.champions.push_back(d.champions.end());
        }
        s.migrations = migrations.end();
        return s;
    }

    // The bytes HDF5 may add to a copy holding `s` while it is brought up to date: the new
    // rows uncompressed, a rewritten last chunk per table, and room for metadata, twice.
    std::int64_t growth_from(const Snapshot& s) const {
        constexpr std::int64_t chunk = chunk_bytes;
        std::int64_t bytes = 256 * 1024;
        for (std::size_t k = 0; k < demes.size(); ++k) {
            const Deme& d = demes[k];
            const std::int64_t stats = d.stats.end() - s.stats[k];
            if (stats > 0) {
                bytes += stats * static_cast<std::int64_t>(sizeof(deme::StatsRecord)) + chunk;
            }
            if (d.champions.end() > s.champions[k]) {
                bytes += 5 * chunk;
                for (const ChampionEntry& c : d.champions.from(s.champions[k])) {
                    bytes += champion_bytes(c.record);
                }
            }
            if (d.attributes_edit > s.edit) {
                bytes += 4096;
            }
        }
        const std::int64_t migrations_added = migrations.end() - s.migrations;
        bytes += migrations_added * static_cast<std::int64_t>(sizeof(MigrationRow)) + chunk +
                 static_cast<std::int64_t>(flag_edits.size()) * 64;
        if (champion_edit > s.edit && has_champion) {
            bytes += 64 * 1024 + champion_bytes(champion);
        }
        return 2 * bytes;
    }

    void update(const hdf5::Group& root, const Snapshot& s) const;
    void write_spare();
    void forget_what_both_copies_hold();
};

// Writes into `root` (a copy holding `s`) everything it lacks.
void RunFile::State::update(const hdf5::Group& root, const Snapshot& s) const {
    if (status_edit > s.edit) {
        root.write_attribute("status", run_status_name(status));
    }
    const hdf5::Group demes_group = root.open_group("demes");
    const hdf5::CompoundType stats_row = stats_type();
    for (std::size_t k = 0; k < demes.size(); ++k) {
        const Deme& d = demes[k];
        const bool stats = d.stats.end() > s.stats[k];
        const bool champions = d.champions.end() > s.champions[k];
        const bool attributes = d.attributes_edit > s.edit;
        if (!stats && !champions && !attributes) {
            continue;
        }
        const hdf5::Group group = demes_group.open_group(std::to_string(k));
        if (attributes) {
            group.write_attribute("checkpoint_tournament", checkpoints[k]);
            group.write_attribute("late_migrants", d.late);
            group.write_attribute("rejected_messages", d.rejected);
        }
        if (stats) {
            const std::vector<deme::StatsRecord> rows(d.stats.from(s.stats[k]).begin(),
                                                      d.stats.rows.end());
            group.open_dataset("stats").append_rows(stats_row, rows.data(), rows.size());
        }
        if (champions) {
            const auto entries = d.champions.from(s.champions[k]);
            const ChampionEntry& first = *entries.begin();
            std::vector<ChampionRecord> records;
            for (const ChampionEntry& c : entries) {
                records.push_back(c.record);
            }
            append_champions(group, records, *layout, first.instructions_before,
                             first.reals_before);
        }
    }
    const hdf5::CompoundType migration_row = migration_type();
    if (migrations.end() > s.migrations) {
        std::vector<MigrationRow> rows;
        for (const MigrationRecord& m : migrations.from(s.migrations)) {
            rows.push_back(migration_row_of(m));
        }
        root.open_dataset("migrations").append_rows(migration_row, rows.data(), rows.size());
    }
    // Flags changed since `s` on rows it already holds (the appended rows carry theirs).
    std::vector<std::pair<hsize_t, std::uint8_t>> flags;
    for (const FlagEdit& e : flag_edits) {
        const Arrival& a = demes[static_cast<std::size_t>(e.destination)].arrivals[e.index];
        if (e.edit > s.edit && a.row < s.migrations) {
            flags.emplace_back(static_cast<hsize_t>(a.row),
                               static_cast<std::uint8_t>(a.produced_best));
        }
    }
    if (!flags.empty()) {
        std::sort(flags.begin(), flags.end());
        flags.erase(std::unique(flags.begin(), flags.end(),
                                [](const auto& a, const auto& b) { return a.first == b.first; }),
                    flags.end());
        std::vector<hsize_t> indices;
        std::vector<std::uint8_t> values;
        for (const auto& [row, value] : flags) {
            indices.push_back(row);
            values.push_back(value);
        }
        hdf5::CompoundType flag_only(sizeof(std::uint8_t));
        flag_only.field<std::uint8_t>("produced_best", 0);
        root.open_dataset("migrations").write_fields_at(flag_only, indices, values.data());
    }
    if (champion_edit > s.edit) {
        if (root.has("champion")) {
            root.remove("champion");
        }
        if (has_champion) {
            write_champion_group(root, champion, *layout);
        }
    }
}

// Brings the spare up to date, closed and on disk; first a copy of the file when what
// the spare holds is unknown (kept is empty).
void RunFile::State::write_spare() {
    try {
        if (!kept) {
            // A new file, not the old one truncated: a reader may still hold that open.
            fs::remove(spare);
            fs::copy_file(path, spare);
            kept = main;
        }
    } catch (const fs::filesystem_error& e) {
        throw IoError("cannot write " + path.string() + ": copy to " + spare.filename().string() +
                      ": " + e.code().message());
    }
    reserve_space(spare, growth_from(*kept), path);
    hdf5::File file = hdf5::File::open_for_update(spare, path.string());
    update(file.root(), *kept);
    file.close();
    atomic_file_detail::sync(spare, false, path);
}

// Drops the rows and flag changes that both copies hold.
void RunFile::State::forget_what_both_copies_hold() {
    const Snapshot& older = kept ? *kept : main;
    for (std::size_t k = 0; k < demes.size(); ++k) {
        demes[k].stats.drop_before(older.stats[k]);
        demes[k].champions.drop_before(older.champions[k]);
    }
    migrations.drop_before(older.migrations);
    std::erase_if(flag_edits, [&](const FlagEdit& e) { return e.edit <= older.edit; });
}

namespace {

// A writer's state for `contents`, all of which the file (written at once) holds.
std::unique_ptr<RunFile::State> state_of(const fs::path& path, RunContents&& contents,
                                         const deme::SupportSchedule& schedule);

} // namespace

RunFile::RunFile(std::unique_ptr<State> state) : state_(std::move(state)) {}
RunFile::RunFile(RunFile&&) noexcept = default;
RunFile& RunFile::operator=(RunFile&&) noexcept = default;
RunFile::~RunFile() = default;

fs::path RunFile::spare_of(const fs::path& path) {
    std::string name = path.filename().string();
    name.insert(0, 1, '.');
    name += ".spare";
    return path.parent_path() / name;
}

namespace {

// An upper bound of the bytes HDF5 writes for `contents`: rows uncompressed, a chunk
// per dataset, room for metadata.
std::int64_t bytes_of(const RunContents& contents) {
    std::int64_t bytes = 1 << 20;
    for (std::size_t k = 0; k < contents.stats.size(); ++k) {
        bytes += 8 * chunk_bytes +
                 static_cast<std::int64_t>(contents.stats[k].size() * sizeof(deme::StatsRecord));
        for (const ChampionRecord& c : contents.champions[k]) {
            bytes += champion_bytes(c);
        }
    }
    bytes += static_cast<std::int64_t>(contents.migrations.size() * sizeof(MigrationRow));
    if (contents.has_champion) {
        bytes += 64 * 1024 + champion_bytes(contents.champion);
    }
    return 2 * bytes;
}

// Writes `contents` as the whole file under `path`, atomically (a new run's file, or a
// resume's), and removes a spare beside it: it is no copy of this one. HDF5 writes only
// into space reserved before (reserve_space): the empty file it creates into 64 KiB
// reserved at once, then the contents into the space they need.
void write_whole(const fs::path& path, const RunContents& contents,
                 const lgp::RegisterLayout& layout) {
    std::error_code ec;
    fs::remove(RunFile::spare_of(path), ec);
    // Errors name the run file, not the temporary one.
    replace_file(path, [&](const fs::path& temporary) {
        {
            hdf5::File empty = hdf5::File::create(temporary, path.string(), true);
            reserve_space(temporary, 64 * 1024, path);
            empty.close();
        }
        reserve_space(temporary, bytes_of(contents), path);
        hdf5::File file = hdf5::File::open_for_update(temporary, path.string());
        write_contents(file, contents, layout);
        file.close();
    });
}

std::unique_ptr<RunFile::State> state_of(const fs::path& path, RunContents&& contents,
                                         const deme::SupportSchedule& schedule) {
    auto state = std::make_unique<RunFile::State>();
    RunFile::State& s = *state;
    s.path = path;
    s.spare = RunFile::spare_of(path);
    s.metadata = std::move(contents.metadata);
    s.layout = &layout_of_mode("write", path, s.metadata);
    s.schedule = schedule;
    s.status = contents.status;
    const std::size_t demes = contents.stats.size();
    s.demes.resize(demes);
    s.checkpoints = contents.checkpoints;
    for (std::size_t k = 0; k < demes; ++k) {
        RunFile::State::Deme& d = s.demes[k];
        d.stats.first = static_cast<std::int64_t>(contents.stats[k].size());
        if (!contents.stats[k].empty()) {
            d.last_stats = contents.stats[k].back().tournament;
        }
        d.champions.first = static_cast<std::int64_t>(contents.champions[k].size());
        if (!contents.champions[k].empty()) {
            d.last_champion = contents.champions[k].back().tournament;
        }
        for (const ChampionRecord& c : contents.champions[k]) {
            d.instructions += static_cast<std::int64_t>(c.individual.program.size());
            d.reals += static_cast<std::int64_t>(c.individual.reals.size());
        }
        d.late = contents.late_migrants[k];
        d.rejected = contents.rejected_messages[k];
    }
    std::int64_t row = 0;
    for (const MigrationRecord& m : contents.migrations) {
        RunFile::State::Deme& d = s.demes[static_cast<std::size_t>(m.destination)];
        d.arrivals.push_back({row++, m.id, m.produced_best});
        d.last_arrival = std::max(d.last_arrival, m.arrival_tournament);
    }
    s.migrations.first = row;
    s.has_champion = contents.has_champion;
    s.champion = std::move(contents.champion);
    s.main = s.now();
    return state;
}

} // namespace

RunFile RunFile::create(const fs::path& path, const RunMetadata& metadata, int demes,
                        bool overwrite, const deme::SupportSchedule& schedule) {
    if (demes < 1 || demes > max_demes) {
        throw std::invalid_argument("RunFile::create: demes must be in 1…65536");
    }
    check_writable(path);
    std::error_code ec;
    if (!overwrite && fs::exists(fs::symlink_status(path, ec))) {
        throw IoError("cannot create run file " + path.string() +
                      ": it exists (pass --overwrite or --resume)");
    }
    const lgp::RegisterLayout& layout = layout_of_mode("write", path, metadata);
    remove_stale_temporaries(path);
    RunContents contents;
    contents.metadata = metadata;
    const auto n = static_cast<std::size_t>(demes);
    contents.stats.resize(n);
    contents.champions.resize(n);
    contents.checkpoints.assign(n, -1);
    contents.late_migrants.assign(n, 0);
    contents.rejected_messages.assign(n, 0);
    write_whole(path, contents, layout);
    return RunFile(state_of(path, std::move(contents), schedule));
}

RunFile RunFile::resume(const fs::path& path, const deme::SupportSchedule& schedule) {
    RunContents contents = read_run_file(path);
    const std::size_t demes = contents.stats.size();
    for (std::size_t k = 0; k < demes; ++k) {
        if (contents.checkpoints[k] < 0) {
            throw IoError("cannot resume " + path.string() + ": deme " + std::to_string(k) +
                          " has no checkpoint yet (start again with --overwrite)");
        }
    }
    // Records from after a deme's committed checkpoint will be made again by the resumed run.
    for (std::size_t k = 0; k < demes; ++k) {
        const std::int64_t last = contents.checkpoints[k];
        std::erase_if(contents.stats[k],
                      [last](const deme::StatsRecord& r) { return r.tournament > last; });
        std::erase_if(contents.champions[k],
                      [last](const ChampionRecord& r) { return r.tournament > last; });
    }
    // A migrant is in its destination's checkpoint when it arrived by then; a later
    // arrival is undone with the destination's state and will be reported again.
    std::erase_if(contents.migrations, [&](const MigrationRecord& m) {
        return m.arrival_tournament > contents.checkpoints[static_cast<std::size_t>(m.destination)];
    });
    // The demes' bests are those of their checkpoints now; their ancestry is reported anew.
    for (MigrationRecord& m : contents.migrations) {
        m.produced_best = false;
    }
    contents.has_champion = best_champion(contents.champions, schedule, contents.champion);
    if (!contents.has_champion) {
        contents.champion = ChampionRecord{};
    }
    contents.status = RunStatus::running;
    // Written anew, in this Strider's schema (older rows read with the defaults of the
    // columns they lacked) and with extendible datasets.
    contents.schema_version = run_file_schema_version;
    remove_stale_temporaries(path);
    write_whole(path, contents, layout_of_mode("write", path, contents.metadata));
    return RunFile(state_of(path, std::move(contents), schedule));
}

void RunFile::append_stats(int deme, const deme::StatsRecord& record) {
    State& s = *state_;
    if (deme < 0 || static_cast<std::size_t>(deme) >= s.demes.size()) {
        throw std::out_of_range("RunFile::append_stats: deme " + std::to_string(deme) +
                                " is not in the run");
    }
    const std::string where = stats_where(deme, record.tournament);
    check_stats("write", s.path, where, record);
    State::Deme& d = s.demes[static_cast<std::size_t>(deme)];
    if (d.last_stats && record.tournament <= *d.last_stats) {
        throw IoError("cannot write " + s.path.string() + ": " + where +
                      " comes after tournament " + std::to_string(*d.last_stats) +
                      " (a deme's stats tournaments must increase)");
    }
    d.stats.rows.push_back(record);
    d.last_stats = record.tournament;
}

void RunFile::add_champion(const ChampionRecord& record) {
    State& s = *state_;
    if (record.deme < 0 || static_cast<std::size_t>(record.deme) >= s.demes.size()) {
        throw std::out_of_range("RunFile::add_champion: deme " + std::to_string(record.deme) +
                                " is not in the run");
    }
    const std::string where = champion_where(record.deme, record.tournament);
    check_individual("write", s.path, where, record.individual, *s.layout);
    State::Deme& d = s.demes[static_cast<std::size_t>(record.deme)];
    if (d.last_champion && record.tournament < *d.last_champion) {
        throw IoError("cannot write " + s.path.string() + ": " + where +
                      " comes after tournament " + std::to_string(*d.last_champion) +
                      " (a deme's champion tournaments must not decrease)");
    }
    d.champions.rows.push_back({record, d.instructions, d.reals});
    d.instructions += static_cast<std::int64_t>(record.individual.program.size());
    d.reals += static_cast<std::int64_t>(record.individual.reals.size());
    d.last_champion = record.tournament;
    if (!s.has_champion || better_champion(record, s.champion, s.schedule)) {
        s.champion = record;
        s.has_champion = true;
        s.champion_edit = ++s.edit;
    }
}

void RunFile::append_migration(const MigrationRecord& record) {
    State& s = *state_;
    const auto demes = static_cast<int>(s.demes.size());
    if (record.source < 0 || record.source >= demes || record.destination < 0 ||
        record.destination >= demes) {
        throw std::out_of_range("RunFile::append_migration: deme " + std::to_string(record.source) +
                                " or " + std::to_string(record.destination) + " is not in the run");
    }
    const std::string where = migration_where(record);
    if (std::string problem = migration_problem(record); !problem.empty()) {
        throw IoError("cannot write " + s.path.string() + ": " + where + ": " + problem);
    }
    require_finite("write", s.path, where, "fitness", record.fitness);
    State::Deme& d = s.demes[static_cast<std::size_t>(record.destination)];
    if (record.arrival_tournament < d.last_arrival) {
        throw IoError("cannot write " + s.path.string() + ": " +
                      out_of_order(record, d.last_arrival));
    }
    d.arrivals.push_back({s.migrations.end(), record.id, record.produced_best});
    s.migrations.rows.push_back(record);
    d.last_arrival = record.arrival_tournament;
}

namespace {

// The deme's index after checking that the run has it; `what` names the call.
std::size_t deme_index(const RunFile::State& s, int deme, std::string_view what) {
    if (deme < 0 || static_cast<std::size_t>(deme) >= s.demes.size()) {
        throw IoError("cannot write " + s.path.string() + ": " + std::string(what) + ": deme " +
                      std::to_string(deme) + " is not in the run (0…" +
                      std::to_string(s.demes.size() - 1) + ")");
    }
    return static_cast<std::size_t>(deme);
}

} // namespace

void RunFile::commit_checkpoint(int deme, std::int64_t tournament) {
    State& s = *state_;
    const std::size_t k = deme_index(s, deme, "checkpoint");
    const std::string where = "/demes/" + std::to_string(deme) + ": checkpoint of tournament " +
                              std::to_string(tournament);
    if (tournament < 0) {
        throw IoError("cannot write " + s.path.string() + ": " + where +
                      ": the tournament is negative");
    }
    // A resume must never go back behind a checkpoint that was already committed.
    if (tournament < s.checkpoints[k]) {
        throw IoError("cannot write " + s.path.string() + ": " + where +
                      " is older than the committed one of tournament " +
                      std::to_string(s.checkpoints[k]));
    }
    s.checkpoints[k] = tournament;
    s.demes[k].attributes_edit = ++s.edit;
}

void RunFile::set_migrant_totals(int deme, std::int64_t late, std::int64_t rejected) {
    State& s = *state_;
    const std::size_t k = deme_index(s, deme, "migrant totals");
    if (late < 0 || rejected < 0) {
        throw IoError("cannot write " + s.path.string() + ": /demes/" + std::to_string(deme) +
                      ": late_migrants = " + std::to_string(late) + ", rejected_messages = " +
                      std::to_string(rejected) + " (totals are not negative)");
    }
    State::Deme& d = s.demes[k];
    if (d.late != late || d.rejected != rejected) {
        d.late = late;
        d.rejected = rejected;
        d.attributes_edit = ++s.edit;
    }
}

void RunFile::mark_produced_best(int destination, std::span<const std::uint64_t> ancestors) {
    State& s = *state_;
    const std::size_t k = deme_index(s, destination, "produced_best");
    if (std::adjacent_find(ancestors.begin(), ancestors.end(), std::greater_equal<>()) !=
        ancestors.end()) {
        throw std::invalid_argument(
            "RunFile::mark_produced_best: the ancestor ids are not strictly ascending");
    }
    std::vector<Arrival>& arrivals = s.demes[k].arrivals;
    for (std::size_t i = 0; i < arrivals.size(); ++i) {
        Arrival& a = arrivals[i];
        const bool flag = std::binary_search(ancestors.begin(), ancestors.end(), a.id);
        if (flag == a.produced_best) {
            continue;
        }
        a.produced_best = flag;
        if (a.row >= s.migrations.first) {
            s.migrations.rows[static_cast<std::size_t>(a.row - s.migrations.first)].produced_best =
                flag;
        }
        s.flag_edits.push_back({++s.edit, destination, i});
    }
}

void RunFile::set_status(RunStatus status) {
    State& s = *state_;
    if (s.status != status) {
        s.status = status;
        s.status_edit = ++s.edit;
    }
}

void RunFile::flush() {
    State& s = *state_;
    const Snapshot now = s.now();
    if (now == s.main) {
        return; // the file holds everything already
    }
    try {
        try {
            s.write_spare();
        } catch (const IoError&) {
            if (!s.kept) {
                throw;
            }
            // The spare was not what this writer left (removed, damaged, or held open by a
            // reader, whose lock HDF5 respects): once more, from a new copy of the file.
            s.kept.reset();
            s.write_spare();
        }
        const bool swapped = exchange_names(s.spare, s.path, s.path);
        if (!swapped) {
            fs::rename(s.spare, s.path);
        }
        // The spare is the file as it was (or gone, where names cannot be swapped).
        s.kept = swapped ? std::optional<Snapshot>(s.main) : std::nullopt;
        s.main = now;
        atomic_file_detail::sync(atomic_file_detail::folder_of(s.path), true, s.path);
    } catch (...) {
        // What the spare holds is unknown now: it is made again from the file next time.
        s.kept.reset();
        std::error_code ec;
        fs::remove(s.spare, ec);
        try {
            throw;
        } catch (const fs::filesystem_error& e) {
            throw IoError("cannot write " + s.path.string() + ": " + e.code().message());
        }
    }
    s.forget_what_both_copies_hold();
}

void set_name_swap_for_tests(bool available) {
    swap_names = available;
}

int RunFile::demes() const {
    return static_cast<int>(state_->demes.size());
}
const std::vector<std::int64_t>& RunFile::checkpoints() const {
    return state_->checkpoints;
}
bool RunFile::has_champion() const {
    return state_->has_champion;
}
const ChampionRecord& RunFile::champion() const {
    return state_->champion;
}
const fs::path& RunFile::path() const {
    return state_->path;
}

std::size_t RunFile::rows_in_memory() const {
    const State& s = *state_;
    std::size_t rows = s.migrations.rows.size();
    for (const State::Deme& d : s.demes) {
        rows += d.stats.rows.size() + d.champions.rows.size();
    }
    return rows;
}

namespace {

// The root's format and schema version, refused with one line unless this Strider
// reads them.
int read_schema_version(const fs::path& path, const hdf5::Group& root) {
    if (!root.has_attribute("format") || root.read_string_attribute("format") != format_name) {
        unreadable(path, "not a Strider run file (no attribute format = \"strider-run\")");
    }
    const std::int64_t schema = root.read_attribute<std::int64_t>("schema_version");
    if (schema > run_file_schema_version) {
        unreadable(path, "schema version " + std::to_string(schema) +
                             " is newer than this Strider reads (" +
                             std::to_string(run_file_schema_version) + "); use a newer Strider");
    }
    if (schema < 1) {
        unreadable(path, "schema version " + std::to_string(schema) + " is not a valid version");
    }
    return static_cast<int>(schema);
}

// /demes/<k> for every deme: its stats rows, champions and counts, into `c`.
void read_demes(const fs::path& path, const hdf5::Group& root, const lgp::RegisterLayout& layout,
                std::int64_t demes, RunContents& c) {
    c.stats.resize(static_cast<std::size_t>(demes));
    c.champions.resize(static_cast<std::size_t>(demes));
    c.checkpoints.resize(static_cast<std::size_t>(demes));
    c.late_migrants.resize(static_cast<std::size_t>(demes));
    c.rejected_messages.resize(static_cast<std::size_t>(demes));
    const hdf5::Group demes_group = root.open_group("demes");
    for (int k = 0; k < static_cast<int>(demes); ++k) {
        const hdf5::Group group = demes_group.open_group(std::to_string(k));
        // A file from before the EvoDyn-mode codes reads with those counts at 0.
        const std::string newest =
            "terminations_" + std::string(sim::termination_name(sim::Termination::long_first_step));
        const hdf5::CompoundType stats = group.table_has_field("stats", newest)
                                             ? stats_type(c.schema_version)
                                             : stats_type(c.schema_version, first_terminations);
        const auto i = static_cast<std::size_t>(k);
        c.checkpoints[i] = read_count(path, group, "checkpoint_tournament", -1);
        c.late_migrants[i] = read_count(path, group, "late_migrants", 0);
        c.rejected_messages[i] = read_count(path, group, "rejected_messages", 0);
        auto& records = c.stats[i];
        group.read_table<deme::StatsRecord>(
            "stats", stats, [&](const deme::StatsRecord& r) { records.push_back(r); });
        for (const deme::StatsRecord& r : records) {
            check_stats("read", path, stats_where(k, r.tournament), r);
        }
        c.champions[i] = read_champions(path, group, k, layout, c.schema_version);
    }
}

// /migrations, each row checked (demes of the run, finite fitness, arrivals in order
// per destination).
std::vector<MigrationRecord> read_migrations(const fs::path& path, const hdf5::Group& root,
                                             std::int64_t demes) {
    std::vector<MigrationRecord> migrations;
    std::vector<std::int64_t> last(static_cast<std::size_t>(demes), 0);
    root.read_table<MigrationRow>("migrations", migration_type(), [&](const MigrationRow& row) {
        if (row.source < 0 || row.source >= demes || row.destination < 0 ||
            row.destination >= demes) {
            unreadable(path, "/migrations: tournament " + std::to_string(row.tournament) +
                                 ": deme " + std::to_string(row.source) + " → " +
                                 std::to_string(row.destination) + " is not in the run");
        }
        const MigrationRecord m{row.tournament,
                                static_cast<int>(row.source),
                                static_cast<int>(row.destination),
                                row.id,
                                row.fitness,
                                row.arrival_tournament,
                                row.produced_best != 0};
        if (std::string problem = migration_problem(m); !problem.empty()) {
            unreadable(path, migration_where(m) + ": " + problem);
        }
        require_finite("read", path, migration_where(m), "fitness", m.fitness);
        if (row.produced_best > 1) {
            unreadable(path, migration_where(m) + ": produced_best is " +
                                 std::to_string(row.produced_best) + " (0 or 1)");
        }
        std::int64_t& l = last[static_cast<std::size_t>(m.destination)];
        if (m.arrival_tournament < l) {
            unreadable(path, out_of_order(m, l));
        }
        l = m.arrival_tournament;
        migrations.push_back(m);
    });
    return migrations;
}

} // namespace

RunContents read_run_file(const fs::path& path) {
    std::error_code ec;
    if (!fs::exists(path, ec)) {
        unreadable(path, "no such file");
    }
    if (fs::is_directory(path, ec)) {
        unreadable(path, "is a folder");
    }
    if (!hdf5::is_hdf5(path)) {
        unreadable(path, "not an HDF5 file");
    }
    const hdf5::File file = hdf5::File::open(path);
    const hdf5::Group root = file.root();
    RunContents c;
    c.schema_version = read_schema_version(path, root);
    c.metadata = read_metadata(root);
    c.status = parse_status(path, root.read_string_attribute("status"));
    const lgp::RegisterLayout& layout = layout_of_mode("read", path, c.metadata);

    const std::int64_t demes = root.read_attribute<std::int64_t>("demes");
    if (demes < 1 || demes > max_demes) {
        unreadable(path, "demes = " + std::to_string(demes) + " is not in 1…65536");
    }
    read_demes(path, root, layout, demes, c);
    c.migrations = read_migrations(path, root, demes);
    c.has_champion = root.has("champion");
    if (c.has_champion) {
        c.champion = read_champion_group(path, root, layout, c.schema_version);
    }
    return c;
}

} // namespace strider::io
