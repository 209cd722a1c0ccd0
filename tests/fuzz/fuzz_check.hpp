// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// What every fuzz target uses: FUZZ_CHECK, and a reader of the fuzz bytes.

#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

// An invariant of the code under test: when it fails, say which and where, then abort
// so that libFuzzer keeps the input. Active whatever NDEBUG says.
#define FUZZ_CHECK(cond)                                                                           \
    do {                                                                                           \
        if (!(cond)) {                                                                             \
            std::fprintf(stderr, "%s:%d: FUZZ_CHECK failed: %s\n", __FILE__, __LINE__, #cond);     \
            std::abort();                                                                          \
        }                                                                                          \
    } while (false)

namespace strider::fuzz {

// An exception that the code under test must not throw, or a failure it must not
// have: print it and abort.
[[noreturn]] inline void fail(const char* where, const char* what) {
    std::fprintf(stderr, "FUZZ failure in %s: %s\n", where, what);
    std::abort();
}

// Reads the fuzz bytes front to back; past the end every read gives zeros.
class Bytes {
public:
    Bytes(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

    std::size_t left() const { return size_ - pos_; }

    std::uint8_t byte() { return pos_ < size_ ? data_[pos_++] : 0; }

    // A number in 0…n-1 (n > 0).
    unsigned below(unsigned n) { return byte() % n; }

    std::uint64_t u64() {
        std::uint64_t value = 0;
        for (int i = 0; i < 8; ++i) {
            value |= std::uint64_t{byte()} << (8 * i);
        }
        return value;
    }

    // Any double, NaN and infinities included.
    double any_double() { return std::bit_cast<double>(u64()); }

    // A finite double: any_double()'s bits with an exponent that is not all ones.
    double finite_double() {
        std::uint64_t bits = u64();
        if (((bits >> 52) & 0x7ff) == 0x7ff) {
            bits &= ~(std::uint64_t{1} << 62);
        }
        return std::bit_cast<double>(bits);
    }

private:
    const std::uint8_t* data_;
    std::size_t size_;
    std::size_t pos_ = 0;
};

inline bool same_bits(double a, double b) {
    return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

} // namespace strider::fuzz
