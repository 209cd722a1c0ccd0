// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// A bounded cache of episode results keyed by effective code: episodes are
// deterministic, and many offspring differ from a parent only in introns.

#include "control/episode.hpp"
#include "lgp/program.hpp"

#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>
#include <unordered_map>
#include <vector>

namespace strider::deme {

class EvaluationCache {
public:
    explicit EvaluationCache(std::size_t capacity) : capacity_(capacity) {}

    // The stored result for exactly this effective program and real chromosome
    // (a hash finds candidates; a full comparison confirms), or nothing.
    std::optional<control::EpisodeResult> find(const lgp::Program& effective,
                                               const std::vector<double>& reals) const;
    // Stores a result; beyond capacity the oldest entry goes (first in, first out).
    // An entry already stored stays as it is, in its place in the order; with
    // capacity 0 nothing is stored.
    void insert(const lgp::Program& effective, const std::vector<double>& reals,
                const control::EpisodeResult& result);

    // Forgets every entry (results under another torso support no longer hold).
    void clear();

    std::size_t size() const { return entries_; }
    std::size_t capacity() const { return capacity_; }

    // FNV-1a over the instructions and the reals' bits.
    static std::uint64_t key(const lgp::Program& effective, const std::vector<double>& reals);

private:
    struct Entry {
        lgp::Program effective;
        std::vector<double> reals;
        control::EpisodeResult result;
    };
    std::size_t capacity_;
    std::size_t entries_ = 0;
    std::unordered_map<std::uint64_t, std::vector<Entry>> buckets_;
    std::deque<std::uint64_t> order_; // keys in insertion order, one per entry
};

} // namespace strider::deme
