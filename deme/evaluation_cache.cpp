// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// The bounded first-in, first-out cache of episode results.

#include "deme/evaluation_cache.hpp"

#include "hash/fnv1a.hpp"

#include <algorithm>
#include <bit>
#include <cassert>

namespace strider::deme {

namespace {

bool same_reals(const std::vector<double>& a, const std::vector<double>& b) {
    // Bit equality: -0.0 and 0.0 differ, and a NaN equals itself, as the key says.
    return std::ranges::equal(a, b, [](double x, double y) {
        return std::bit_cast<std::uint64_t>(x) == std::bit_cast<std::uint64_t>(y);
    });
}

} // namespace

std::uint64_t EvaluationCache::key(const lgp::Program& effective,
                                   const std::vector<double>& reals) {
    hash::Fnv1a h;
    // The lengths first, so that no program's bytes can run into the reals'.
    h.word(effective.size());
    h.word(reals.size());
    for (const lgp::Instruction& ins : effective) {
        h.byte(ins.src1);
        h.byte(ins.src2);
        h.byte(ins.op);
        h.byte(ins.dst);
    }
    for (double r : reals) {
        h.real(r);
    }
    return h.value();
}

std::optional<control::EpisodeResult>
EvaluationCache::find(const lgp::Program& effective, const std::vector<double>& reals) const {
    const auto bucket = buckets_.find(key(effective, reals));
    if (bucket == buckets_.end()) {
        return std::nullopt;
    }
    // Equal hashes are only candidates: the full genome decides.
    for (const Entry& entry : bucket->second) {
        if (entry.effective == effective && same_reals(entry.reals, reals)) {
            return entry.result;
        }
    }
    return std::nullopt;
}

void EvaluationCache::clear() {
    buckets_.clear();
    order_.clear();
    entries_ = 0;
}

void EvaluationCache::insert(const lgp::Program& effective, const std::vector<double>& reals,
                             const control::EpisodeResult& result) {
    if (capacity_ == 0) {
        return;
    }
    const std::uint64_t k = key(effective, reals);
    std::vector<Entry>& bucket = buckets_[k];
    for (const Entry& entry : bucket) {
        if (entry.effective == effective && same_reals(entry.reals, reals)) {
            return; // already known; episodes are deterministic, so the result is the same
        }
    }
    bucket.push_back({effective, reals, result});
    order_.push_back(k);
    ++entries_;
    while (entries_ > capacity_) {
        // Within a bucket entries are in insertion order, so the oldest of the
        // oldest key's bucket is the oldest entry of all.
        const std::uint64_t oldest = order_.front();
        order_.pop_front();
        const auto it = buckets_.find(oldest);
        assert(it != buckets_.end() && !it->second.empty());
        it->second.erase(it->second.begin());
        if (it->second.empty()) {
            buckets_.erase(it);
        }
        --entries_;
    }
}

} // namespace strider::deme
