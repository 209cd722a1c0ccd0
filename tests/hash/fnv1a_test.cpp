// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// FNV-1a: the published 64-bit test vectors, and words and reals as their little-endian bytes.

#include "hash/fnv1a.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <string>

namespace strider::hash {
namespace {

TEST(Fnv1a, GivesThePublishedValuesOf64BitFnv1a) {
    EXPECT_EQ(fnv1a(""), 0xcbf29ce484222325ULL);
    EXPECT_EQ(fnv1a("a"), 0xaf63dc4c8601ec8cULL);
    EXPECT_EQ(fnv1a("foobar"), 0x85944171f73967e8ULL);
}

TEST(Fnv1a, AWordIsHashedAsItsLittleEndianBytes) {
    Fnv1a h;
    h.word(0x0807060504030201ULL);
    EXPECT_EQ(h.value(), fnv1a(std::string("\x01\x02\x03\x04\x05\x06\x07\x08", 8)));
}

TEST(Fnv1a, ARealIsHashedAsItsBitsSoThatTheSignOfZeroCounts) {
    Fnv1a a;
    a.real(1.5);
    Fnv1a b;
    b.word(std::bit_cast<std::uint64_t>(1.5));
    EXPECT_EQ(a.value(), b.value());
    Fnv1a plus;
    plus.real(0.0);
    Fnv1a minus;
    minus.real(-0.0);
    EXPECT_NE(plus.value(), minus.value());
}

TEST(Fnv1a, FeedingInPiecesEqualsFeedingAtOnce) {
    Fnv1a h;
    h.bytes("foo");
    h.byte('b');
    h.bytes("ar");
    EXPECT_EQ(h.value(), fnv1a("foobar"));
}

} // namespace
} // namespace strider::hash
