// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Fitness meters on robots moved by hand: Eq. 5 and Eq. 8 sum the feet, the gated
// speed fitness pays the centre of mass's capped gain only while the robot is upright.

#include "sim/biped14.hpp"
#include "sim/fitness.hpp"
#include "sim/humanoid26.hpp"
#include "sim/world.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace strider::sim {
namespace {

constexpr double dt = 0.009; // Table 2

// Moves every body of the robot by (dx, dy, dz): the robot keeps its pose.
void shift(Robot& robot, double dx, double dy = 0.0, double dz = 0.0) {
    for (const Body& b : robot.bodies) {
        const dReal* p = dBodyGetPosition(b.id);
        dBodySetPosition(b.id, p[0] + dx, p[1] + dy, p[2] + dz);
    }
}

// Tilts the torso body alone forward by `angle` about the y axis (only its rotation
// is read by the gate).
void tilt_torso(Robot& robot, double angle) {
    dMatrix3 r;
    dRFromAxisAndAngle(r, 0.0, 1.0, 0.0, angle);
    dBodySetRotation(robot.body(Role::torso).id, r);
}

double x_of(const Robot& robot, Role role) {
    return dBodyGetPosition(robot.body(role).id)[0];
}

TEST(Fitness, Equation5SumsTheFeetsXOverTheSteps) {
    const WorldConfig config;
    World world(config);
    Robot robot = build_humanoid26(world);
    FitnessMeter meter(FitnessFunction::eq5, GatedSpeed{}, robot, dt);
    double expected = 0.0;
    for (int step = 0; step < 5; ++step) {
        shift(robot, 0.1, 0.03);
        meter.step(robot, {});
        expected += x_of(robot, Role::right_foot) + x_of(robot, Role::left_foot);
    }
    EXPECT_DOUBLE_EQ(meter.value(), expected);
    EXPECT_GT(expected, 0.0);
}

TEST(Fitness, Equation8SubtractsEachFootsSidewaysDrift) {
    const WorldConfig config;
    World world(config);
    Robot robot = build_humanoid26(world);
    FitnessMeter eq5(FitnessFunction::eq5, GatedSpeed{}, robot, dt);
    FitnessMeter eq8(FitnessFunction::eq8, GatedSpeed{}, robot, dt);
    shift(robot, 0.2, -0.05);
    eq5.step(robot, {});
    eq8.step(robot, {});
    EXPECT_NEAR(eq5.value() - eq8.value(), 2 * 0.05, 1e-12);
}

TEST(Fitness, GatedSpeedPaysTheCentreOfMassGainCappedAtTheTargetSpeed) {
    const WorldConfig config;
    World world(config);
    Robot robot = build_humanoid26(world);
    const GatedSpeed gate; // v = 0.3 m/s: a step counts up to 2.7 mm
    FitnessMeter meter(FitnessFunction::gated_speed, gate, robot, dt);
    const double cap = gate.target_speed_mps * dt;

    shift(robot, 0.001); // below the cap: the gain itself
    meter.step(robot, {});
    EXPECT_NEAR(meter.value(), 0.001, 1e-12);
    shift(robot, 0.05); // a lunge: only v·dt of it
    meter.step(robot, {});
    EXPECT_NEAR(meter.value(), 0.001 + cap, 1e-12);
    shift(robot, -0.05); // backwards costs, capped alike
    meter.step(robot, {});
    EXPECT_NEAR(meter.value(), 0.001, 1e-12);
    shift(robot, 0.0, 0.3); // sideways is no gain
    meter.step(robot, {});
    EXPECT_NEAR(meter.value(), 0.001, 1e-12);
    meter.step(robot, {}); // standing still: nothing
    EXPECT_NEAR(meter.value(), 0.001, 1e-12);
}

TEST(Fitness, GatedSpeedPaysNothingWhileTheTorsoIsTiltedPastTheGate) {
    const WorldConfig config;
    World world(config);
    Robot robot = build_humanoid26(world);
    GatedSpeed gate;
    gate.max_tilt_rad = 0.35;
    FitnessMeter meter(FitnessFunction::gated_speed, gate, robot, dt);

    tilt_torso(robot, 0.34);
    shift(robot, 0.002);
    meter.step(robot, {});
    EXPECT_NEAR(meter.value(), 0.002, 1e-12); // inside the gate
    tilt_torso(robot, -0.36);
    shift(robot, 0.002);
    meter.step(robot, {});
    EXPECT_NEAR(meter.value(), 0.002, 1e-12); // leaning back past it
    tilt_torso(robot, 0.36);
    shift(robot, 0.002);
    meter.step(robot, {});
    EXPECT_NEAR(meter.value(), 0.002, 1e-12); // forward past it
    // Upright again: the gain counts from the last step, not from where the gate closed.
    tilt_torso(robot, 0.0);
    shift(robot, 0.001);
    meter.step(robot, {});
    EXPECT_NEAR(meter.value(), 0.003, 1e-12);
}

TEST(Fitness, BankedGatedSpeedCountsAGainOnlyAfterLSecondsUpright) {
    const WorldConfig config;
    World world(config);
    Robot robot = build_humanoid26(world);
    GatedSpeed gate;
    gate.bank_after_s = 5 * dt; // L: five steps
    FitnessMeter banked(FitnessFunction::gated_speed, gate, robot, dt);
    FitnessMeter at_once(FitnessFunction::gated_speed, GatedSpeed{}, robot, dt);
    for (int step = 1; step <= 8; ++step) {
        shift(robot, 0.001);
        banked.step(robot, {});
        at_once.step(robot, {});
        // Step s's gain is banked at step s + 5, upright all along.
        EXPECT_NEAR(banked.value(), 0.001 * std::max(0, step - 5), 1e-12) << step;
    }
    EXPECT_NEAR(at_once.value(), 0.008, 1e-12);
    // Out of the gate: the five gains not yet banked (steps 4–8) are dropped; the three
    // banked stay.
    tilt_torso(robot, 0.5);
    shift(robot, 0.001);
    banked.step(robot, {});
    EXPECT_NEAR(banked.value(), 0.003, 1e-12);
    tilt_torso(robot, 0.0);
    for (int step = 0; step < 20; ++step) {
        banked.step(robot, {}); // standing still: nothing left to bank
    }
    EXPECT_NEAR(banked.value(), 0.003, 1e-12);
}

// Lowers the whole robot by 9 %, then 11 %, of the height of `role`'s body with a gate
// of 90 %: the first step's gain counts, the second's does not.
void expect_height_gate(Robot& robot, Role role) {
    GatedSpeed gate;
    gate.min_head_share = 0.9;
    const double z = dBodyGetPosition(robot.body(role).id)[2];
    FitnessMeter meter(FitnessFunction::gated_speed, gate, robot, dt);
    shift(robot, 0.002, 0.0, -0.09 * z); // a crouch of 9 %: still upright
    meter.step(robot, {});
    EXPECT_NEAR(meter.value(), 0.002, 1e-12);
    shift(robot, 0.002, 0.0, -0.02 * z); // 11 % down: not
    meter.step(robot, {});
    EXPECT_NEAR(meter.value(), 0.002, 1e-12);
}

TEST(Fitness, GatedSpeedPaysNothingWhileTheHeadIsBelowItsShareOfItsStartHeight) {
    const WorldConfig config;
    World world(config);
    Robot robot = build_humanoid26(world);
    expect_height_gate(robot, Role::head);
}

TEST(Fitness, GatedSpeedReadsTheTorsosHeightOnAModelWithoutAHead) {
    const WorldConfig config;
    World world(config);
    Robot robot = build_biped14(world);
    expect_height_gate(robot, Role::torso);
}

TEST(Fitness, GatedSpeedTakesOffTheSlidingOfFeetOnTheGround) {
    const WorldConfig config;
    World world(config);
    Robot robot = build_humanoid26(world);
    GatedSpeed gate;
    gate.slide_penalty = 2.0;
    FitnessMeter meter(FitnessFunction::gated_speed, gate, robot, dt);
    EXPECT_TRUE(meter.needs_contacts());
    shift(robot, 0.001, 0.0005); // both feet slide 1.118 mm: the shuffle loses
    meter.step(robot, {true, true});
    const double slid = std::hypot(0.001, 0.0005);
    EXPECT_NEAR(meter.value(), 0.001 - 2.0 * 2.0 * slid, 1e-12);
    shift(robot, 0.001); // only the left foot on the ground: it alone is charged
    meter.step(robot, {true, false});
    EXPECT_NEAR(meter.value(), 0.002 - 4.0 * slid - 2.0 * 0.001, 1e-12);
    shift(robot, 0.001); // both feet in the air: the gain alone
    meter.step(robot, {false, false});
    EXPECT_NEAR(meter.value(), 0.003 - 4.0 * slid - 2.0 * 0.001, 1e-12);
    // A meter without the penalty needs no contacts.
    EXPECT_FALSE(
        FitnessMeter(FitnessFunction::gated_speed, GatedSpeed{}, robot, dt).needs_contacts());
    EXPECT_FALSE(FitnessMeter(FitnessFunction::eq8, GatedSpeed{}, robot, dt).needs_contacts());
}

// Moves one foot body alone by (dx, dy).
void shift_foot(Robot& robot, Role foot, double dx, double dy = 0.0, double dz = 0.0) {
    const dBodyID id = robot.body(foot).id;
    const dReal* p = dBodyGetPosition(id);
    dBodySetPosition(id, p[0] + dx, p[1] + dy, p[2] + dz);
}

// A standing biped14 and its feet's start x, for the slide tests.
struct StandingBiped {
    StandingBiped()
        : world(config), robot(build_biped14(world)), xl(x_of(robot, Role::left_foot)),
          xr(x_of(robot, Role::right_foot)) {}
    WorldConfig config;
    World world;
    Robot robot;
    double xl;
    double xr;
};

GatedSpeed slide_charge(double w, double h = 0.0) {
    GatedSpeed gate;
    gate.slide_penalty = w;
    gate.min_foot_lift_m = h;
    return gate;
}

TEST(Fitness, Equation8WithASlidePenaltyCreditsAFootOnlyWithWhatItGainedInTheAir) {
    StandingBiped b;
    Robot& robot = b.robot;
    const double xl = b.xl;
    const double xr = b.xr;
    GatedSpeed gate = slide_charge(1.0);
    FitnessMeter meter(FitnessFunction::eq8, gate, robot, dt);
    FitnessMeter printed(FitnessFunction::eq8, GatedSpeed{}, robot, dt);
    EXPECT_TRUE(meter.needs_contacts());
    // Step 1: the left foot steps 0.2 m in the air; step 2: the right foot slides
    // 0.1 m forward and 0.01 m sideways on the ground; step 3: both stand.
    shift_foot(robot, Role::left_foot, 0.2);
    meter.step(robot, {false, true});
    printed.step(robot, {false, true});
    shift_foot(robot, Role::right_foot, 0.1, 0.01);
    meter.step(robot, {true, true});
    printed.step(robot, {true, true});
    meter.step(robot, {true, true});
    printed.step(robot, {true, true});
    // The step counts in all three sums, the slide in none; the sideways drift is
    // Eq. 8's own term either way.
    const double expected = 3.0 * (xl + 0.2) + 3.0 * xr - 2.0 * 0.01;
    EXPECT_NEAR(meter.value(), expected, 1e-12);
    EXPECT_NEAR(printed.value(), expected + 2.0 * 0.1, 1e-12);
    // Half the penalty credits half the slide.
    gate.slide_penalty = 0.5;
    FitnessMeter half(FitnessFunction::eq5, gate, robot, dt);
    shift_foot(robot, Role::right_foot, 0.1);
    half.step(robot, {true, true});
    EXPECT_NEAR(half.value(), xl + 0.2 + xr + 0.2 - 0.05, 1e-12);
}

// A standing biped metered under Eq. 5 twice, stepped together: with `gate` and with
// the slide charge at h = 2 cm alone, for the keys that change how that charge credits.
struct BesideTheLiftCharge {
    explicit BesideTheLiftCharge(const GatedSpeed& gate)
        : with_key(FitnessFunction::eq5, gate, b.robot, dt),
          without(FitnessFunction::eq5, slide_charge(1.0, 0.02), b.robot, dt) {}
    void step(const std::array<bool, 2>& on_ground) {
        with_key.step(b.robot, on_ground);
        without.step(b.robot, on_ground);
    }
    StandingBiped b;
    FitnessMeter with_key;
    FitnessMeter without;
};

// fitness.credit_on_touchdown: a flight pays from its touchdown on, so each foot is
// read where it last stood; a kick still in the air at the end earns nothing.
TEST(Fitness, CreditOnTouchdownHoldsAFlightsGainUntilTheFootLands) {
    GatedSpeed gate = slide_charge(1.0, 0.02);
    gate.credit_on_touchdown = true;
    BesideTheLiftCharge t(gate);
    Robot& robot = t.b.robot;
    const double xl = t.b.xl;
    const double xr = t.b.xr;
    const FitnessMeter& meter = t.with_key;
    const FitnessMeter& in_the_air = t.without;
    const auto step = [&](const std::array<bool, 2>& on_ground) { t.step(on_ground); };
    // A step: the right foot rises 3 cm and moves 0.15 m in the air, then lands, moving
    // 0.05 m more on the ground (a slide). Once it has cleared h the flight is credited
    // without the key; with it, only from the touchdown.
    shift_foot(robot, Role::right_foot, 0.05, 0.0, 0.01);
    step({true, false});
    shift_foot(robot, Role::right_foot, 0.1, 0.0, 0.02);
    step({true, false});
    EXPECT_NEAR(meter.value(), 2.0 * (xl + xr), 1e-12);
    EXPECT_NEAR(in_the_air.value(), 2.0 * (xl + xr) + 0.15, 1e-12);
    shift_foot(robot, Role::right_foot, 0.05, 0.0, -0.03);
    step({true, true});
    EXPECT_NEAR(meter.value(), 3.0 * (xl + xr) + 0.15, 1e-12);
    EXPECT_NEAR(in_the_air.value(), 3.0 * (xl + xr) + 2.0 * 0.15, 1e-12);
    // A kick at the end: the left foot rises 5 cm and swings 0.3 m forward, still in the
    // air when the episode ends.
    shift_foot(robot, Role::left_foot, 0.3, 0.0, 0.05);
    step({false, true});
    EXPECT_NEAR(meter.value(), 4.0 * (xl + xr) + 2.0 * 0.15, 1e-12);
    EXPECT_NEAR(in_the_air.value(), 4.0 * (xl + xr) + 3.0 * 0.15 + 0.3, 1e-12);
}

TEST(Fitness, AMinimumFootLiftChargesAFlightThatNeverRoseItAsASlide) {
    StandingBiped b;
    Robot& robot = b.robot;
    const double xl = b.xl;
    const double xr = b.xr;
    FitnessMeter meter(FitnessFunction::eq5, slide_charge(1.0, 0.02), robot, dt);
    // A skim: the left foot leaves the ground 1 cm up and moves 0.1 m, then lands. Until
    // it lands it is not credited; on landing it is charged as a slide.
    shift_foot(robot, Role::left_foot, 0.05, 0.0, 0.01);
    meter.step(robot, {false, true});
    EXPECT_NEAR(meter.value(), xl + xr, 1e-12);
    shift_foot(robot, Role::left_foot, 0.05, 0.0, -0.01);
    meter.step(robot, {true, true});
    EXPECT_NEAR(meter.value(), 2.0 * (xl + xr), 1e-12);
    // A step: the right foot rises 3 cm and moves 0.15 m in the air, then 0.05 m more in
    // the step it lands (on the ground, so a slide). Below h its gain is held back; once
    // it has cleared h the whole flight counts.
    shift_foot(robot, Role::right_foot, 0.05, 0.0, 0.01);
    meter.step(robot, {true, false});
    EXPECT_NEAR(meter.value(), 3.0 * (xl + xr), 1e-12);
    shift_foot(robot, Role::right_foot, 0.1, 0.0, 0.02);
    meter.step(robot, {true, false});
    EXPECT_NEAR(meter.value(), 4.0 * (xl + xr) + 0.15, 1e-12);
    shift_foot(robot, Role::right_foot, 0.05, 0.0, -0.03);
    meter.step(robot, {true, true});
    EXPECT_NEAR(meter.value(), 5.0 * (xl + xr) + 2.0 * 0.15, 1e-12);
    // Without h the skim would have paid: the same moves, each flight credited.
    StandingBiped again;
    FitnessMeter any_flight(FitnessFunction::eq5, slide_charge(1.0), again.robot, dt);
    shift_foot(again.robot, Role::left_foot, 0.05, 0.0, 0.01);
    any_flight.step(again.robot, {false, true});
    EXPECT_NEAR(any_flight.value(), xl + xr + 0.05, 1e-12);
}

// fitness.graded_lift: a flight that rose p < h is credited p/h of its gain, so a low
// lift set down ahead earns part of a step's pay; one that rises h earns all of it.
TEST(Fitness, AGradedLiftCreditsALowFlightInProportionToItsRise) {
    GatedSpeed gate = slide_charge(1.0, 0.02);
    gate.graded_lift = true;
    BesideTheLiftCharge t(gate);
    Robot& robot = t.b.robot;
    const double xl = t.b.xl;
    const double xr = t.b.xr;
    const FitnessMeter& graded = t.with_key;
    const FitnessMeter& all_or_nothing = t.without;
    const auto step = [&](const std::array<bool, 2>& on_ground) { t.step(on_ground); };
    // The left foot rises 5 mm (a quarter of h) and moves 0.08 m in the air, then lands:
    // a quarter of the flight is credited, in the air and after the touchdown.
    shift_foot(robot, Role::left_foot, 0.08, 0.0, 0.005);
    step({false, true});
    EXPECT_NEAR(graded.value(), xl + xr + 0.25 * 0.08, 1e-12);
    EXPECT_NEAR(all_or_nothing.value(), xl + xr, 1e-12);
    shift_foot(robot, Role::left_foot, 0.0, 0.0, -0.005);
    step({true, true});
    EXPECT_NEAR(graded.value(), 2.0 * (xl + xr) + 2.0 * 0.25 * 0.08, 1e-12);
    EXPECT_NEAR(all_or_nothing.value(), 2.0 * (xl + xr), 1e-12);
    // The right foot rises 1 cm, then 3 cm, moving 0.1 m: half is credited while it is
    // half way up, all of it once it has cleared h, and the rise it reached is kept.
    shift_foot(robot, Role::right_foot, 0.04, 0.0, 0.01);
    step({true, false});
    const double left_pay = 0.25 * 0.08;
    EXPECT_NEAR(graded.value(), 3.0 * (xl + xr) + 3.0 * left_pay + 0.5 * 0.04, 1e-12);
    shift_foot(robot, Role::right_foot, 0.06, 0.0, 0.02);
    step({true, false});
    EXPECT_NEAR(graded.value(), 4.0 * (xl + xr) + 4.0 * left_pay + 0.5 * 0.04 + 0.1, 1e-12);
    EXPECT_NEAR(all_or_nothing.value(), 4.0 * (xl + xr) + 0.1, 1e-12);
    shift_foot(robot, Role::right_foot, 0.0, 0.0, -0.025); // down through 1 cm: still all
    step({true, false});
    EXPECT_NEAR(graded.value(), 5.0 * (xl + xr) + 5.0 * left_pay + 0.5 * 0.04 + 2.0 * 0.1, 1e-12);
}

TEST(Fitness, GatedSpeedChargesASkimsLengthAtItsTouchdown) {
    StandingBiped b;
    Robot& robot = b.robot;
    FitnessMeter meter(FitnessFunction::gated_speed, slide_charge(1.0, 0.02), robot, dt);
    // The left foot skims 3 mm forward and 4 mm sideways, 1 cm up; the centre of mass
    // moves with it a little, within v·dt.
    shift_foot(robot, Role::left_foot, 0.003, 0.004, 0.01);
    meter.step(robot, {false, true});
    const double gain = meter.value(); // nothing charged in the air
    EXPECT_GT(gain, 0.0);
    shift_foot(robot, Role::left_foot, 0.0, 0.0, -0.01);
    meter.step(robot, {true, true});
    EXPECT_NEAR(meter.value(), gain - 0.005, 1e-12);
}

} // namespace
} // namespace strider::sim
