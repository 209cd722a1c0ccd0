// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Formatting and pacing of the progress line.

#include "island/progress.hpp"

#include <cstdio>
#include <unistd.h>
#include <utility>

namespace strider::island {

Progress::Progress(std::int64_t done, std::int64_t total, std::string unit)
    : terminal_(::isatty(STDERR_FILENO) == 1), unit_(std::move(unit)), start_done_(done),
      total_(total) {}

std::string Progress::line(std::int64_t done, std::int64_t evaluations, double best, double mean,
                           std::optional<double> reused_share) const {
    const double seconds = std::chrono::duration<double>(Clock::now() - start_).count();
    const double rate =
        seconds > 0 ? static_cast<double>(evaluations - start_evaluations_) / seconds : 0.0;
    const double per_tournament =
        done > start_done_ ? seconds / static_cast<double>(done - start_done_) : 0.0;
    const double left = per_tournament * static_cast<double>(total_ - done);
    char reused[32] = "";
    if (reused_share) {
        std::snprintf(reused, sizeof reused, "  reused %.0f %%", 100.0 * *reused_share);
    }
    char text[256];
    std::snprintf(text, sizeof text,
                  "%s %lld/%lld  %.1f eval/s  best %.1f  mean %.1f%s  %02d:%02d:%02d left",
                  unit_.c_str(), static_cast<long long>(done), static_cast<long long>(total_), rate,
                  best, mean, reused, static_cast<int>(left / 3600),
                  static_cast<int>(left / 60) % 60, static_cast<int>(left) % 60);
    return text;
}

bool Progress::due(std::int64_t done) const {
    const auto every = terminal_ ? std::chrono::milliseconds(250) : std::chrono::seconds(10);
    return !shown_ || Clock::now() - last_ >= every || done >= total_;
}

void Progress::show(std::int64_t done, std::int64_t evaluations, double best, double mean,
                    std::optional<double> reused_share) {
    if (start_evaluations_ < 0) {
        start_evaluations_ = evaluations;
        start_ = Clock::now();
    }
    last_ = Clock::now();
    shown_ = true;
    const std::string text = line(done, evaluations, best, mean, reused_share);
    if (terminal_) {
        std::fprintf(stderr, "\r%s\033[K", text.c_str());
    } else {
        std::fprintf(stderr, "%s\n", text.c_str());
    }
    std::fflush(stderr);
}

void Progress::finish() {
    if (terminal_ && shown_) {
        std::fprintf(stderr, "\n");
    }
}

} // namespace strider::island
