// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Fuzz target of the program text parser: any text is refused with ProgramError or
// LayoutError, or gives a program that validates, round-trips through the canonical
// text, and runs on the VRM (and through effective code and the listing) in bounds.

#include "fuzz_check.hpp"
#include "lgp/effective.hpp"
#include "lgp/errors.hpp"
#include "lgp/listing.hpp"
#include "lgp/register_layout.hpp"
#include "lgp/text_format.hpp"
#include "lgp/validate.hpp"
#include "lgp/vrm.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <exception>
#include <string>
#include <string_view>
#include <vector>

namespace {

using namespace strider;
using strider::fuzz::Bytes;

// A register file of exactly layout.count values (so that AddressSanitizer sees any
// access past it), filled from the fuzz bytes, then prepared as before a run.
std::vector<double> registers_from(Bytes& bytes, const lgp::RegisterLayout& layout) {
    std::vector<double> r(static_cast<std::size_t>(layout.count));
    for (double& x : r) {
        x = bytes.any_double();
    }
    lgp::load_registers(layout, r);
    return r;
}

// What a loaded program must satisfy.
void check_program(const lgp::Program& program, const lgp::RegisterLayout& layout,
                   const std::uint8_t* data, std::size_t size) {
    // It validates for its layout.
    try {
        lgp::validate(program, layout);
    } catch (const std::exception& e) {
        fuzz::fail("validate of a loaded program", e.what());
    }

    // The canonical text reads back to the same program and layout, and is a fixed point.
    const std::string text = lgp::format_program_text(program, layout);
    try {
        const lgp::LoadedProgram again = lgp::load_program_text(text, "canonical");
        FUZZ_CHECK(again.program == program);
        FUZZ_CHECK(again.layout == &layout);
        FUZZ_CHECK(lgp::format_program_text(again.program, *again.layout) == text);
    } catch (const std::exception& e) {
        fuzz::fail("load_program_text of the canonical text", e.what());
    }

    // The VRM runs it in bounds; the effective program computes the same outputs, bit
    // for bit, from the same registers.
    const lgp::DecodedProgram decoded(program, layout);
    FUZZ_CHECK(decoded.size() == program.size());
    FUZZ_CHECK(decoded.register_count() == layout.count);
    Bytes full_bytes(data, size);
    std::vector<double> full = registers_from(full_bytes, layout);
    const std::vector<double> start = full;
    FUZZ_CHECK(lgp::run(decoded, full) <= program.size());

    const std::vector<bool> mask = lgp::effective_mask(program, layout);
    FUZZ_CHECK(mask.size() == program.size());
    const lgp::Program effective = lgp::effective_program(program, layout);
    std::size_t effective_count = 0;
    for (const bool m : mask) {
        effective_count += m ? 1 : 0;
    }
    FUZZ_CHECK(effective.size() == effective_count);
    const lgp::DecodedProgram decoded_effective(effective, layout);
    std::vector<double> reduced = start;
    lgp::run(decoded_effective, reduced);
    for (int r = layout.outputs.first; r <= layout.outputs.last; ++r) {
        const auto i = static_cast<std::size_t>(r - 1);
        FUZZ_CHECK(fuzz::same_bits(full[i], reduced[i]));
    }
    // Registers a program may not write keep their values.
    for (int r = 1; r <= layout.count; ++r) {
        if (!layout.writable(r)) {
            const auto i = static_cast<std::size_t>(r - 1);
            FUZZ_CHECK(fuzz::same_bits(full[i], start[i]));
        }
    }

    // The listing: one line per instruction and a header, or only the effective ones.
    const std::string marked = lgp::format_listing(program, layout, lgp::Introns::mark);
    const std::string omitted = lgp::format_listing(program, layout, lgp::Introns::omit);
    const auto lines = [](const std::string& s) {
        std::size_t n = 0;
        for (const char c : s) {
            n += c == '\n' ? 1 : 0;
        }
        return n;
    };
    FUZZ_CHECK(lines(marked) == program.size() + 1);
    FUZZ_CHECK(lines(omitted) == effective_count + 1);
}

// The layouts a caller may ask for: none, --layout NAME, or a fallback NAME.
struct Choice {
    std::string_view layout_name;
    std::string_view fallback;
};
constexpr std::array<Choice, 5> choices = {{
    {"", ""},
    {"ode", ""},
    {"evodyn", ""},
    {"", "ode"},
    {"", "evodyn"},
}};

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);

    // The header's layout as the syntax alone reads it, when the syntax is fine.
    std::string header;
    bool parses = true;
    try {
        header = lgp::parse_program_text(text, "fuzz").layout;
    } catch (const lgp::ProgramError&) {
        parses = false;
    } catch (const std::exception& e) {
        fuzz::fail("parse_program_text", e.what());
    }

    for (const Choice& choice : choices) {
        lgp::LoadedProgram loaded;
        try {
            loaded = lgp::load_program_text(text, "fuzz", choice.layout_name, choice.fallback);
        } catch (const lgp::ProgramError&) {
            continue;
        } catch (const lgp::LayoutError&) {
            continue;
        } catch (const std::exception& e) {
            fuzz::fail("load_program_text", e.what());
        }
        FUZZ_CHECK(parses);
        FUZZ_CHECK(loaded.layout != nullptr);
        // The layout is --layout's, else the header's, else the fallback.
        const std::string_view expected = !choice.layout_name.empty() ? choice.layout_name
                                          : !header.empty()           ? std::string_view(header)
                                                                      : choice.fallback;
        FUZZ_CHECK(loaded.layout->name == expected);
        check_program(loaded.program, *loaded.layout, data, size);
    }
    return 0;
}
