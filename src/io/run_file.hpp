// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// The HDF5 run file of an evolution (docs/hdf5-layout.md): metadata, per-deme
// statistics and champions, migrations, the overall champion, and the committed
// checkpoint of each deme.
//
// Crash safety by construction, at a cost per flush that does not grow with the run:
// the file has a spare copy beside it (".NAME.spare"), one flush behind. A flush opens
// the spare, appends the rows it lacks (those of the last two flushes) and rewrites the
// attributes that changed, closes and fsyncs it, and swaps the two names in one step
// (renameat2's RENAME_EXCHANGE). A kill -9 at any moment leaves a complete file under the
// name, the previous one or the new one: HDF5 never writes to the file under the name, so
// it always opens, and no SWMR is needed. Only the rows the spare still lacks are kept in
// memory. Where the file system cannot swap names, the spare is renamed over the file and
// made again from a copy at the next flush (a cost that grows with the file, as a whole
// rewrite did). Before HDF5 writes, the space it may need is reserved, so that a full disk
// fails the flush before HDF5 touches the spare (HDF5 1.10 crashes at exit after a failed
// write to an open file).
//
// The swap is also the commit of checkpoints: the file names each deme's committed
// checkpoint (commit_checkpoint), and a resume uses exactly those, dropping the
// records made after them.

#include "deme/individual.hpp"
#include "deme/statistics.hpp"
#include "deme/support_schedule.hpp"

#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace strider::io {

inline constexpr int run_file_schema_version = 5;

struct RunMetadata {
    std::string strider_version;
    std::string git_hash;
    std::string created; // ISO 8601, UTC
    std::string command_line;
    std::string config_toml;  // the resolved configuration (format_config)
    std::string mode = "ode"; // "ode" or "evodyn"
    // The programs' register layout: the mode's ("ode", "evodyn"), or an ode layout with
    // sensor extensions ("ode+tilt+clock", lgp::ode_layout_with). Empty: the mode's.
    std::string layout;
    std::uint64_t seed = 0;
    int ranks = 1;
    std::vector<std::string> hosts; // one per rank
    std::string ode_version;
    std::string hdf5_version;
    std::string mpi_version; // empty without MPI

    friend bool operator==(const RunMetadata&, const RunMetadata&) = default;
};

// The run's register layout: RunMetadata::layout, or the mode's when it is empty.
inline const std::string& layout_name(const RunMetadata& m) {
    return m.layout.empty() ? m.mode : m.layout;
}

struct ChampionRecord {
    int deme = 0;
    std::int64_t tournament = 0; // when it became the deme's best
    deme::Individual individual;
};

// A migrant's arrival, reported by its destination deme.
struct MigrationRecord {
    std::int64_t tournament = 0; // the source deme's tournaments done when it left
    int source = 0;
    int destination = 0;
    std::uint64_t id = 0;
    double fitness = 0.0;
    std::int64_t arrival_tournament = 0; // the destination's tournaments done when it arrived
    bool produced_best = false; // the destination's best, as last reported, descends from it

    friend bool operator==(const MigrationRecord&, const MigrationRecord&) = default;
};

enum class RunStatus { running, interrupted, complete };
// "running", "interrupted", "complete": the root attribute `status`.
std::string_view run_status_name(RunStatus status);

// The overall champion's order: higher fitness first; on equal fitness the earlier
// (tournament, then deme) first, so that the choice does not depend on arrival order.
// With the support annealed (`schedule` active) a champion of a later support stage
// comes first whatever its fitness: fitness under more support does not compare.
bool better_champion(const ChampionRecord& a, const ChampionRecord& b,
                     const deme::SupportSchedule& schedule = {});

struct RunContents {
    int schema_version = run_file_schema_version;
    RunMetadata metadata;
    RunStatus status = RunStatus::running;
    std::vector<std::vector<deme::StatsRecord>> stats;  // per deme, in order
    std::vector<std::vector<ChampionRecord>> champions; // per deme, each improvement
    std::vector<MigrationRecord> migrations;            // per destination, in arrival order
    // Per deme: the tournament of its committed checkpoint, the one a resume starts
    // from (-1: none yet).
    std::vector<std::int64_t> checkpoints;
    // Per deme: migrants that arrived after it had finished (discarded), and malformed
    // migrant messages it refused.
    std::vector<std::int64_t> late_migrants;
    std::vector<std::int64_t> rejected_messages;
    bool has_champion = false;
    ChampionRecord champion; // the overall best
};

class RunFile {
public:
    // A new run with `demes` demes (≥ 1), written at once (status "running"), so that
    // a run that dies early still leaves its metadata. Refuses an existing `path`
    // (IoError "cannot create run file FILE: it exists (pass --overwrite or --resume)")
    // unless `overwrite`, a path that cannot be written, and a mode that is not a
    // layout (ode, evodyn). Removes temporaries beside `path` left by killed writers.
    // `schedule` is the run's annealed support, for the champions' order (better_champion).
    static RunFile create(const std::filesystem::path& path, const RunMetadata& metadata, int demes,
                          bool overwrite, const deme::SupportSchedule& schedule = {});
    // Continues an existing run file from the checkpoints it names: reads it
    // (read_run_file) and drops each deme's stats and champions from after its
    // committed checkpoint's tournament, and each migration that arrived after its
    // destination's (they will be made again); produced_best flags become false (the
    // demes report their ancestry again) and the overall champion is recomputed from
    // the champions kept. The status becomes "running" and the file is written anew at
    // once (the one write whose cost grows with the run). Throws IoError, also "cannot
    // resume FILE: deme K has no checkpoint yet (start again with --overwrite)" when a
    // deme has none.
    static RunFile resume(const std::filesystem::path& path,
                          const deme::SupportSchedule& schedule = {});

    RunFile(RunFile&&) noexcept;
    RunFile& operator=(RunFile&&) noexcept;
    ~RunFile();

    // Each append checks the record and throws IoError, storing nothing, for a number
    // that is not finite (NaN, ±Inf), an invalid program for the run's layout, or
    // records out of order (a deme's stats tournaments must increase, its champions'
    // must not decrease); std::out_of_range for a deme out of range.
    void append_stats(int deme, const deme::StatsRecord& record);
    // A deme's new best; also becomes the overall champion when better than it
    // (better_champion).
    void add_champion(const ChampionRecord& record);
    // A migrant's arrival. Also refused (IoError): a source equal to the destination, a
    // negative tournament, and an arrival_tournament below the last one appended for the
    // same destination.
    void append_migration(const MigrationRecord& record);

    // Deme `deme`'s checkpoint of tournament `tournament` becomes the one to resume
    // from once the next flush has put the file into place; until then the file
    // names the previous one. Call it after that checkpoint file is completely written
    // and after every record of the deme up to `tournament` has been appended. Throws
    // IoError for a deme out of range, a negative tournament, or one below the deme's
    // committed checkpoint.
    void commit_checkpoint(int deme, std::int64_t tournament);
    // The deme's totals of late migrants and rejected messages (non-negative), replacing
    // the earlier ones. Throws IoError for a deme out of range or a negative total.
    void set_migrant_totals(int deme, std::int64_t late, std::int64_t rejected);
    // Marks which migrants the destination deme's best descends from: every migration
    // to `destination` gets produced_best = (its id is in `ancestors`, the best's
    // ancestor ids in strictly ascending order). Throws IoError for a destination out
    // of range, std::invalid_argument when `ancestors` is not strictly ascending.
    void mark_produced_best(int destination, std::span<const std::uint64_t> ancestors);

    void set_status(RunStatus status);

    // Brings the file up to date (the spare updated, then swapped in; see above).
    // Throws IoError; the records stay in memory, so a later flush may succeed.
    void flush();

    int demes() const;
    // Per deme: the tournament of its committed checkpoint (-1: none yet).
    const std::vector<std::int64_t>& checkpoints() const;
    bool has_champion() const;
    const ChampionRecord& champion() const; // the overall best (has_champion)
    // The rows (stats, champions, migrations) held in memory: those the spare copy
    // lacks, at most about two flushes' worth whatever the length of the run.
    std::size_t rows_in_memory() const;
    const std::filesystem::path& path() const;
    // The spare copy beside `path`: ".NAME.spare".
    static std::filesystem::path spare_of(const std::filesystem::path& path);

    struct State; // the writer's (run_file.cpp)

private:
    explicit RunFile(std::unique_ptr<State> state);
    std::unique_ptr<State> state_;
};

// Makes flushes act as on a file system without RENAME_EXCHANGE (`available` false:
// the spare is renamed over the file and copied again), to test that way here, where
// every file system has it.
void set_name_swap_for_tests(bool available);

// Reads a run file (for resume, replay --from, report). Throws IoError (one line
// naming the file) for a missing file, a file that is not HDF5, one without
// format = "strider-run", one of a newer schema version, and contents that break
// the schema (a missing field or attribute, a non-finite number, an invalid program,
// a flag other than 0 or 1, migrations out of order).
RunContents read_run_file(const std::filesystem::path& path);

} // namespace strider::io
