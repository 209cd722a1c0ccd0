// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// FNV-1a, 64 bits: the hash of frame checksums, cache keys and state hashes.

#include <bit>
#include <cstdint>
#include <string_view>

namespace strider::hash {

// A running FNV-1a hash, fed byte by byte. Words go in least significant byte first, so
// a value's hash is the same on every machine and equals that of its little-endian bytes.
class Fnv1a {
public:
    static constexpr std::uint64_t offset_basis = 0xcbf29ce484222325ULL;
    static constexpr std::uint64_t prime = 0x100000001b3ULL;

    constexpr void byte(std::uint8_t b) {
        value_ ^= b;
        value_ *= prime;
    }
    constexpr void bytes(std::string_view text) {
        for (const char c : text) {
            byte(static_cast<std::uint8_t>(c));
        }
    }
    // The 8 bytes of `w`, least significant first.
    constexpr void word(std::uint64_t w) {
        for (int b = 0; b < 8; ++b) {
            byte(static_cast<std::uint8_t>(w >> (8 * b)));
        }
    }
    // The bits of `x` as a word: -0.0 and 0.0 differ, and a NaN hashes as its bits.
    constexpr void real(double x) { word(std::bit_cast<std::uint64_t>(x)); }

    constexpr std::uint64_t value() const { return value_; }

private:
    std::uint64_t value_ = offset_basis;
};

// The hash of `text`'s bytes.
constexpr std::uint64_t fnv1a(std::string_view text) {
    Fnv1a h;
    h.bytes(text);
    return h.value();
}

} // namespace strider::hash
