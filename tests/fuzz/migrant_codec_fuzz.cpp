// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Fuzz target of the migrant codec: any bytes are refused with CodecError or decode to
// a message that encodes and decodes back to itself, field by field; and a message
// built from the bytes (every field valid) decodes to exactly what was encoded.

#include "deme/individual.hpp"
#include "fuzz_check.hpp"
#include "fuzz_individual.hpp"
#include "lgp/register_layout.hpp"
#include "migration/codec.hpp"
#include "sim/termination.hpp"

#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>
#include <string_view>
#include <vector>

namespace {

using namespace strider;
using strider::fuzz::Bytes;

// A bound on migrants like a receiver's (it passes the population size).
constexpr std::size_t max_migrants = 64;

void check_same(const migration::Message& a, const migration::Message& b) {
    FUZZ_CHECK(a.source_deme == b.source_deme);
    FUZZ_CHECK(a.source_tournament == b.source_tournament);
    FUZZ_CHECK(a.migrants.size() == b.migrants.size());
    for (std::size_t i = 0; i < a.migrants.size(); ++i) {
        fuzz::check_same(a.migrants[i], b.migrants[i]);
    }
}

// A decoded message encodes to bytes that decode to the same message, and those bytes
// are a fixed point of decode and encode.
void check_round_trip(const migration::Message& m, const lgp::RegisterLayout& layout) {
    const std::string bytes = migration::encode(m.migrants, m.source_deme, m.source_tournament);
    try {
        const migration::Message again = migration::decode(bytes, layout, max_migrants);
        check_same(m, again);
        FUZZ_CHECK(migration::encode(again.migrants, again.source_deme, again.source_tournament) ==
                   bytes);
    } catch (const std::exception& e) {
        fuzz::fail("decode of an encoded message", e.what());
    }
}

// Decodes `bytes` for `layout`: only CodecError may escape; what decodes round-trips.
void decode_any(std::string_view bytes, const lgp::RegisterLayout& layout) {
    migration::Message m;
    try {
        m = migration::decode(bytes, layout, max_migrants);
    } catch (const migration::CodecError&) {
        return;
    } catch (const std::exception& e) {
        fuzz::fail("decode", e.what());
    }
    FUZZ_CHECK(!m.migrants.empty() && m.migrants.size() <= max_migrants);
    FUZZ_CHECK(m.source_deme >= 0 && m.source_deme <= migration::max_deme_id);
    for (const deme::Individual& in : m.migrants) {
        FUZZ_CHECK(deme::individual_problem(in, layout).empty());
    }
    check_round_trip(m, layout);
}

// An individual valid for `layout`, every field drawn from the bytes.
deme::Individual individual_from(Bytes& bytes, const lgp::RegisterLayout& layout) {
    deme::Individual in;
    in.id = bytes.u64();
    in.parents = {bytes.u64(), bytes.u64()};
    in.birth_tournament = static_cast<std::int64_t>(bytes.u64() >> 1);
    in.origin_deme = static_cast<int>(bytes.u64() % (migration::max_deme_id + 1));
    const auto count = static_cast<unsigned>(layout.count);
    const auto calculation = static_cast<unsigned>(layout.calculation.size());
    const unsigned length = bytes.below(64);
    for (unsigned i = 0; i < length; ++i) {
        lgp::Instruction ins;
        ins.src1 = static_cast<std::uint8_t>(1 + bytes.below(count));
        ins.src2 = static_cast<std::uint8_t>(1 + bytes.below(count));
        ins.op = static_cast<std::uint8_t>(1 + bytes.below(7));
        // Branches ignore dst but it must still name a register of the layout.
        ins.dst = static_cast<std::uint8_t>(lgp::is_branch(ins)
                                                ? 1 + bytes.below(count)
                                                : layout.calculation.first +
                                                      static_cast<int>(bytes.below(calculation)));
        in.program.push_back(ins);
    }
    const unsigned reals = bytes.below(8);
    for (unsigned i = 0; i < reals; ++i) {
        in.reals.push_back(bytes.finite_double());
    }
    control::EpisodeResult& r = in.result;
    r.fitness = bytes.finite_double();
    r.steps = static_cast<std::int64_t>(bytes.u64());
    r.duration_s = bytes.finite_double();
    r.distance_m = bytes.finite_double();
    r.mean_speed_mps = bytes.finite_double();
    r.energy_j = bytes.finite_double();
    r.termination = static_cast<sim::Termination>(bytes.below(sim::termination_count));
    const std::uint8_t flags = bytes.byte();
    r.fell = (flags & 1) != 0;
    r.blew_up = (flags & 2) != 0;
    r.state_hash = bytes.u64();
    // Strictly ascending ids.
    const unsigned arrived = bytes.below(5);
    std::uint64_t id = 0;
    for (unsigned i = 0; i < arrived; ++i) {
        id += 1 + bytes.byte();
        in.arrived_ancestors.push_back(id);
    }
    return in;
}

// A message built from the bytes decodes to exactly what was encoded; a receiver that
// takes fewer migrants refuses it.
void check_structured(Bytes& bytes) {
    const lgp::RegisterLayout& layout =
        bytes.below(2) == 0 ? lgp::ode_layout() : lgp::evodyn_layout();
    migration::Message m;
    m.source_deme = static_cast<int>(bytes.u64() % (migration::max_deme_id + 1));
    m.source_tournament = static_cast<std::int64_t>(bytes.u64() >> 1);
    const unsigned n = 1 + bytes.below(4);
    for (unsigned i = 0; i < n; ++i) {
        m.migrants.push_back(individual_from(bytes, layout));
    }
    const std::string encoded = migration::encode(m.migrants, m.source_deme, m.source_tournament);
    try {
        check_same(m, migration::decode(encoded, layout, n));
    } catch (const std::exception& e) {
        fuzz::fail("decode of a valid message", e.what());
    }
    try {
        migration::decode(encoded, layout, n - 1);
        fuzz::fail("decode", "more migrants than max_migrants were accepted");
    } catch (const migration::CodecError&) {
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    for (const lgp::RegisterLayout* layout : {&lgp::ode_layout(), &lgp::evodyn_layout()}) {
        // The bytes as they are, then with a valid frame around their payload.
        decode_any(bytes, *layout);
        decode_any(fuzz::with_valid_frame(bytes, "STRIDERM", migration::codec_version,
                                          migration::frame_bytes),
                   *layout);
    }
    Bytes reader(data, size);
    check_structured(reader);
    return 0;
}
