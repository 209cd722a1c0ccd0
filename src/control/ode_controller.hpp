// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// The paper's ODE-mode control loop (§3.1.2, Fig. 4): joint angles and sensors into
// the registers, the program run by the VRM, ε of r27–r52 into r1–r26, motor directions out.

#include "control/episode_config.hpp"
#include "control/sagittal_mirror.hpp"
#include "lgp/register_layout.hpp"
#include "lgp/vrm.hpp"
#include "sim/robot.hpp"

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace strider::control {

// The register layout of ODE-mode programs under `config`: the paper's ode layout, or,
// with sensors.touch, sensors.tilt or sensors.clock_period_s, the ode layout with those
// sensor registers after r67 (lgp::ode_layout_with).
const lgp::RegisterLayout& ode_layout_for(const EpisodeConfig& config);

class OdeController {
public:
    // `program` must be decoded for `layout` (ode_layout_for(config)); the robot needs
    // one DOF per I/O register. config.control sets the loop; with control.symmetry =
    // "mirrored" config.sensors says which sensor channels the mirror reflects.
    OdeController(const lgp::DecodedProgram& program, const lgp::RegisterLayout& layout,
                  const EpisodeConfig& config, std::size_t dofs);

    // One update, every K steps: (1) the joint angles go to r1–r26 and, by the
    // layout's load, to r27–r52; the constants to r53–r55; the filtered sensors to
    // r56–r67 (and the extensions' after them); (2) the VRM runs the program; (3) ε(r27…r52) goes
    // to r1…r26; (4) each motor is set to drive at signal × motor_speed with at most τ_max, until
    // the next update.
    void update(sim::Robot& robot, std::span<const double> sensors);
    // Steps (1)–(3) of update() on given inputs, one angle per DOF: the motor signals
    // the program sets, as update() would for a robot at these angles. update() is
    // angles read, compute(), drive_motors(); replaying a recorded episode's inputs
    // through compute() gives a program's signals without the physics.
    // With control.symmetry = "mirrored", steps (1)–(3) run twice, on the inputs and on
    // their mirror image: the left side's signals are the first run's, the right side's
    // the mirror image of the second run's left side, and each trunk DOF's the sign of
    // the sum of both runs' (0 where they disagree). A mirrored input then gives the
    // mirrored signals, the clock half a period on.
    std::span<const std::int8_t> compute(std::span<const double> angles,
                                         std::span<const double> sensors);

    std::span<const std::int8_t> signals() const { return signals_; }
    std::span<const double> angles() const { return angles_; }       // update()'s last reading
    std::span<const double> registers() const { return registers_; } // the first run's

private:
    // Steps (1)–(3) once: inputs into `registers`, the program, ε into `signals`.
    void run_program(std::span<const double> angles, std::span<const double> sensors,
                     std::vector<double>& registers, std::span<std::int8_t> signals) const;

    // The second run of control.symmetry = "mirrored": its inputs and outputs.
    struct MirroredRun {
        SagittalMirror mirror;
        std::vector<double> registers;
        std::vector<double> angles, sensors;
        std::vector<std::int8_t> signals, reflected;
    };

    const lgp::DecodedProgram& program_;
    const lgp::RegisterLayout& layout_;
    ControlConfig config_;
    std::vector<double> registers_;
    std::vector<std::int8_t> signals_;
    std::vector<double> angles_; // update()'s reading of the robot
    std::optional<MirroredRun> mirrored_;
};

// Sets every motor of the robot from a vector of directions (also used open loop).
void drive_motors(sim::Robot& robot, std::span<const std::int8_t> signals,
                  const ControlConfig& config);

} // namespace strider::control
