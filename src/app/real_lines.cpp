// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Writing and reading the '# real NAME = VALUE' lines of a program file.

#include "app/real_lines.hpp"

#include "app/episode_setup.hpp"
#include "app/json.hpp"
#include "app/usage_error.hpp"
#include "control/evodyn_genome.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <string_view>

namespace strider::app {

namespace {

constexpr std::string_view blanks = " \t\r";
constexpr std::string_view keyword = "real";

std::string_view trim(std::string_view s) {
    const std::size_t first = s.find_first_not_of(blanks);
    if (first == std::string_view::npos) {
        return {};
    }
    return s.substr(first, s.find_last_not_of(blanks) - first + 1);
}

// "A_1 … c(δ_14)": the names in chromosome order, for messages.
std::string name_range() {
    std::string range = control::evodyn_real_name(0);
    range += " … ";
    range += control::evodyn_real_name(control::evodyn_reals::count - 1);
    return range;
}

} // namespace

std::string format_real_lines(std::span<const double> reals) {
    std::string text = "# reals: the 84 reals of EvoDyn mode (A_i, k_i, δ_i, then their rate "
                       "constants c), one a line\n";
    for (std::size_t j = 0; j < reals.size(); ++j) {
        text += "# real ";
        text += control::evodyn_real_name(j);
        text += " = ";
        text += json_number(reals[j]);
        text += '\n';
    }
    return text;
}

std::optional<std::vector<double>> read_real_lines(const std::string& file) {
    std::ifstream in(file);
    if (!in) {
        throw UsageError("cannot read " + file + ": " + std::strerror(errno));
    }
    std::vector<double> reals;
    std::string where; // "FILE:LINE: " of the last real line
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
        std::string_view text = trim(line);
        if (!text.starts_with('#')) {
            continue; // instructions, blank lines; a comment after an instruction is no real
        }
        text = trim(text.substr(1));
        // The word `real` alone: "# reals: …" and "# really" stay comments.
        if (!text.starts_with(keyword) || text.size() == keyword.size() ||
            blanks.find(text[keyword.size()]) == std::string_view::npos) {
            continue;
        }
        where = file;
        where += ":";
        where += std::to_string(number);
        where += ": ";
        text = trim(text.substr(keyword.size()));
        const std::size_t equals = text.find('=');
        if (equals == std::string_view::npos) {
            throw UsageError(where + "expected '# real NAME = VALUE', found '# real " +
                             std::string(text) + "'");
        }
        if (reals.size() == control::evodyn_reals::count) {
            throw UsageError(where + "a real after the 84 of EvoDyn mode (" + name_range() + ")");
        }
        const std::string_view name = trim(text.substr(0, equals));
        const std::string expected = control::evodyn_real_name(reals.size());
        if (name != expected) {
            throw UsageError(where + "real '" + std::string(name) + "' where " + expected +
                             " belongs: the 84 reals are in chromosome order, " + name_range());
        }
        reals.push_back(parse_real(trim(text.substr(equals + 1)), where + expected + " = "));
    }
    if (in.bad()) {
        throw UsageError("cannot read " + file + ": " + std::strerror(errno));
    }
    if (reals.empty()) {
        return std::nullopt;
    }
    if (reals.size() != control::evodyn_reals::count) {
        throw UsageError(where + "the '# real' lines end after " + std::to_string(reals.size()) +
                         " reals; EvoDyn mode needs all 84 (" + name_range() + ")");
    }
    return reals;
}

} // namespace strider::app
