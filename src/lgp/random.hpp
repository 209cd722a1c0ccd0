// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// The one random generator of Strider: xoshiro256** seeded through splitmix64,
// with distributions defined here so that a seed gives the same draws on every
// compiler and standard library (std:: distributions are implementation-defined).

#include <array>
#include <cstdint>

namespace strider::lgp {

class Rng {
public:
    using result_type = std::uint64_t;
    using State = std::array<std::uint64_t, 4>;

    // `stream` separates generators that share a seed (e.g. one per deme).
    explicit Rng(std::uint64_t seed, std::uint64_t stream = 0);

    static constexpr result_type min() { return 0; }
    static constexpr result_type max() { return ~result_type{0}; }
    result_type operator()();

    // Uniform integer in [0, n); n > 0. Unbiased (Lemire's multiply-and-reject).
    std::uint64_t below(std::uint64_t n);
    // Uniform integer in [lo, hi], lo ≤ hi.
    int uniform_int(int lo, int hi);
    // Uniform double in [0, 1) with 53 random bits.
    double uniform01();
    // True with probability p (p ≤ 0 never, p ≥ 1 always).
    bool bernoulli(double p);
    // Standard normal (mean 0, variance 1) by Box–Muller: always exactly two words of
    // the stream, u1 = 1 − uniform01() then u2 = uniform01(), and the value
    // √(−2 ln u1) · cos(2π u2); the sine partner is not kept, so the four words stay
    // the whole state. The stream is the same everywhere; the value goes through
    // std::log and std::cos, whose last bit may differ between C libraries.
    double normal();

    // The whole state, for checkpoints; set_state(state()) continues the same stream.
    const State& state() const { return s_; }
    void set_state(const State& s) { s_ = s; }

    friend bool operator==(const Rng&, const Rng&) = default;

private:
    State s_{};
};

} // namespace strider::lgp
