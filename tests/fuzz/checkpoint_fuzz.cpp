// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Fuzz target of the checkpoint reader: any bytes are refused with CheckpointError,
// or load to a state that writes and reads back to itself, field by field.

#include "fuzz_check.hpp"
#include "fuzz_individual.hpp"
#include "io/checkpoint.hpp"
#include "lgp/register_layout.hpp"

#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>
#include <string_view>

namespace {

using namespace strider;

// The frame's layout (src/io/checkpoint.cpp): magic, version, length, checksum.
constexpr std::size_t frame_bytes = 8 + 4 + 8 + 8;

void check_same(const io::Checkpoint& a, const io::Checkpoint& b) {
    const io::CheckpointHeader& h = a.header;
    const io::CheckpointHeader& g = b.header;
    FUZZ_CHECK(h.format_version == g.format_version);
    FUZZ_CHECK(h.strider_version == g.strider_version);
    FUZZ_CHECK(h.git_hash == g.git_hash);
    FUZZ_CHECK(h.config_hash == g.config_hash);
    FUZZ_CHECK(h.ranks == g.ranks);
    FUZZ_CHECK(h.tournament == g.tournament);
    FUZZ_CHECK(fuzz::same_bits(h.wall_seconds, g.wall_seconds));

    const deme::DemeState& s = a.state;
    const deme::DemeState& t = b.state;
    FUZZ_CHECK(s.deme_id == t.deme_id);
    FUZZ_CHECK(s.population.size() == t.population.size());
    for (std::size_t i = 0; i < s.population.size(); ++i) {
        fuzz::check_same(s.population[i], t.population[i]);
    }
    FUZZ_CHECK(s.rng == t.rng);
    const deme::Counters& n = s.counters;
    const deme::Counters& m = t.counters;
    FUZZ_CHECK(n.tournaments == m.tournaments);
    FUZZ_CHECK(n.evaluations == m.evaluations);
    FUZZ_CHECK(n.simulated == m.simulated);
    FUZZ_CHECK(n.cache_hits == m.cache_hits);
    FUZZ_CHECK(n.simulated_steps == m.simulated_steps);
    FUZZ_CHECK(n.terminations == m.terminations);
    FUZZ_CHECK(n.migrants_in == m.migrants_in);
    FUZZ_CHECK(n.migrants_out == m.migrants_out);
    FUZZ_CHECK(n.generations == m.generations);
    FUZZ_CHECK(n.reused_episodes == m.reused_episodes);
    FUZZ_CHECK(n.reused_steps == m.reused_steps);
    FUZZ_CHECK(s.next_serial == t.next_serial);
    fuzz::check_same(s.champion, t.champion);
}

// Reads `bytes` for `layout`: only CheckpointError may escape; what loads is written
// again (as write_checkpoint would) and reads back to the same state, and the bytes
// written are a fixed point.
void read_any(std::string_view bytes, const lgp::RegisterLayout& layout) {
    io::Checkpoint c;
    try {
        c = io::read_checkpoint_bytes(bytes, "fuzz.bin", layout);
    } catch (const io::CheckpointError&) {
        return;
    } catch (const std::exception& e) {
        fuzz::fail("read_checkpoint_bytes", e.what());
    }
    FUZZ_CHECK(!c.state.population.empty());
    FUZZ_CHECK(c.header.tournament == c.state.counters.tournaments);
    for (const deme::Individual& in : c.state.population) {
        FUZZ_CHECK(deme::individual_problem(in, layout).empty());
    }

    const std::string written = io::checkpoint_bytes(c);
    try {
        const io::Checkpoint again = io::read_checkpoint_bytes(written, "written.bin", layout);
        check_same(c, again);
        FUZZ_CHECK(io::checkpoint_bytes(again) == written);
    } catch (const std::exception& e) {
        fuzz::fail("read_checkpoint_bytes of a written checkpoint", e.what());
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    // The bytes as they are, then with a valid frame around their payload.
    const std::string framed =
        fuzz::with_valid_frame(bytes, "STRIDERC", io::checkpoint_format_version, frame_bytes);
    for (const lgp::RegisterLayout* layout : {&lgp::ode_layout(), &lgp::evodyn_layout()}) {
        read_any(bytes, *layout);
        read_any(framed, *layout);
    }
    return 0;
}
