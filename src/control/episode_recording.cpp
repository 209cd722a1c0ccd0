// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// A program replayed on a recorded episode's inputs, without the physics.

#include "control/episode_recording.hpp"

#include "control/ode_controller.hpp"

#include <algorithm>
#include <span>

namespace strider::control {

bool replays_alike(const lgp::DecodedProgram& program, const EpisodeConfig& config,
                   const EpisodeRecording& recording) {
    const lgp::RegisterLayout& layout = ode_layout_for(config);
    const std::size_t width = recording.angles + recording.sensors;
    const std::size_t updates = recording.updates();
    if (updates == 0 || recording.angles != static_cast<std::size_t>(layout.io.size()) ||
        recording.inputs.size() != updates * width) {
        return false; // not a whole recording of this layout: nothing can be said
    }
    OdeController controller(program, layout, config, recording.angles);
    for (std::size_t u = 0; u < updates; ++u) {
        const std::span<const double> in(recording.inputs.data() + u * width, width);
        const std::span<const std::int8_t> out =
            controller.compute(in.first(recording.angles), in.subspan(recording.angles));
        if (!std::ranges::equal(
                out,
                std::span(recording.signals).subspan(u * recording.angles, recording.angles))) {
            return false;
        }
    }
    return true;
}

} // namespace strider::control
