// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Tests of the migrant codec: exact round trips, and every kind of damaged, forged or
// invalid message refused with a CodecError, never a crash.

#include "migration/codec.hpp"

#include "hash/fnv1a.hpp"
#include "lgp/register_layout.hpp"
#include "support/hex.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace strider::migration {
namespace {

const lgp::RegisterLayout& layout() {
    return lgp::ode_layout();
}

// Every field as text, doubles in hex (exact, -0 kept): equal texts mean equal values.
std::string hex(double value) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%a", value);
    return buffer;
}

std::string text(const deme::Individual& in) {
    std::string out = "id=" + std::to_string(in.id) + " parents=" + std::to_string(in.parents[0]) +
                      "," + std::to_string(in.parents[1]) +
                      " birth=" + std::to_string(in.birth_tournament) +
                      " origin=" + std::to_string(in.origin_deme) + " program=";
    for (const lgp::Instruction& ins : in.program) {
        out += std::to_string(ins.src1) + "," + std::to_string(ins.src2) + "," +
               std::to_string(ins.op) + "," + std::to_string(ins.dst) + ";";
    }
    out += " reals=";
    for (const double x : in.reals) {
        out += hex(x) + ",";
    }
    out += " arrived=";
    for (const std::uint64_t id : in.arrived_ancestors) {
        out += std::to_string(id) + ",";
    }
    const control::EpisodeResult& r = in.result;
    return out + " fitness=" + hex(r.fitness) + " steps=" + std::to_string(r.steps) +
           " duration_s=" + hex(r.duration_s) + " distance_m=" + hex(r.distance_m) +
           " mean_speed_mps=" + hex(r.mean_speed_mps) + " energy_j=" + hex(r.energy_j) +
           " termination=" + std::to_string(static_cast<int>(r.termination)) +
           " fell=" + std::to_string(r.fell) + " blew_up=" + std::to_string(r.blew_up) +
           " state_hash=" + std::to_string(r.state_hash);
}

// An individual whose program is valid for the ode layout and whose every field differs.
deme::Individual individual(int i) {
    deme::Individual in;
    in.id = (5ULL << 48) | static_cast<std::uint64_t>(i + 1);
    in.parents = {static_cast<std::uint64_t>(i + 100), static_cast<std::uint64_t>(i + 7)};
    in.birth_tournament = 1000 + 10 * i;
    in.origin_deme = i % 3;
    for (int j = 0; j <= 2 * i; ++j) {
        in.program.push_back({static_cast<std::uint8_t>(1 + j), static_cast<std::uint8_t>(67 - j),
                              static_cast<std::uint8_t>(1 + j % 7),
                              static_cast<std::uint8_t>(27 + j)});
    }
    in.reals = i % 2 == 0 ? std::vector<double>{}
                          : std::vector<double>{0.1 * i, -0.0, -1e-310, 1e300, 1.0 / 3.0};
    control::EpisodeResult& r = in.result;
    r.fitness = 1.0 / 7.0 + i;
    r.steps = 4000 - i;
    r.duration_s = 35.991 - 0.009 * i;
    r.distance_m = 0.7 * i - 0.2;
    r.mean_speed_mps = r.distance_m / r.duration_s;
    r.energy_j = 512.25 * i + 1e-17;
    r.termination = static_cast<sim::Termination>(i % sim::termination_count);
    r.fell = i % 3 == 1;
    r.blew_up = i % 5 == 4;
    r.state_hash = 0x9e3779b97f4a7c15ULL * static_cast<std::uint64_t>(i + 1);
    // Migrants that arrived in deme 5 before it: none for the first.
    for (int j = 0; j < i; ++j) {
        in.arrived_ancestors.push_back((static_cast<std::uint64_t>(j) << 48) | (3 * j + 2));
    }
    return in;
}

// A message that Strider wrote before individuals had arrived ancestors (Individual's
// class version 0): encode({individual(1)}, 2, 77) as it was, frame included.
std::string version_zero_message() {
    const std::string hex = "535452494445524d01000000fb000000000000008b66069eccbf4ff316000000"
                            "0000000073657269616c697a6174696f6e3a3a61726368697665120004080408"
                            "010000000000000000020000004d000000000000000100000000000000000000"
                            "0000020000000000050000000000000200000000000000650000000000000008"
                            "00000000000000f2030000000000000100000003000000000000000143011b02"
                            "42021c0341031d05000000000000009a9999999999b93f00000000000000802b"
                            "e6708b681200809c7500883ce4377e555555555555d53f000000000092244992"
                            "2449f23f9f0f00000000000004560e2db2fd4140ffffffffffffdf3ff05d1aa5"
                            "6b758c3f00000000000280400101002af894fe72f36e3c";
    return testing::from_hex(hex);
}

std::vector<deme::Individual> migrants(int n) {
    std::vector<deme::Individual> out;
    for (int i = 0; i < n; ++i) {
        out.push_back(individual(i));
    }
    return out;
}

// The frame written from the header's description, independently of the codec.
std::string frame(const std::string& payload, std::uint32_t version = codec_version) {
    std::string out = "STRIDERM";
    const auto put = [&](std::uint64_t value, int bytes) {
        for (int i = 0; i < bytes; ++i) {
            out.push_back(static_cast<char>(value >> (8 * i)));
        }
    };
    put(version, 4);
    put(payload.size(), 8);
    put(hash::fnv1a(payload), 8);
    return out + payload;
}

std::string payload_of(const std::string& bytes) {
    return bytes.substr(frame_bytes);
}

// The message of a refusal ("" when the bytes were accepted).
std::string refusal(const std::string& bytes, std::size_t max_migrants = 8) {
    try {
        decode(bytes, layout(), max_migrants);
    } catch (const CodecError& e) {
        return e.what();
    }
    return "";
}

std::string reason(const std::string& why) {
    return "cannot decode migrant message: " + why;
}

// The offset of the first byte at which two equally long payloads differ.
std::size_t first_difference(const std::string& a, const std::string& b) {
    std::size_t at = 0;
    while (at < a.size() && at < b.size() && a[at] == b[at]) {
        ++at;
    }
    return at;
}

TEST(CodecTest, RoundTripKeepsEveryFieldBitForBit) {
    const std::vector<deme::Individual> sent = migrants(4);
    const Message got = decode(encode(sent, 3, 123456789012LL), layout(), 4);
    EXPECT_EQ(got.source_deme, 3);
    EXPECT_EQ(got.source_tournament, 123456789012LL);
    ASSERT_EQ(got.migrants.size(), sent.size());
    for (std::size_t i = 0; i < sent.size(); ++i) {
        EXPECT_EQ(text(got.migrants[i]), text(sent[i]));
    }
    // -0.0 and a subnormal survive as themselves.
    EXPECT_TRUE(std::signbit(got.migrants[1].reals[1]));
    EXPECT_EQ(got.migrants[1].reals[2], -1e-310);
    // So do the arrived ancestors, empty or not.
    EXPECT_TRUE(got.migrants[0].arrived_ancestors.empty());
    EXPECT_EQ(got.migrants[3].arrived_ancestors,
              (std::vector<std::uint64_t>{2, (1ULL << 48) | 5, (2ULL << 48) | 8}));
}

TEST(CodecTest, AMessageOfVersionZeroIndividualsDecodesWithNoArrivedAncestors) {
    const Message got = decode(version_zero_message(), layout(), 4);
    EXPECT_EQ(got.source_deme, 2);
    EXPECT_EQ(got.source_tournament, 77);
    ASSERT_EQ(got.migrants.size(), 1u);
    deme::Individual expected = individual(1);
    ASSERT_FALSE(expected.arrived_ancestors.empty());
    expected.arrived_ancestors.clear();
    EXPECT_EQ(text(got.migrants[0]), text(expected));
}

TEST(CodecTest, EncodingIsDeterministicAndFramed) {
    const std::string a = encode(migrants(2), 1, 7);
    EXPECT_EQ(a, encode(migrants(2), 1, 7));
    EXPECT_EQ(a.substr(0, 8), "STRIDERM");
    EXPECT_EQ(frame(payload_of(a)), a);
}

TEST(CodecTest, EveryTruncationIsRefused) {
    const std::string bytes = encode(migrants(3), 0, 42);
    for (std::size_t n = 0; n < bytes.size(); ++n) {
        EXPECT_THROW(decode(bytes.substr(0, n), layout(), 8), CodecError) << n << " bytes";
    }
    EXPECT_EQ(refusal(bytes.substr(0, 5)), reason("truncated: 5 bytes, the frame alone is 28"));
    EXPECT_EQ(refusal(bytes.substr(0, bytes.size() - 1)),
              reason("truncated: " + std::to_string(bytes.size() - 1 - frame_bytes) +
                     " payload bytes, the frame says " +
                     std::to_string(bytes.size() - frame_bytes)));
    EXPECT_NE(refusal(bytes + "x").find("trailing bytes: "), std::string::npos);
}

TEST(CodecTest, AFlippedByteAnywhereIsRefused) {
    const std::string bytes = encode(migrants(3), 2, 42);
    for (std::size_t at = 0; at < bytes.size(); ++at) {
        for (const int mask : {0x01, 0x80, 0xff}) {
            std::string damaged = bytes;
            damaged[at] = static_cast<char>(damaged[at] ^ mask);
            EXPECT_THROW(decode(damaged, layout(), 8), CodecError) << "byte " << at;
        }
    }
    std::string damaged = bytes;
    damaged[bytes.size() - 3] ^= 0x10;
    EXPECT_EQ(refusal(damaged), reason("corrupt: the payload's checksum does not match"));
}

TEST(CodecTest, RandomBytesAreRefused) {
    std::mt19937_64 rng(20260501);
    const std::string valid = encode(migrants(1), 0, 0);
    for (int k = 0; k < 5000; ++k) {
        std::string bytes(rng() % 256, '\0');
        for (char& c : bytes) {
            c = static_cast<char>(rng());
        }
        // Half of them behind the magic and a right version, to reach the later checks.
        if (k % 2 == 1 && bytes.size() >= 12) {
            bytes.replace(0, 12, valid.substr(0, 12));
        }
        EXPECT_THROW(decode(bytes, layout(), 8), CodecError) << "string " << k;
    }
}

TEST(CodecTest, AValidFrameAroundARandomPayloadIsRefused) {
    std::mt19937_64 rng(77);
    // Boost's header (signature, library version, sizes): random bytes after it reach
    // the archive's own reading of class information, counts and values.
    const std::string header = payload_of(encode(migrants(1), 0, 0)).substr(0, 40);
    for (int k = 0; k < 4000; ++k) {
        std::string payload(rng() % 300, '\0');
        for (char& c : payload) {
            c = static_cast<char>(rng());
        }
        if (k % 2 == 1) {
            payload = header + payload;
        }
        EXPECT_THROW(decode(frame(payload), layout(), 8), CodecError) << "payload " << k;
    }
    EXPECT_EQ(refusal(frame("not an archive")),
              reason("the payload is not a Boost binary archive"));
}

TEST(CodecTest, ADamagedArchiveInAValidFrameIsRefusedOrStillValid) {
    // A changed byte with the checksum made to match: the codec must not crash or
    // throw anything else; a change inside a number may give another valid message.
    const std::string payload = payload_of(encode(migrants(3), 1, 9));
    int refused = 0;
    for (std::size_t at = 0; at < payload.size(); ++at) {
        for (const int value : {0x00, 0x01, 0x7f, 0x80, 0xff}) {
            std::string damaged = payload;
            damaged[at] = static_cast<char>(value);
            try {
                const Message m = decode(frame(damaged), layout(), 8);
                EXPECT_EQ(m.migrants.size(), 3u);
            } catch (const CodecError&) {
                ++refused;
            }
        }
    }
    EXPECT_GT(refused, 0);
}

TEST(CodecTest, AForgedHugeProgramLengthIsRefusedWithoutAllocatingIt) {
    std::vector<deme::Individual> one = migrants(1);
    const std::string shorter = payload_of(encode(one, 0, 0));
    one[0].program.push_back(one[0].program[0]);
    // The program's size (u64) is where the two payloads first differ: claim 2^62.
    const std::size_t at = first_difference(shorter, payload_of(encode(one, 0, 0)));
    ASSERT_LE(at + 8, shorter.size());
    std::string forged = shorter;
    for (int i = 0; i < 8; ++i) {
        forged[at + static_cast<std::size_t>(i)] = static_cast<char>(i == 7 ? 0x40 : 0);
    }
    const std::string why = refusal(frame(forged));
    EXPECT_EQ(why.substr(0, reason("cannot deserialise the payload: ").size()),
              reason("cannot deserialise the payload: "));
}

TEST(CodecTest, AnInvalidProgramIsRefused) {
    std::vector<deme::Individual> sent = migrants(2);
    sent[1].program[2].dst = 60; // r60 is a constant in the ode layout
    const std::string why = refusal(encode(sent, 0, 5));
    EXPECT_NE(why.find("migrant 1 (id " + std::to_string(sent[1].id) +
                       "): program: instruction 3: dst r60"),
              std::string::npos)
        << why;
}

TEST(CodecTest, NonFiniteNumbersAreRefused) {
    std::vector<deme::Individual> sent = migrants(2);
    sent[0].result.fitness = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(refusal(encode(sent, 0, 5)),
              reason("migrant 0 (id " + std::to_string(sent[0].id) + "): fitness is not finite"));
    sent = migrants(2);
    sent[1].reals[3] = -std::numeric_limits<double>::infinity();
    EXPECT_EQ(refusal(encode(sent, 0, 5)),
              reason("migrant 1 (id " + std::to_string(sent[1].id) + "): real 4 is not finite"));
    sent = migrants(2);
    sent[1].result.energy_j = std::numeric_limits<double>::infinity();
    EXPECT_EQ(refusal(encode(sent, 0, 5)),
              reason("migrant 1 (id " + std::to_string(sent[1].id) + "): energy_j is not finite"));
}

TEST(CodecTest, ArrivedAncestorsNotStrictlyAscendingAreRefused) {
    for (const std::vector<std::uint64_t>& bad :
         {std::vector<std::uint64_t>{9, 4}, std::vector<std::uint64_t>{3, 3}}) {
        std::vector<deme::Individual> sent = migrants(2);
        sent[1].arrived_ancestors = bad;
        EXPECT_EQ(refusal(encode(sent, 0, 5)),
                  reason("migrant 1 (id " + std::to_string(sent[1].id) +
                         "): arrived ancestors are not strictly ascending"));
    }
}

TEST(CodecTest, AForgedHugeArrivedAncestorCountIsRefusedWhileLoading) {
    std::vector<deme::Individual> one = migrants(1);
    const std::string none = payload_of(encode(one, 0, 0));
    one[0].arrived_ancestors = {1};
    // The set's size (u64) is where the two payloads first differ: claim one too many.
    const std::size_t at = first_difference(none, payload_of(encode(one, 0, 0)));
    ASSERT_LE(at + 8, none.size());
    std::string forged = none;
    const std::uint64_t claimed = deme::max_arrived_ancestors + 1;
    for (std::size_t i = 0; i < 8; ++i) {
        forged[at + i] = static_cast<char>(claimed >> (8 * i));
    }
    EXPECT_EQ(refusal(frame(forged)),
              reason("cannot deserialise the payload: " + std::to_string(claimed) +
                     " arrived ancestors, at most " + std::to_string(deme::max_arrived_ancestors)));
}

TEST(CodecTest, ATerminationCodeOutOfRangeIsRefused) {
    std::vector<deme::Individual> sent = migrants(1);
    const std::string payload = payload_of(encode(sent, 0, 0));
    sent[0].result.termination = sim::Termination::blow_up;
    const std::size_t at = first_difference(payload, payload_of(encode(sent, 0, 0)));
    std::string forged = payload;
    forged[at] = 9;
    EXPECT_EQ(refusal(frame(forged)),
              reason("cannot deserialise the payload: termination code 9 is not one of 0…7"));
}

TEST(CodecTest, AFlagByteOtherThanZeroOrOneIsRefused) {
    // Boost would load the byte into a bool as it is: undefined behaviour.
    std::vector<deme::Individual> sent = migrants(1);
    const std::string payload = payload_of(encode(sent, 0, 0));
    sent[0].result.fell = !sent[0].result.fell;
    const std::size_t at = first_difference(payload, payload_of(encode(sent, 0, 0)));
    std::string forged = payload;
    forged[at] = 2;
    EXPECT_EQ(refusal(frame(forged)),
              reason("cannot deserialise the payload: fell is 2, not 0 or 1"));
}

TEST(CodecTest, MigrantCountOutsideOneToTheMaximumIsRefused) {
    EXPECT_EQ(refusal(encode(migrants(3), 0, 5), 2),
              reason("cannot deserialise the payload: 3 migrants, at most 2"));
    EXPECT_NO_THROW(decode(encode(migrants(3), 0, 5), layout(), 3));
    EXPECT_EQ(refusal(encode({}, 0, 5)), reason("no migrants"));
}

TEST(CodecTest, AProgramLongerThanTheBoundIsRefused) {
    std::vector<deme::Individual> sent = migrants(1);
    sent[0].program.assign(max_program_length, sent[0].program[0]);
    EXPECT_NO_THROW(decode(encode(sent, 0, 5), layout(), 1));
    sent[0].program.push_back(sent[0].program[0]);
    EXPECT_EQ(refusal(encode(sent, 0, 5)),
              reason("migrant 0 (id " + std::to_string(sent[0].id) +
                     "): program of 65536 instructions, at most 65535"));
}

TEST(CodecTest, SourcesAndOriginsOutOfRangeAreRefused) {
    EXPECT_EQ(refusal(encode(migrants(1), -1, 5)), reason("source deme -1 is not one of 0…65535"));
    EXPECT_EQ(refusal(encode(migrants(1), 65536, 5)),
              reason("source deme 65536 is not one of 0…65535"));
    EXPECT_EQ(refusal(encode(migrants(1), 0, -3)), reason("source tournament -3 is negative"));
    std::vector<deme::Individual> sent = migrants(1);
    sent[0].origin_deme = 70000;
    EXPECT_EQ(refusal(encode(sent, 0, 5)), reason("migrant 0 (id " + std::to_string(sent[0].id) +
                                                  "): origin deme 70000 is not one of 0…65535"));
}

TEST(CodecTest, WrongMagicOrAnotherCodecVersionIsRefused) {
    const std::string bytes = encode(migrants(1), 0, 5);
    std::string other = bytes;
    other[7] = 'C'; // a checkpoint's magic
    EXPECT_EQ(refusal(other), reason("not a Strider migrant message (no STRIDERM magic)"));
    EXPECT_EQ(refusal("STRIDX"), reason("not a Strider migrant message (no STRIDERM magic)"));
    EXPECT_EQ(refusal(frame(payload_of(bytes), codec_version + 1)),
              reason("codec version 2, this Strider reads 1"));
    EXPECT_EQ(refusal(frame(payload_of(bytes), 0)),
              reason("codec version 0, this Strider reads 1"));
}

} // namespace
} // namespace strider::migration
