// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// What the checkpoint and migrant targets share: exact comparisons of individuals
// (doubles bit for bit) and a valid frame around fuzzed payload bytes.

#include "control/episode.hpp"
#include "deme/individual.hpp"
#include "fuzz_check.hpp"
#include "hash/fnv1a.hpp"
#include "serialization/archive_bytes.hpp"

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace strider::fuzz {

// Every field of two episode results equal, doubles bit for bit.
inline void check_same(const control::EpisodeResult& a, const control::EpisodeResult& b) {
    FUZZ_CHECK(same_bits(a.fitness, b.fitness));
    FUZZ_CHECK(a.steps == b.steps);
    FUZZ_CHECK(same_bits(a.duration_s, b.duration_s));
    FUZZ_CHECK(same_bits(a.distance_m, b.distance_m));
    FUZZ_CHECK(same_bits(a.mean_speed_mps, b.mean_speed_mps));
    FUZZ_CHECK(same_bits(a.energy_j, b.energy_j));
    FUZZ_CHECK(a.termination == b.termination);
    FUZZ_CHECK(a.fell == b.fell);
    FUZZ_CHECK(a.blew_up == b.blew_up);
    FUZZ_CHECK(a.state_hash == b.state_hash);
    FUZZ_CHECK(a.first_step_ahead_s.has_value() == b.first_step_ahead_s.has_value());
    FUZZ_CHECK(!a.first_step_ahead_s || same_bits(*a.first_step_ahead_s, *b.first_step_ahead_s));
    FUZZ_CHECK(same_bits(a.weight_over_foot_s, b.weight_over_foot_s));
}

// Every field of two individuals equal, doubles bit for bit.
inline void check_same(const deme::Individual& a, const deme::Individual& b) {
    FUZZ_CHECK(a.id == b.id);
    FUZZ_CHECK(a.parents == b.parents);
    FUZZ_CHECK(a.birth_tournament == b.birth_tournament);
    FUZZ_CHECK(a.origin_deme == b.origin_deme);
    FUZZ_CHECK(a.program == b.program);
    FUZZ_CHECK(a.reals.size() == b.reals.size());
    for (std::size_t i = 0; i < a.reals.size(); ++i) {
        FUZZ_CHECK(same_bits(a.reals[i], b.reals[i]));
    }
    check_same(a.result, b.result);
    FUZZ_CHECK(a.arrived_ancestors == b.arrived_ancestors);
}

// `bytes` with its first `frame_bytes` bytes rewritten as a valid frame for the rest
// (magic, u32 version, u64 payload length, u64 FNV-1a, little-endian), so that a
// mutated payload reaches the archive reader instead of stopping at the checksum.
// Input shorter than a frame comes back unchanged.
inline std::string with_valid_frame(std::string_view bytes, std::string_view magic,
                                    std::uint32_t version, std::size_t frame_bytes) {
    if (bytes.size() < frame_bytes) {
        return std::string(bytes);
    }
    const std::string_view payload = bytes.substr(frame_bytes);
    std::string framed(magic);
    serialization::put_le(framed, version, 4);
    serialization::put_le(framed, payload.size(), 8);
    serialization::put_le(framed, hash::fnv1a(payload), 8);
    framed += payload;
    return framed;
}

} // namespace strider::fuzz
