// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Random programs, two-point crossover and mutation.

#include "lgp/variation.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace strider::lgp {

Instruction random_instruction(const RegisterLayout& layout, Rng& rng) {
    // The draw order is part of reproducibility: op, src1, src2, dst.
    Instruction ins;
    ins.op = static_cast<std::uint8_t>(rng.uniform_int(first_op_code, last_op_code));
    ins.src1 = static_cast<std::uint8_t>(rng.uniform_int(1, layout.count));
    ins.src2 = static_cast<std::uint8_t>(rng.uniform_int(1, layout.count));
    ins.dst = static_cast<std::uint8_t>(
        rng.uniform_int(layout.calculation.first, layout.calculation.last));
    return ins;
}

Program random_program(const RegisterLayout& layout, int mean_length, Rng& rng) {
    if (mean_length < 1) {
        throw std::invalid_argument("⟨L_i⟩ must be at least 1, got " + std::to_string(mean_length));
    }
    const int length = rng.uniform_int(1, 2 * mean_length - 1);
    Program program;
    program.reserve(static_cast<std::size_t>(length));
    for (int k = 0; k < length; ++k) {
        program.push_back(random_instruction(layout, rng));
    }
    return program;
}

namespace {

struct Segment {
    std::size_t start;
    std::size_t length;
};

Segment random_segment(std::size_t program_size, Rng& rng) {
    const std::size_t start = rng.below(program_size);
    const std::size_t length = 1 + rng.below(program_size - start);
    return {start, length};
}

// `into` with its segment `cut` replaced by `piece` of `from`.
Program splice(const Program& into, Segment cut, const Program& from, Segment piece) {
    Program child;
    child.reserve(into.size() - cut.length + piece.length);
    const auto into_begin = into.begin();
    const auto from_begin = from.begin();
    child.insert(child.end(), into_begin, into_begin + static_cast<std::ptrdiff_t>(cut.start));
    child.insert(child.end(), from_begin + static_cast<std::ptrdiff_t>(piece.start),
                 from_begin + static_cast<std::ptrdiff_t>(piece.start + piece.length));
    child.insert(child.end(), into_begin + static_cast<std::ptrdiff_t>(cut.start + cut.length),
                 into.end());
    return child;
}

} // namespace

std::pair<Program, Program> two_point_crossover(const Program& mother, const Program& father,
                                                std::size_t max_length, Rng& rng) {
    if (mother.empty() || father.empty()) {
        return {mother, father};
    }
    constexpr int attempts = 16;
    Segment m{};
    Segment f{};
    bool fits = false;
    for (int a = 0; a < attempts && !fits; ++a) {
        m = random_segment(mother.size(), rng);
        f = random_segment(father.size(), rng);
        fits = mother.size() - m.length + f.length <= max_length &&
               father.size() - f.length + m.length <= max_length;
    }
    if (!fits) {
        // Equal lengths keep both offspring as long as their parents.
        m.length = f.length = std::min(m.length, f.length);
    }
    return {splice(mother, m, father, f), splice(father, f, mother, m)};
}

bool mutate(Program& program, const RegisterLayout& layout, double r_mut, Rng& rng) {
    if (!rng.bernoulli(r_mut) || program.empty()) {
        return false;
    }
    program[rng.below(program.size())] = random_instruction(layout, rng);
    return true;
}

} // namespace strider::lgp
