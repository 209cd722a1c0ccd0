// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// The gait viewer's page: one self-contained HTML file that plays recorded episodes in 3-D.

#include "sim/trajectory.hpp"

#include <span>
#include <string>

namespace strider::app {

// One episode as the viewer shows it.
struct ViewedEpisode {
    std::string label; // e.g. "champion of runs/quick.h5"
    sim::Trajectory trajectory;
    std::string result_json; // the episode's result (episode_json), or "" when unknown
};

// The page for `episodes` (one, or two side by side): the viewer's HTML and script with
// `three_js` (three.js itself) inlined and the trajectories embedded as a JSON block
// (<script type="application/json" id="strider-data">, arrays as base64 float32).
std::string viewer_page(std::span<const ViewedEpisode> episodes, const std::string& three_js,
                        const std::string& title);

namespace detail {
extern const char* const viewer_html; // src/app/viewer/viewer.html
extern const char* const viewer_js;   // src/app/viewer/viewer.js
} // namespace detail

} // namespace strider::app
