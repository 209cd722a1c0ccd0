// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// Fitness, summed one step at a time: the paper's Eq. 5 (distance of the feet along
// the initial heading, summed over steps) and Eq. 8 (the same with a sideways penalty),
// and beside them a gated speed fitness that pays forward progress only while the
// robot is upright.

#include "sim/robot.hpp"
#include "sim/termination.hpp"

#include <ode/ode.h>

#include <array>
#include <cstdint>
#include <deque>
#include <utility>

namespace strider::sim {

enum class FitnessFunction {
    eq5, // F = Σ_t (x_R + x_L)
    eq8, // F = Σ_t (x_R + x_L − |y_R − y_R⁰| − |y_L − y_L⁰|)
    // (with GatedSpeed::slide_penalty w > 0, Eq. 5 and Eq. 8 read each foot's x less w
    // times how far along x it has moved while on the ground, or in a flight that has
    // not risen GatedSpeed::min_foot_lift_m: see FitnessMeter::step)
    // F = Σ_t clamp(Δx_CoM, −v·dt, v·dt) over the steps in which the robot is upright
    // (see GatedSpeed): metres gained upright, each step's gain capped at the target
    // speed, less w times the feet's sliding on the ground
    gated_speed,
};

// The gated speed fitness's settings (fitness.* keys). Upright: the torso's up axis
// within max_tilt_rad of the vertical and the head (a model without one: the torso)
// at least min_head_share of its start height.
struct GatedSpeed {
    double target_speed_mps = 0.3; // v: a step's gain counts up to v·dt, m/s
    double max_tilt_rad = 0.35;    // about 20°
    double min_head_share = 0.85;
    // w: each step, w times the horizontal distance each foot on the ground moved is
    // taken off, upright or not (shuffling and sliding feet, which a harness makes easy).
    // Under Eq. 5 and Eq. 8 (which sum positions, not gains) w instead takes w times a
    // foot's summed slide along x off the x that foot counts with: at w = 1 a foot is
    // credited only with how far it moved in the air, so a step pays and a slide does not.
    double slide_penalty = 0.0;
    // h: with w > 0, a foot's flight (from leaving the ground to touching it again) is
    // credited only once the foot's centre has risen at least h above its start height;
    // a lower flight is charged at its touchdown as a slide (a skim, which contacts alone
    // would take for a step). 0: every flight is credited. FootLiftMeter::lift_m (2 cm)
    // is the height at which a lift counts as a step.
    double min_foot_lift_m = 0.0;
    // With w > 0 and h > 0: a flight that has risen p < h is credited p/h of its gain instead of
    // none (and charged as a slide for the rest), so a foot lifted 1 cm and set down ahead
    // earns half of a step's pay: a gradient from standing to stepping that the all-or-
    // nothing h leaves flat. A flight that rises h is credited in full either way.
    bool graded_lift = false;
    // With w > 0 under Eq. 5 and Eq. 8: a flight's gain is credited only at its touchdown
    // (once it has risen h), so a foot in the air counts where it left the ground and each
    // foot is read where it last stood. A kick still in the air at T earns nothing of it.
    bool credit_on_touchdown = false;
    // L: a step's gain is banked only once the robot has stayed upright for L seconds
    // after it, and dropped if it leaves the gate before; gains not yet banked when the
    // episode ends never count (0: every gain at once). A lunge, and one begun just
    // before T, then earns nothing of its forward fall.
    double bank_after_s = 0.0;
    // s: the share of a positive F that an episode ended by a fall forfeits (0: none, 1:
    // a fall scores at most 0). Read once, when the episode ends (FitnessMeter::
    // final_value), so Eq. 2 and the recorded F(t) see the sum as it grows. A lunge
    // then keeps only (1 − s) of what it earned before it fell; negative sums stand.
    double fall_forfeit = 0.0;
    // g: an episode that reaches T runs g seconds more, unscored, with its controller on;
    // a fall then (sim::is_fall, or a blow-up) forfeits as a fall before T does. A move
    // begun just before T (a kick, a step that cannot be held) must then stand g seconds
    // as any other, since a fall after T is otherwise never seen. 0: none.
    double fall_watch_s = 0.0;
    // Whether an episode cut off by §3.2.3's additional criteria (sim::is_cutoff: the
    // lateral deviation, a long first step) forfeits as a fall does, before T or in the
    // watch. Without it a cut-off keeps its F, and under a forfeit a runner that veers
    // away and is stopped outranks every fall.
    bool cutoffs_forfeit = false;
    // Whether an episode that reaches its end (T, and the watch when fall_watch_s > 0)
    // forfeits as a fall unless it could stop there: unless its extrapolated centre of
    // mass lies inside the support polygon of its feet's ground contacts (sim/balance.hpp).
    // A move that will fall just after the last step watched (a kick at T, a step that
    // cannot be held) has its XCoM outside by then; a robot standing on its feet inside.
    bool balanced_end = false;
};

// Accumulates F from the robot's state after each step (world frame; the robot starts
// facing +x, so x is the initial heading).
class FitnessMeter {
public:
    // Reads the start state: the feet's y⁰ (Eq. 8), the head's height and the centre of
    // mass (the gated speed).
    FitnessMeter(FitnessFunction function, const GatedSpeed& gate, const Robot& robot, double dt);

    // `on_ground`: whether the left and the right foot touch the ground in this step
    // (read only when needs_contacts()).
    void step(const Robot& robot, const std::array<bool, 2>& on_ground);
    bool needs_contacts() const { return slide_penalty_ > 0.0; }

    // F(i): the sum over the steps so far (Eq. 2 reads it at every step).
    double value() const { return value_; }
    // F as the episode's result: value(), less the share GatedSpeed::fall_forfeit of it
    // when the episode ended by a fall and F > 0.
    double final_value(bool fell) const {
        return fell && value_ > 0.0 ? (1.0 - fall_forfeit_) * value_ : value_;
    }
    // Whether an episode ended by `t` forfeits: a fall (sim::is_fall), or a cut-off
    // (sim::is_cutoff) under GatedSpeed::cutoffs_forfeit.
    bool forfeits(Termination t) const { return is_fall(t) || (cutoffs_forfeit_ && is_cutoff(t)); }

private:
    bool upright() const;
    // Adds this step's slides of the feet on the ground (and of a flight that touched
    // down without rising h) to slid_x_ and returns their summed horizontal length, m;
    // then remembers where the feet are.
    double track_slides(const dReal* left, const dReal* right,
                        const std::array<bool, 2>& on_ground);
    // The x a foot is charged for under Eq. 5 and Eq. 8: its slides and, until it has
    // risen h (or, crediting on touchdown, until it has landed), its flight's (graded:
    // the share of it not yet credited). A flight credited in full adds nothing, not
    // even 0 × its x, so that the sums keep their bits without the graded key.
    double charged_x(std::size_t side) const {
        const double credited = credit_on_touchdown_ ? 0.0 : credited_share(flight_[side]);
        return credited >= 1.0 ? slid_x_[side] : slid_x_[side] + (1.0 - credited) * flight_[side].x;
    }

    FitnessFunction function_;
    dBodyID left_;
    dBodyID right_;
    dBodyID torso_;
    dBodyID head_; // the torso when the model has no head
    double left_y0_;
    double right_y0_;
    double max_gain_;         // v·dt, m
    double min_up_z_;         // cos(max_tilt_rad): the torso's up axis's least z component
    double min_head_z_;       // m
    double last_com_x_;       // m
    double slide_penalty_;    // w (every fitness function)
    std::int64_t bank_steps_; // L / dt, rounded (0: no banking)
    std::int64_t steps_ = 0;
    std::deque<std::pair<std::int64_t, double>> pending_; // (step, gain) not yet banked
    std::array<std::array<double, 2>, 2> last_feet_xy_{}; // left, right; m
    std::array<double, 2> slid_x_{}; // left, right: summed x moved on the ground, m (Eq. 5/8)
    // A foot's flight so far (or the next one, while it is on the ground): x moved and
    // horizontal length, m, and the most it has risen above its start height, m.
    struct Flight {
        double x = 0.0;
        double length = 0.0;
        double rise = 0.0;
    };
    // The share of a flight's gain that is credited as a step: all of it once it has
    // risen h (always when h = 0), else none, or rise/h when graded.
    double credited_share(const Flight& flight) const {
        if (flight.rise >= min_foot_lift_m_) {
            return 1.0;
        }
        return graded_lift_ ? flight.rise / min_foot_lift_m_ : 0.0;
    }
    double min_foot_lift_m_; // h
    bool graded_lift_;
    double fall_forfeit_; // s
    bool credit_on_touchdown_;
    bool cutoffs_forfeit_;
    std::array<double, 2> start_z_{}; // left, right: the feet's start heights, m
    std::array<Flight, 2> flight_{};  // left, right
    double value_ = 0.0;
};

} // namespace strider::sim
