// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Loading programs and reals; changing dt without changing the physics it stands for.

#include "app/episode_setup.hpp"

#include "app/usage_error.hpp"
#include "control/episode.hpp"
#include "control/evodyn_genome.hpp"
#include "control/ode_controller.hpp"
#include "lgp/errors.hpp"
#include "lgp/text_format.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace strider::app {

lgp::Program load_mode_program(const std::string& file, const std::string& layout) {
    const lgp::LoadedProgram loaded = lgp::load_program_file(file, {}, layout);
    if (loaded.layout->name != layout) {
        throw lgp::ProgramError(file + ": a program for layout " + loaded.layout->name + "; " +
                                (layout.starts_with("evodyn") ? "EvoDyn" : "ODE") +
                                "-mode episodes run programs for layout " + layout);
    }
    return loaded.program;
}

double parse_real(std::string_view text, const std::string& where) {
    // from_chars reads C's numbers but not a leading '+'.
    const std::string_view digits =
        text.size() > 1 && text[0] == '+' && text[1] != '-' ? text.substr(1) : text;
    double value = 0.0;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (ec != std::errc() || end != digits.data() + digits.size()) {
        throw UsageError(where + "'" + std::string(text) + "' is not a number");
    }
    if (!std::isfinite(value)) {
        throw UsageError(where + std::string(text) + ": must be finite");
    }
    return value;
}

std::vector<double> load_reals_file(const std::string& file) {
    std::ifstream in(file);
    if (!in) {
        throw UsageError("cannot read reals " + file + ": " + std::strerror(errno));
    }
    std::vector<double> reals;
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
        std::string_view text(line);
        text = text.substr(0, text.find('#'));
        const auto first = text.find_first_not_of(" \t\r");
        if (first == std::string_view::npos) {
            continue;
        }
        text = text.substr(first, text.find_last_not_of(" \t\r") - first + 1);
        reals.push_back(parse_real(text, file + ":" + std::to_string(number) + ": "));
    }
    try {
        control::check_evodyn_reals(reals);
    } catch (const std::invalid_argument& e) {
        throw UsageError(file + ": " + e.what());
    }
    return reals;
}

void change_step_length(control::EpisodeConfig& config, double dt) {
    if (!(dt > 0.0) || !std::isfinite(dt)) {
        throw UsageError("--dt " + std::to_string(dt) + ": must be a step length > 0 s");
    }
    control::change_step_length(config, dt);
}

} // namespace strider::app
