// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// A first-order moving-average filter over the last `window` steps, for several channels.

#include <algorithm>
#include <cstddef>
#include <span>
#include <vector>

namespace strider::sim {

class MovingAverage {
public:
    MovingAverage(std::size_t channels, int window)
        : channels_(channels), window_(static_cast<std::size_t>(std::max(window, 1))),
          ring_(channels_ * window_, 0.0), mean_(channels_, 0.0) {}

    std::size_t channels() const { return channels_; }

    // One step's reading of every channel; the oldest is forgotten once the window is full.
    void push(std::span<const double> sample) {
        std::copy_n(sample.begin(), channels_,
                    ring_.begin() + static_cast<long>(next_ * channels_));
        next_ = (next_ + 1) % window_;
        filled_ = std::min(filled_ + 1, window_);
    }

    // The mean over the readings held (fewer than `window` right after the start).
    // Summed afresh from the ring, in a fixed order, so no rounding error builds up.
    std::span<const double> mean() {
        std::fill(mean_.begin(), mean_.end(), 0.0);
        for (std::size_t k = 0; k < filled_; ++k) {
            const double* row = ring_.data() + k * channels_;
            for (std::size_t c = 0; c < channels_; ++c) {
                mean_[c] += row[c];
            }
        }
        if (filled_ > 0) {
            for (double& m : mean_) {
                m /= static_cast<double>(filled_);
            }
        }
        return mean_;
    }

private:
    std::size_t channels_;
    std::size_t window_;
    std::vector<double> ring_; // window_ rows of channels_ readings
    std::vector<double> mean_;
    std::size_t next_ = 0;
    std::size_t filled_ = 0;
};

} // namespace strider::sim
