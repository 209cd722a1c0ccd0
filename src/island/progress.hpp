// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// Progress of a run on stderr: one line rewritten in place on a terminal, a line
// every few seconds otherwise (logs of batch jobs).

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

namespace strider::island {

class Progress {
public:
    // `done` at start (a resumed run starts part way), of `total` units: tournaments
    // (evolve) or episodes (survey).
    Progress(std::int64_t done, std::int64_t total, std::string unit = "tournament");

    // Whether it is time to show the state: on a terminal every 0.25 s, else every
    // 10 s, and at the end. Asked first, so that the numbers are computed only then.
    bool due(std::int64_t done) const;
    // `reused_share`: the share of the physics steps that evolution.prefix_reuse spared
    // (shown as "reused 66 %"; nullopt: not shown).
    void show(std::int64_t done, std::int64_t evaluations, double best, double mean,
              std::optional<double> reused_share);
    // Ends the in-place line, if any.
    void finish();

private:
    std::string line(std::int64_t done, std::int64_t evaluations, double best, double mean,
                     std::optional<double> reused_share) const;

    using Clock = std::chrono::steady_clock;
    bool terminal_;
    std::string unit_;
    std::int64_t start_done_;
    std::int64_t total_;
    std::int64_t start_evaluations_ = -1;
    Clock::time_point start_ = Clock::now();
    Clock::time_point last_{};
    bool shown_ = false;
};

} // namespace strider::island
