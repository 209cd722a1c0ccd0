// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Checkpoints: a Boost binary archive in a frame (magic, version, length, FNV-1a
// checksum) that is checked before anything is deserialised, written atomically.

#include "io/checkpoint.hpp"

#include "deme/individual.hpp"
#include "hash/fnv1a.hpp"
#include "io/atomic_file.hpp"
#include "io/checkpoint_serialization.hpp"
#include "serialization/archive_bytes.hpp"

#include <boost/archive/archive_exception.hpp>
#include <boost/archive/basic_archive.hpp>
#include <boost/archive/binary_iarchive.hpp>
#include <boost/archive/binary_oarchive.hpp>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <new>
#include <optional>
#include <sstream>
#include <string_view>
#include <utility>
#include <vector>

namespace strider::io {
namespace {

namespace fs = std::filesystem;

// The frame: "STRIDERC", format version (u32), payload length (u64), FNV-1a of the
// payload (u64), all little-endian, then the payload.
constexpr std::string_view magic = "STRIDERC";
constexpr std::size_t frame_bytes = 8 + 4 + 8 + 8;

[[noreturn]] void refuse(const fs::path& path, const std::string& reason) {
    throw CheckpointError("cannot read checkpoint " + path.string() + ": " + reason);
}

[[noreturn]] void cannot_write(const fs::path& path, const std::string& reason) {
    throw IoError("cannot write checkpoint " + path.string() + ": " + reason);
}

// The whole file; a missing or unreadable one is a CheckpointError with the system's reason.
std::string read_bytes(const fs::path& path) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) {
        refuse(path, std::strerror(errno));
    }
    struct stat info {};
    if (::fstat(fd, &info) != 0 || !S_ISREG(info.st_mode)) {
        const int error = errno;
        ::close(fd);
        refuse(path, S_ISDIR(info.st_mode) ? "is a folder" : std::strerror(error));
    }
    std::string bytes;
    std::array<char, 65536> buffer{};
    for (;;) {
        const ssize_t got = ::read(fd, buffer.data(), buffer.size());
        if (got < 0 && errno == EINTR) {
            continue;
        }
        if (got < 0) {
            const int error = errno;
            ::close(fd);
            refuse(path, std::strerror(error));
        }
        if (got == 0) {
            break;
        }
        bytes.append(buffer.data(), static_cast<std::size_t>(got));
    }
    ::close(fd);
    return bytes;
}

void write_bytes(const fs::path& temporary, const fs::path& shown, std::string_view bytes) {
    const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) {
        cannot_write(shown, std::strerror(errno));
    }
    while (!bytes.empty()) {
        const ssize_t put = ::write(fd, bytes.data(), bytes.size());
        if (put < 0 && errno == EINTR) {
            continue;
        }
        if (put <= 0) {
            const int error = errno;
            ::close(fd);
            cannot_write(shown, std::strerror(error));
        }
        bytes.remove_prefix(static_cast<std::size_t>(put));
    }
    if (::close(fd) != 0) {
        cannot_write(shown, std::strerror(errno));
    }
}

// What is wrong with an individual, or "" when nothing is (deme/individual.hpp).
// Without a layout (writing) the program is not checked.
std::string individual_problem(const deme::Individual& in, const lgp::RegisterLayout* layout) {
    return layout != nullptr ? deme::individual_problem(in, *layout) : deme::numbers_problem(in);
}

// What is wrong with a checkpoint's contents, or "" when nothing is.
std::string state_problem(const Checkpoint& c, const lgp::RegisterLayout* layout) {
    const deme::DemeState& s = c.state;
    if (s.population.empty()) {
        return "the population is empty";
    }
    for (std::size_t i = 0; i < s.population.size(); ++i) {
        if (std::string p = individual_problem(s.population[i], layout); !p.empty()) {
            return "population[" + std::to_string(i) + "] (id " +
                   std::to_string(s.population[i].id) + "): " + p;
        }
    }
    if (std::string p = individual_problem(s.champion, layout); !p.empty()) {
        return "champion (id " + std::to_string(s.champion.id) + "): " + p;
    }
    for (std::size_t i = 0; i < s.novelty.behaviours.size(); ++i) {
        const std::vector<double>& values = s.novelty.behaviours[i].values;
        if (!std::ranges::all_of(values, [](double v) { return std::isfinite(v); })) {
            return "novelty archive[" + std::to_string(i) + "]: a value is not finite";
        }
    }
    // xoshiro256** never leaves the all-zero state: it cannot be a generator's.
    if (std::all_of(s.rng.begin(), s.rng.end(), [](std::uint64_t w) { return w == 0; })) {
        return "the generator state is all zero";
    }
    const deme::Counters& n = s.counters;
    const std::int64_t counts[] = {
        n.tournaments,     n.generations,     n.evaluations,  n.simulated,   n.cache_hits,
        n.simulated_steps, n.reused_episodes, n.reused_steps, n.migrants_in, n.migrants_out};
    if (std::any_of(std::begin(counts), std::end(counts), [](std::int64_t v) { return v < 0; }) ||
        std::any_of(n.terminations.begin(), n.terminations.end(),
                    [](std::int64_t v) { return v < 0; })) {
        return "a counter is negative";
    }
    if (c.header.tournament != n.tournaments) {
        return "the header says tournament " + std::to_string(c.header.tournament) +
               ", the deme's counters " + std::to_string(n.tournaments);
    }
    if (!std::isfinite(c.header.wall_seconds) || c.header.wall_seconds < 0) {
        return "wall_seconds is not a finite time";
    }
    return {};
}

// A checkpoint's file name: "deme-<k>.t<T>.bin".
std::string checkpoint_name(int deme, std::int64_t tournament) {
    return "deme-" + std::to_string(deme) + ".t" + std::to_string(tournament) + ".bin";
}

struct CheckpointName {
    int deme;
    std::int64_t tournament;
};

// A decimal number without sign or leading zero, at most `digits` long; nullopt else.
std::optional<std::int64_t> parse_number(std::string_view text, std::size_t digits) {
    if (text.empty() || text.size() > digits || (text.size() > 1 && text[0] == '0') ||
        text.find_first_not_of("0123456789") != std::string_view::npos) {
        return std::nullopt;
    }
    std::int64_t value = 0;
    for (const char c : text) {
        value = 10 * value + (c - '0');
    }
    return value;
}

// The deme and tournament of a checkpoint's name, or of the name of a temporary file
// replace_file writes it to (".deme-<k>.t<T>.bin.tmp-PID-N"); nullopt for any other name.
std::optional<CheckpointName> parse_checkpoint_name(const fs::path& filename) {
    std::string_view name = filename.native();
    if (name.starts_with('.')) {
        // A temporary: "." + the checkpoint's name + ".tmp-" + PID-N (temporary_beside).
        const auto tmp = name.find(".tmp-");
        if (tmp == std::string_view::npos) {
            return std::nullopt;
        }
        const std::string_view suffix = name.substr(tmp + 5);
        const auto dash = suffix.find('-');
        if (dash == std::string_view::npos || !parse_number(suffix.substr(0, dash), 10) ||
            !parse_number(suffix.substr(dash + 1), 10)) {
            return std::nullopt;
        }
        name = name.substr(1, tmp - 1);
    }
    if (!name.starts_with("deme-") || !name.ends_with(".bin")) {
        return std::nullopt;
    }
    name = name.substr(5, name.size() - 5 - 4); // "<k>.t<T>"
    const auto dot = name.find(".t");
    if (dot == std::string_view::npos) {
        return std::nullopt;
    }
    const std::optional<std::int64_t> deme = parse_number(name.substr(0, dot), 9);
    const std::optional<std::int64_t> tournament = parse_number(name.substr(dot + 2), 18);
    if (!deme || !tournament) {
        return std::nullopt;
    }
    return CheckpointName{static_cast<int>(*deme), *tournament};
}

} // namespace

std::uint64_t config_hash(const std::string& config_toml) {
    return hash::fnv1a(config_toml);
}

fs::path checkpoint_folder(const fs::path& run_file) {
    return run_file.string() + ".checkpoint";
}

fs::path checkpoint_path(const fs::path& run_file, int deme, std::int64_t tournament) {
    if (deme < 0 || tournament < 0) {
        throw std::invalid_argument("checkpoint_path: deme " + std::to_string(deme) +
                                    ", tournament " + std::to_string(tournament) +
                                    " (neither may be negative)");
    }
    return checkpoint_folder(run_file) / checkpoint_name(deme, tournament);
}

void remove_checkpoints_before(const fs::path& run_file, int deme, std::int64_t tournament) {
    remove_checkpoints_before(run_file, std::map<int, std::int64_t>{{deme, tournament}});
}

void remove_checkpoints_before(const fs::path& run_file,
                               const std::map<int, std::int64_t>& newest) {
    const fs::path folder = checkpoint_folder(run_file);
    // The names first, then the removals: the listing is not disturbed by them.
    std::vector<fs::path> old;
    std::error_code ec;
    fs::directory_iterator it(folder, ec);
    for (const fs::directory_iterator end; !ec && it != end; it.increment(ec)) {
        const std::optional<CheckpointName> name = parse_checkpoint_name(it->path().filename());
        if (!name) {
            continue;
        }
        const auto kept = newest.find(name->deme);
        if (kept != newest.end() && name->tournament < kept->second) {
            old.push_back(it->path());
        }
    }
    if (ec) {
        throw IoError("cannot remove old checkpoints in " + folder.string() + ": " + ec.message());
    }
    for (const fs::path& path : old) {
        // Gone already (another process removed it) or not removable: either way harmless.
        std::error_code ignored;
        fs::remove(path, ignored);
    }
}

std::string checkpoint_bytes(const Checkpoint& checkpoint) {
    std::ostringstream stream(std::ios::binary);
    {
        boost::archive::binary_oarchive archive(stream);
        archive << checkpoint;
    }
    const std::string payload = std::move(stream).str();

    std::string bytes(magic);
    serialization::put_le(bytes, checkpoint_format_version, 4);
    serialization::put_le(bytes, payload.size(), 8);
    serialization::put_le(bytes, hash::fnv1a(payload), 8);
    bytes += payload;
    return bytes;
}

void write_checkpoint(const fs::path& path, const Checkpoint& checkpoint) {
    // Refused now rather than at resume, hours later.
    if (std::string problem = state_problem(checkpoint, nullptr); !problem.empty()) {
        cannot_write(path, problem);
    }
    const std::string bytes = checkpoint_bytes(checkpoint);

    // The folder RUN.checkpoint/ is made on the first checkpoint (its parent must exist).
    const fs::path folder = path.has_parent_path() ? path.parent_path() : fs::path(".");
    std::error_code ec;
    if (!fs::is_directory(folder, ec)) {
        fs::create_directory(folder, ec);
        if (ec) {
            cannot_write(path, "cannot make folder " + folder.string() + ": " + ec.message());
        }
    }
    check_writable(path);
    replace_file(path, [&](const fs::path& temporary) { write_bytes(temporary, path, bytes); });
}

Checkpoint read_checkpoint(const fs::path& path, const lgp::RegisterLayout& layout) {
    return read_checkpoint_bytes(read_bytes(path), path, layout);
}

Checkpoint read_checkpoint_bytes(std::string_view bytes, const fs::path& path,
                                 const lgp::RegisterLayout& layout) {
    // The frame, before anything is deserialised.
    const std::size_t known = std::min(bytes.size(), magic.size());
    if (bytes.substr(0, known) != magic.substr(0, known)) {
        refuse(path, "not a Strider checkpoint (no STRIDERC magic)");
    }
    if (bytes.size() < frame_bytes) {
        refuse(path, "truncated: " + std::to_string(bytes.size()) + " bytes, the frame alone is " +
                         std::to_string(frame_bytes));
    }
    const auto version = static_cast<std::uint32_t>(serialization::get_le(bytes.data() + 8, 4));
    if (version != checkpoint_format_version) {
        refuse(path, "format version " + std::to_string(version) + ", this Strider reads " +
                         std::to_string(checkpoint_format_version));
    }
    const std::uint64_t length = serialization::get_le(bytes.data() + 12, 8);
    const std::uint64_t checksum = serialization::get_le(bytes.data() + 20, 8);
    const std::size_t have = bytes.size() - frame_bytes;
    if (length != have) {
        refuse(path, (length > have ? "truncated: " : "trailing bytes: ") + std::to_string(have) +
                         " payload bytes, the frame says " + std::to_string(length));
    }
    const std::string_view payload = bytes.substr(frame_bytes);
    if (hash::fnv1a(payload) != checksum) {
        refuse(path, "corrupt: the payload's checksum does not match");
    }

    // The payload is what this build wrote (or an equal-checksum forgery): any failure
    // to read it is still an error to report, never a crash.
    if (!payload.starts_with(serialization::archive_signature())) {
        refuse(path, "the payload is not a Boost binary archive");
    }
    Checkpoint checkpoint;
    try {
        std::istringstream stream(std::string(payload), std::ios::binary);
        boost::archive::binary_iarchive archive(stream);
        archive >> checkpoint;
        if (stream.peek() != std::char_traits<char>::eof()) {
            refuse(path, "the payload has bytes after the archive");
        }
    } catch (const CheckpointError&) {
        throw;
    } catch (const boost::archive::archive_exception& e) {
        refuse(path, std::string("cannot deserialise the payload: ") + e.what());
    } catch (const std::bad_alloc&) {
        refuse(path, "cannot deserialise the payload: a size in it is too large");
    } catch (const std::length_error&) {
        refuse(path, "cannot deserialise the payload: a size in it is too large");
    } catch (const std::exception& e) {
        refuse(path, std::string("cannot deserialise the payload: ") + e.what());
    }

    if (checkpoint.header.format_version != checkpoint_format_version) {
        refuse(path, "the header's format version " +
                         std::to_string(checkpoint.header.format_version) +
                         " differs from the frame's");
    }
    if (std::string problem = state_problem(checkpoint, &layout); !problem.empty()) {
        refuse(path, problem);
    }
    return checkpoint;
}

} // namespace strider::io
