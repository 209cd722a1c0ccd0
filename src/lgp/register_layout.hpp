// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// A register layout as data: which registers are I/O, calculation, constant,
// sensor and output, the constants' values, and how a run starts.

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace strider::lgp {

// An inclusive range of the paper's 1-based register numbers; empty when last < first.
struct RegisterRange {
    int first = 1;
    int last = 0;

    constexpr int size() const { return last >= first ? last - first + 1 : 0; }
    constexpr bool contains(int r) const { return r >= first && r <= last; }
    friend bool operator==(const RegisterRange&, const RegisterRange&) = default;
};

// How calculation registers are loaded before each run of the program.
enum class CalculationLoad {
    zero,    // EvoDyn (§3.2.3): r15–r59 set to zero
    copy_io, // ODE (§3.1.2–3): r27–r52 receive the joint angles held in r1–r26
};

struct RegisterLayout {
    std::string name;
    int count = 0;                       // registers r1 … r<count>
    RegisterRange io;                    // fed by the robot (joint angles); read-only in a run
    RegisterRange calculation;           // the only registers a program writes
    RegisterRange constants;             // read-only, values below
    std::vector<double> constant_values; // one per constant register, in order
    RegisterRange sensors;               // read-only sensor inputs
    RegisterRange outputs;               // read by the controller after a run
    CalculationLoad calculation_load = CalculationLoad::zero;

    bool writable(int r) const { return calculation.contains(r); }
    // "I/O", "calculation", "constant", "sensor" or "unused", for messages and listings.
    std::string_view role(int r) const;
    // "r27–r52" style text for messages.
    static std::string range_text(const RegisterRange& range);
};

// The paper's name of a register: register_name(42) is "r42".
std::string register_name(int r);

// ODE mode, 67 registers (§3.1.3): r1–r26 I/O, r27–r52 calculation loaded with
// r1–r26, r53–r55 = 0.001, 0.01, 0.1, r56–r67 sensors; outputs r27–r52.
const RegisterLayout& ode_layout();
// EvoDyn mode, 70 registers (§3.2.3): r1–r14 joint angles, r15–r59 calculation
// zeroed, r60–r62 = 0.1, 0.01, 0.001, r63–r70 touch sensors; outputs r15–r56.
const RegisterLayout& evodyn_layout();

// ODE mode with the §5 extensions as sensor registers after r67, each group present
// only when asked for, in this order: touch (8: per foot heel-outer, heel-inner,
// toe-outer, toe-inner; left then right), tilt (4: torso forward and sideways, head
// forward and sideways), clock (2: sin φ, cos φ of a phase clock). r1–r67 are the
// ode layout's, so a program that reads none of the new registers behaves as it does
// under ode. Named "ode+touch", "ode+tilt+clock", …; no extension is ode_layout().
struct OdeExtensions {
    bool touch = false;
    bool tilt = false;
    bool clock = false;
};
inline constexpr int touch_registers = 8;
inline constexpr int tilt_registers = 4;
inline constexpr int clock_registers = 2;
const RegisterLayout& ode_layout_with(OdeExtensions extensions);

// EvoDyn mode with the §5 extensions as sensor registers after r70 (the 8 touch sensors
// are the paper's own, r63–r70): tilt (4: upper body forward and sideways, pelvis
// forward and sideways), clock (2: sin φ, cos φ), in this order. r1–r70 are the evodyn
// layout's, so a program that reads none of the new registers behaves as it does under
// evodyn. Named "evodyn+tilt", "evodyn+clock", "evodyn+tilt+clock"; no extension is
// evodyn_layout().
struct EvoDynExtensions {
    bool tilt = false;
    bool clock = false;
};
const RegisterLayout& evodyn_layout_with(EvoDynExtensions extensions);

// The built-in layouts by name ("ode", "evodyn", and the layouts with extensions,
// "ode+touch" … "ode+touch+tilt+clock", "evodyn+tilt" … "evodyn+tilt+clock"); throws
// LayoutError naming the choices.
const RegisterLayout& layout_by_name(std::string_view name);
std::vector<std::string> layout_names();
// The choices for messages: "ode, evodyn, ode with +touch, +tilt, +clock, or evodyn with
// +tilt, +clock (in that order)".
std::string layout_choices();

// Checks a (possibly user-made) layout for consistency; throws LayoutError.
// Ranges inside 1..count (count ≤ 255), role ranges disjoint, one value per
// constant, outputs inside 1..count, copy_io needs as many calculation as I/O registers.
void validate_layout(const RegisterLayout& layout);

// Prepares a register file (0-based, r1 at index 0) for one run: writes the
// constants and loads the calculation registers by the layout's rule. I/O and
// sensor registers are left as the caller set them.
void load_registers(const RegisterLayout& layout, std::span<double> registers);

} // namespace strider::lgp
