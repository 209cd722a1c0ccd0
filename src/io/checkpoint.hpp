// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// Checkpoints: a deme's whole state written atomically with Boost.Serialization,
// behind a header that says which build and which configuration wrote it.

#include "deme/steady_state_deme.hpp"
#include "io/io_error.hpp"

#include <cstdint>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>

namespace strider::io {

inline constexpr std::uint32_t checkpoint_format_version = 1;

// A checkpoint that cannot be used: unreadable, truncated, corrupt, of another
// format version, or (without --force) from another build or configuration.
class CheckpointError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct CheckpointHeader {
    std::uint32_t format_version = checkpoint_format_version;
    std::string strider_version;
    std::string git_hash;
    std::uint64_t config_hash = 0; // of the resolved config text (see config_hash)
    int ranks = 1;
    std::int64_t tournament = 0; // the deme's tournaments done
    double wall_seconds = 0.0;   // of the run so far
};

struct Checkpoint {
    CheckpointHeader header;
    deme::DemeState state;
};

// FNV-1a of a resolved configuration's TOML text.
std::uint64_t config_hash(const std::string& config_toml);

// The folder of run file RUN's checkpoints: RUN.checkpoint.
std::filesystem::path checkpoint_folder(const std::filesystem::path& run_file);

// Deme k's checkpoint after T tournaments: RUN.checkpoint/deme-<k>.t<T>.bin. The
// tournament is in the name so that a newer checkpoint can be written while the run
// file still names the older one as committed (docs/hdf5-layout.md). Throws
// std::invalid_argument for a negative deme or tournament.
std::filesystem::path checkpoint_path(const std::filesystem::path& run_file, int deme,
                                      std::int64_t tournament);

// Removes deme k's checkpoints of tournaments below `tournament`, and the temporary
// files of such checkpoints that killed writers left; files of other demes, newer
// ones and names it does not recognise stay. A file that vanishes meanwhile (another
// process removed it) is no error, nor is one that cannot be removed (it does no
// harm). Throws IoError only when the folder cannot be listed.
void remove_checkpoints_before(const std::filesystem::path& run_file, int deme,
                               std::int64_t tournament);
// The same for many demes in one listing of the folder: each deme d of `newest` loses
// its checkpoints of tournaments below newest[d] (one scan per commit write, not one
// per deme: the folder holds two files per deme).
void remove_checkpoints_before(const std::filesystem::path& run_file,
                               const std::map<int, std::int64_t>& newest);

// Writes atomically: a temporary file beside it, fsync, rename, fsync of the folder
// (made when missing: RUN.checkpoint/; its parent must exist). The payload is framed
// ("STRIDERC", u32 format version, u64 length, u64 FNV-1a checksum, little-endian) so
// that a truncated or corrupt file is recognised before anything is deserialised.
// Throws IoError, also for a state read_checkpoint would refuse (an empty population,
// a number that is not finite, header.tournament ≠ counters.tournaments, an all-zero
// generator state), so that the mistake shows now rather than at resume.
void write_checkpoint(const std::filesystem::path& path, const Checkpoint& checkpoint);

// The bytes write_checkpoint writes: the frame around the archive. Checks nothing
// (write_checkpoint checks first).
std::string checkpoint_bytes(const Checkpoint& checkpoint);

// Reads and checks a checkpoint: the frame (magic, format version, length, checksum),
// then the archive (Boost class versions; no count in it can allocate more than the
// payload holds), then the contents: programs valid for `layout`, finite numbers, a
// non-empty population, the checks of write_checkpoint. Throws CheckpointError
// "cannot read checkpoint FILE: reason", never crashes; checking the build and the
// configuration against the header is the caller's (--force).
Checkpoint read_checkpoint(const std::filesystem::path& path, const lgp::RegisterLayout& layout);

// The same checks on a checkpoint's bytes (read_checkpoint reads the file, then calls
// this); `path` names them in messages.
Checkpoint read_checkpoint_bytes(std::string_view bytes, const std::filesystem::path& path,
                                 const lgp::RegisterLayout& layout);

} // namespace strider::io
