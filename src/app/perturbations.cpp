// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Mass, friction and pushes for robustness replays.

#include "app/perturbations.hpp"

#include "app/usage_error.hpp"

#include <cmath>
#include <cstdlib>
#include <sstream>

namespace strider::app {
namespace {

std::string number_text(double x) {
    std::ostringstream s;
    s << x;
    return s.str();
}

void check_scale(const char* option, double scale, double low, double high) {
    if (!(scale >= low && scale <= high)) {
        throw UsageError(std::string(option) + " " + number_text(scale) + ": must be in [" +
                         number_text(low) + ", " + number_text(high) + "]");
    }
}

// One number from the whole of `text`, or nothing.
std::optional<double> number_of(const std::string& text) {
    if (text.empty()) {
        return std::nullopt;
    }
    char* end = nullptr;
    const double x = std::strtod(text.c_str(), &end);
    if (end != text.c_str() + text.size() || !std::isfinite(x)) {
        return std::nullopt;
    }
    return x;
}

} // namespace

Push parse_push(const std::string& text) {
    const auto bad = [&](const std::string& why) {
        return UsageError("--push " + text + ": " + why);
    };
    const std::size_t colon = text.find(':');
    const std::size_t comma = text.find(',', colon == std::string::npos ? 0 : colon);
    if (colon == std::string::npos || comma == std::string::npos) {
        throw bad("expected T:FX,FY (seconds, then newtons along x and y), e.g. 5:200,0");
    }
    const auto at = number_of(text.substr(0, colon));
    const auto fx = number_of(text.substr(colon + 1, comma - colon - 1));
    const auto fy = number_of(text.substr(comma + 1));
    if (!at || !fx || !fy) {
        throw bad("expected T:FX,FY (seconds, then newtons along x and y), e.g. 5:200,0");
    }
    if (!(*at >= 0.0 && *at <= 86400.0)) {
        throw bad("the time must be in [0, 86400] s");
    }
    if (std::abs(*fx) > 1e5 || std::abs(*fy) > 1e5) {
        throw bad("each force must be within ±100000 N");
    }
    return {*at, *fx, *fy};
}

void scale_mass(control::EpisodeConfig& config, double scale) {
    check_scale("--mass-scale", scale, 0.1, 10.0);
    config.humanoid.mass *= scale;
}

void scale_friction(control::EpisodeConfig& config, double scale) {
    check_scale("--friction-scale", scale, 0.0, 100.0);
    config.world.contact.friction *= scale;
}

} // namespace strider::app
