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
#include <cmath>
#include <cstddef>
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
static_assert(sizeof(control::EpisodeResult) == 64 + sizeof(std::vector<double>),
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

// Per destination deme: the arrival_tournament of its last migration (0: none yet).
std::vector<std::int64_t> last_arrivals(const RunContents& c) {
    std::vector<std::int64_t> last(c.stats.size(), 0);
    for (const MigrationRecord& m : c.migrations) {
        auto& l = last[static_cast<std::size_t>(m.destination)];
        l = std::max(l, m.arrival_tournament);
    }
    return last;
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
    const char* program; // canonical program text
};

hdf5::CompoundType champion_type() {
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
        .field<std::uint64_t>("state_hash", offsetof(ChampionRow, state_hash))
        .string_field("program", offsetof(ChampionRow, program));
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

void write_instructions(const hdf5::Group& group, const std::string& name,
                        const std::vector<lgp::Instruction>& instructions) {
    std::vector<std::uint8_t> values;
    values.reserve(instructions.size() * 4);
    for (const lgp::Instruction& ins : instructions) {
        values.insert(values.end(), {ins.src1, ins.src2, ins.op, ins.dst});
    }
    group.write_dataset<std::uint8_t>(name, values, {instructions.size(), 4})
        .write_attribute("columns", std::vector<std::string>{"src1", "src2", "op", "dst"});
}

void write_champions(const hdf5::Group& group, const std::vector<ChampionRecord>& champions,
                     const lgp::RegisterLayout& layout) {
    std::vector<std::string> texts;
    texts.reserve(champions.size());
    std::vector<ChampionRow> rows;
    rows.reserve(champions.size());
    lgp::Program instructions;
    std::vector<double> reals;
    std::vector<std::int64_t> instruction_offsets{0};
    std::vector<std::int64_t> real_offsets{0};
    for (const ChampionRecord& record : champions) {
        const deme::Individual& in = record.individual;
        const control::EpisodeResult& r = in.result;
        texts.push_back(lgp::format_program_text(in.program, layout));
        rows.push_back({record.tournament, r.fitness, in.id, in.parents[0], in.parents[1],
                        in.birth_tournament, in.origin_deme, r.steps, r.duration_s, r.distance_m,
                        r.mean_speed_mps, r.energy_j, static_cast<std::uint8_t>(r.termination),
                        static_cast<std::uint8_t>(r.fell), static_cast<std::uint8_t>(r.blew_up),
                        r.state_hash, texts.back().c_str()});
        instructions.insert(instructions.end(), in.program.begin(), in.program.end());
        reals.insert(reals.end(), in.reals.begin(), in.reals.end());
        instruction_offsets.push_back(static_cast<std::int64_t>(instructions.size()));
        real_offsets.push_back(static_cast<std::int64_t>(reals.size()));
    }
    const hdf5::CompoundType type = champion_type();
    group.write_table("champions", type, rows.data(), rows.size())
        .write_attribute("termination_names", termination_names());
    write_instructions(group, "champion_instructions", instructions);
    group.write_dataset<std::int64_t>("champion_instruction_offsets", instruction_offsets,
                                      {instruction_offsets.size()});
    group.write_dataset<double>("champion_reals", reals, {reals.size()});
    group.write_dataset<std::int64_t>("champion_real_offsets", real_offsets, {real_offsets.size()});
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
    g.write_attribute("program", lgp::format_program_text(in.program, layout));
    write_instructions(g, "instructions", in.program);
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
        migrations.push_back({m.tournament, m.source, m.destination, m.id, m.fitness,
                              m.arrival_tournament, static_cast<std::uint8_t>(m.produced_best)});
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
                                           const lgp::RegisterLayout& layout) {
    std::vector<ChampionRecord> records;
    std::vector<std::string> texts;
    group.read_table<ChampionRow>("champions", champion_type(), [&](const ChampionRow& row) {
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
                                   const lgp::RegisterLayout& layout) {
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

RunFile::RunFile(fs::path path, RunContents contents, deme::SupportSchedule schedule)
    : path_(std::move(path)), contents_(std::move(contents)), schedule_(schedule),
      last_arrival_(last_arrivals(contents_)) {}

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
    layout_of_mode("write", path, metadata);
    remove_stale_temporaries(path);
    RunContents contents;
    contents.metadata = metadata;
    const auto n = static_cast<std::size_t>(demes);
    contents.stats.resize(n);
    contents.champions.resize(n);
    contents.checkpoints.assign(n, -1);
    contents.late_migrants.assign(n, 0);
    contents.rejected_messages.assign(n, 0);
    RunFile file(path, std::move(contents), schedule);
    file.flush();
    return file;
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
    // The next flush writes the file anew, in this Strider's schema (older rows read
    // with the defaults of the columns they lacked).
    contents.schema_version = run_file_schema_version;
    remove_stale_temporaries(path);
    RunFile file(path, std::move(contents), schedule);
    file.flush();
    return file;
}

void RunFile::append_stats(int deme, const deme::StatsRecord& record) {
    if (deme < 0 || static_cast<std::size_t>(deme) >= contents_.stats.size()) {
        throw std::out_of_range("RunFile::append_stats: deme " + std::to_string(deme) +
                                " is not in the run");
    }
    const std::string where = stats_where(deme, record.tournament);
    check_stats("write", path_, where, record);
    auto& stats = contents_.stats[static_cast<std::size_t>(deme)];
    if (!stats.empty() && record.tournament <= stats.back().tournament) {
        throw IoError("cannot write " + path_.string() + ": " + where + " comes after tournament " +
                      std::to_string(stats.back().tournament) +
                      " (a deme's stats tournaments must increase)");
    }
    stats.push_back(record);
}

void RunFile::add_champion(const ChampionRecord& record) {
    if (record.deme < 0 || static_cast<std::size_t>(record.deme) >= contents_.champions.size()) {
        throw std::out_of_range("RunFile::add_champion: deme " + std::to_string(record.deme) +
                                " is not in the run");
    }
    const std::string where = champion_where(record.deme, record.tournament);
    check_individual("write", path_, where, record.individual,
                     layout_of_mode("write", path_, contents_.metadata));
    auto& champions = contents_.champions[static_cast<std::size_t>(record.deme)];
    if (!champions.empty() && record.tournament < champions.back().tournament) {
        throw IoError("cannot write " + path_.string() + ": " + where + " comes after tournament " +
                      std::to_string(champions.back().tournament) +
                      " (a deme's champion tournaments must not decrease)");
    }
    champions.push_back(record);
    if (!contents_.has_champion || better_champion(record, contents_.champion, schedule_)) {
        contents_.champion = record;
        contents_.has_champion = true;
    }
}

void RunFile::append_migration(const MigrationRecord& record) {
    const auto demes = static_cast<int>(contents_.stats.size());
    if (record.source < 0 || record.source >= demes || record.destination < 0 ||
        record.destination >= demes) {
        throw std::out_of_range("RunFile::append_migration: deme " + std::to_string(record.source) +
                                " or " + std::to_string(record.destination) + " is not in the run");
    }
    const std::string where = migration_where(record);
    if (std::string problem = migration_problem(record); !problem.empty()) {
        throw IoError("cannot write " + path_.string() + ": " + where + ": " + problem);
    }
    require_finite("write", path_, where, "fitness", record.fitness);
    std::int64_t& last = last_arrival_[static_cast<std::size_t>(record.destination)];
    if (record.arrival_tournament < last) {
        throw IoError("cannot write " + path_.string() + ": " + out_of_order(record, last));
    }
    contents_.migrations.push_back(record);
    last = record.arrival_tournament;
}

// The deme's index after checking that the run has it; `what` names the call.
std::size_t RunFile::deme_index(int deme, std::string_view what) const {
    if (deme < 0 || static_cast<std::size_t>(deme) >= contents_.stats.size()) {
        throw IoError("cannot write " + path_.string() + ": " + std::string(what) + ": deme " +
                      std::to_string(deme) + " is not in the run (0…" +
                      std::to_string(contents_.stats.size() - 1) + ")");
    }
    return static_cast<std::size_t>(deme);
}

void RunFile::commit_checkpoint(int deme, std::int64_t tournament) {
    const std::size_t k = deme_index(deme, "checkpoint");
    const std::string where = "/demes/" + std::to_string(deme) + ": checkpoint of tournament " +
                              std::to_string(tournament);
    if (tournament < 0) {
        throw IoError("cannot write " + path_.string() + ": " + where +
                      ": the tournament is negative");
    }
    // A resume must never go back behind a checkpoint that was already committed.
    if (tournament < contents_.checkpoints[k]) {
        throw IoError("cannot write " + path_.string() + ": " + where +
                      " is older than the committed one of tournament " +
                      std::to_string(contents_.checkpoints[k]));
    }
    contents_.checkpoints[k] = tournament;
}

void RunFile::set_migrant_totals(int deme, std::int64_t late, std::int64_t rejected) {
    const std::size_t k = deme_index(deme, "migrant totals");
    if (late < 0 || rejected < 0) {
        throw IoError("cannot write " + path_.string() + ": /demes/" + std::to_string(deme) +
                      ": late_migrants = " + std::to_string(late) + ", rejected_messages = " +
                      std::to_string(rejected) + " (totals are not negative)");
    }
    contents_.late_migrants[k] = late;
    contents_.rejected_messages[k] = rejected;
}

void RunFile::mark_produced_best(int destination, std::span<const std::uint64_t> ancestors) {
    deme_index(destination, "produced_best");
    if (std::adjacent_find(ancestors.begin(), ancestors.end(), std::greater_equal<>()) !=
        ancestors.end()) {
        throw std::invalid_argument(
            "RunFile::mark_produced_best: the ancestor ids are not strictly ascending");
    }
    for (MigrationRecord& m : contents_.migrations) {
        if (m.destination == destination) {
            m.produced_best = std::binary_search(ancestors.begin(), ancestors.end(), m.id);
        }
    }
}

void RunFile::flush() {
    const lgp::RegisterLayout& layout = layout_of_mode("write", path_, contents_.metadata);
    // Errors name the run file, not the temporary one.
    replace_file(path_, [&](const fs::path& temporary) {
        const hdf5::File file = hdf5::File::create_in_memory(path_.string());
        write_contents(file, contents_, layout);
        write_bytes(temporary, file.image(), path_);
    });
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
        c.champions[i] = read_champions(path, group, k, layout);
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
        c.champion = read_champion_group(path, root, layout);
    }
    return c;
}

} // namespace strider::io
