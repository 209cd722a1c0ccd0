// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// Boost.Serialization of individuals and deme states, shared by checkpoints (src/io)
// and migrants (migration/): free serialize functions, one class version each.
//
// A class's version is stored in the archive; a reader gets it as `version` and can
// read older layouts. When a struct gains a member: raise its BOOST_CLASS_VERSION and
// read the member only `if (version >= N)`. Boost refuses an archive whose version of
// a class is newer than the reader's (archive_exception unsupported_class_version).
//
// Vectors and strings are not Boost's: a loaded count is never used to allocate. They
// grow element by element (strings chunk by chunk) as the bytes arrive, so a forged
// count fails at the end of the payload (input_stream_error) instead of allocating
// gigabytes first. Only binary archives are used (save_binary, load_binary).
//
// Loading checks only what a value's type cannot hold (a termination code out of
// range); whether the contents make sense is the reader's (deme::individual_problem).

#include "control/episode.hpp"
#include "deme/deme_core.hpp"
#include "deme/individual.hpp"
#include "deme/statistics.hpp"
#include "lgp/instruction.hpp"

#include <boost/serialization/array.hpp>
#include <boost/serialization/level.hpp>
#include <boost/serialization/tracking.hpp>
#include <boost/serialization/version.hpp>

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace strider::serialization {

// A vector as its size (u64), then its elements; loaded one at a time. A loaded size
// above max_size is refused (std::length_error "N <what>, at most M") before any element.
template <class Archive, class T>
void sequence(Archive& ar, std::vector<T>& values,
              std::uint64_t max_size = std::numeric_limits<std::uint64_t>::max(),
              const char* what = "elements") {
    std::uint64_t size = values.size();
    ar& size;
    if constexpr (Archive::is_loading::value) {
        if (size > max_size) {
            throw std::length_error(std::to_string(size) + " " + what + ", at most " +
                                    std::to_string(max_size));
        }
        values.clear();
        for (std::uint64_t i = 0; i < size; ++i) {
            T value{};
            ar& value;
            values.push_back(std::move(value));
        }
    } else {
        for (T& value : values) {
            ar& value;
        }
    }
}

// A string as its size (u64), then its bytes; loaded in chunks.
template <class Archive>
void text(Archive& ar, std::string& value) {
    std::uint64_t size = value.size();
    ar& size;
    if constexpr (Archive::is_loading::value) {
        value.clear();
        std::array<char, 4096> chunk{};
        while (size > 0) {
            const auto n = static_cast<std::size_t>(std::min<std::uint64_t>(size, chunk.size()));
            ar.load_binary(chunk.data(), n);
            value.append(chunk.data(), n);
            size -= n;
        }
    } else if (size > 0) {
        ar.save_binary(value.data(), value.size());
    }
}

// A flag as one byte, 0 or 1: what Boost writes for a bool. Boost would load any byte
// into the bool (undefined behaviour; an assert in debug builds), so the byte is read
// and anything else refused (std::out_of_range).
template <class Archive>
void flag(Archive& ar, bool& value, const char* name) {
    static_assert(sizeof(bool) == 1, "archives written with bools as one byte");
    auto byte = static_cast<std::uint8_t>(value ? 1 : 0);
    ar& byte;
    if constexpr (Archive::is_loading::value) {
        if (byte > 1) {
            throw std::out_of_range(std::string(name) + " is " + std::to_string(byte) +
                                    ", not 0 or 1");
        }
        value = byte == 1;
    }
}

} // namespace strider::serialization

// An instruction is the paper's four bytes and never changes: no class information.
BOOST_CLASS_IMPLEMENTATION(strider::lgp::Instruction, boost::serialization::object_serializable)
BOOST_CLASS_TRACKING(strider::lgp::Instruction, boost::serialization::track_never)

// 1: behaviour. 2: first_step_ahead_s. 3: weight_over_foot_s.
BOOST_CLASS_VERSION(strider::control::EpisodeResult, 3)
// 1: arrived_ancestors.
BOOST_CLASS_VERSION(strider::deme::Individual, 1)
// 1: generations.
BOOST_CLASS_VERSION(strider::deme::Counters, 2)
// 1: the novelty archive.
BOOST_CLASS_VERSION(strider::deme::DemeState, 1)
BOOST_CLASS_VERSION(strider::deme::ArchivedBehaviour, 0)

namespace boost::serialization {

template <class Archive>
void serialize(Archive& ar, strider::lgp::Instruction& ins, const unsigned int /*version*/) {
    ar& ins.src1& ins.src2& ins.op& ins.dst;
}

template <class Archive>
void serialize(Archive& ar, strider::control::EpisodeResult& r, const unsigned int version) {
    ar& r.fitness& r.steps& r.duration_s& r.distance_m& r.mean_speed_mps& r.energy_j;
    // The code, not the enum: its numbers are fixed (sim/termination.hpp), and a loaded
    // one is checked before it becomes an enum value.
    auto termination = static_cast<std::uint8_t>(r.termination);
    ar& termination;
    if constexpr (Archive::is_loading::value) {
        if (termination >= strider::sim::termination_count) {
            throw std::out_of_range("termination code " + std::to_string(termination) +
                                    " is not one of 0…" +
                                    std::to_string(strider::sim::termination_count - 1));
        }
        r.termination = static_cast<strider::sim::Termination>(termination);
    }
    strider::serialization::flag(ar, r.fell, "fell");
    strider::serialization::flag(ar, r.blew_up, "blew_up");
    ar& r.state_hash;
    // Version 0 recorded no behaviour: a result loaded from it has none.
    if (version >= 1) {
        strider::serialization::sequence(ar, r.behaviour, strider::deme::max_behaviour_values,
                                         "behaviour values");
    }
    // Versions 0 and 1 recorded no first step forward: a result loaded from them has none.
    if (version >= 2) {
        bool stepped = r.first_step_ahead_s.has_value();
        strider::serialization::flag(ar, stepped, "stepped ahead");
        double at = r.first_step_ahead_s.value_or(0.0);
        ar& at;
        if constexpr (Archive::is_loading::value) {
            r.first_step_ahead_s = stepped ? std::optional<double>(at) : std::nullopt;
        }
    }
    // Versions 0–2 recorded no weight over a foot: a result loaded from them has 0 s.
    if (version >= 3) {
        ar& r.weight_over_foot_s;
    }
}

template <class Archive>
void serialize(Archive& ar, strider::deme::Individual& in, const unsigned int version) {
    using strider::serialization::sequence;
    ar& in.id& in.parents& in.birth_tournament& in.origin_deme;
    sequence(ar, in.program);
    sequence(ar, in.reals);
    ar& in.result;
    // Version 0 recorded no arrivals: an individual loaded from it keeps an empty set.
    if (version >= 1) {
        sequence(ar, in.arrived_ancestors, strider::deme::max_arrived_ancestors,
                 "arrived ancestors");
    }
}

template <class Archive>
void serialize(Archive& ar, strider::deme::ArchivedBehaviour& b, const unsigned int /*version*/) {
    strider::serialization::sequence(ar, b.values, strider::deme::max_behaviour_values,
                                     "behaviour values");
}

template <class Archive>
void serialize(Archive& ar, strider::deme::Counters& c, const unsigned int version) {
    ar& c.tournaments& c.evaluations& c.simulated& c.cache_hits& c.simulated_steps& c
        .terminations& c.migrants_in& c.migrants_out;
    // Version 0 was written by steady-state demes only: no generation was done.
    if (version >= 1) {
        ar& c.generations;
    }
    // Versions 0 and 1 did not count prefix reuse apart: read with 0 reused.
    if (version >= 2) {
        ar& c.reused_episodes& c.reused_steps;
    }
}

// The generator's state is a std::array (boost/serialization/array.hpp).
template <class Archive>
void serialize(Archive& ar, strider::deme::DemeState& s, const unsigned int version) {
    using strider::serialization::sequence;
    ar& s.deme_id;
    sequence(ar, s.population);
    ar& s.rng& s.counters& s.next_serial& s.champion;
    // Version 0 had no novelty archive: a state loaded from it has an empty one.
    if (version >= 1) {
        std::vector<strider::deme::ArchivedBehaviour>& archived = s.novelty.behaviours;
        sequence(ar, archived, strider::deme::max_archive_size, "archived behaviours");
        ar& s.novelty.added;
    }
}

} // namespace boost::serialization
