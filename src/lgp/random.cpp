// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// xoshiro256** (Blackman & Vigna) with splitmix64 seeding, and Strider's distributions.

#include "lgp/random.hpp"

#include <cmath>
#include <numbers>

namespace strider::lgp {

namespace {

constexpr std::uint64_t rotl(std::uint64_t x, int k) {
    return (x << k) | (x >> (64 - k));
}

// splitmix64: advances `x` and returns a well-mixed value of it.
constexpr std::uint64_t splitmix64(std::uint64_t& x) {
    std::uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

__extension__ using Uint128 = unsigned __int128;

} // namespace

Rng::Rng(std::uint64_t seed, std::uint64_t stream) {
    // Mix the stream in through its own splitmix draw, so that (seed, stream) and
    // (seed + 1, stream - 1) give unrelated generators.
    std::uint64_t s = stream;
    std::uint64_t x = seed ^ splitmix64(s);
    for (std::uint64_t& word : s_) {
        word = splitmix64(x);
    }
}

Rng::result_type Rng::operator()() {
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
}

std::uint64_t Rng::below(std::uint64_t n) {
    // Lemire's method: the high word of x·n is uniform on [0, n) once the few
    // low words that would bias it are rejected.
    Uint128 m = static_cast<Uint128>((*this)()) * n;
    auto low = static_cast<std::uint64_t>(m);
    if (low < n) {
        const std::uint64_t threshold = (0 - n) % n;
        while (low < threshold) {
            m = static_cast<Uint128>((*this)()) * n;
            low = static_cast<std::uint64_t>(m);
        }
    }
    return static_cast<std::uint64_t>(m >> 64);
}

int Rng::uniform_int(int lo, int hi) {
    const auto span = static_cast<std::uint64_t>(static_cast<std::int64_t>(hi) - lo) + 1;
    return static_cast<int>(lo + static_cast<std::int64_t>(below(span)));
}

double Rng::uniform01() {
    return static_cast<double>((*this)() >> 11) * 0x1.0p-53;
}

bool Rng::bernoulli(double p) {
    return uniform01() < p;
}

double Rng::normal() {
    // u1 in (0, 1], so that the logarithm is finite; both words are drawn first, in
    // this order, whatever their values (no rejection: a fixed number of draws).
    const double u1 = 1.0 - uniform01();
    const double u2 = uniform01();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

} // namespace strider::lgp
