// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// The paper's two register layouts, their extensions, their checks, and loading before a run.

#include "lgp/register_layout.hpp"

#include "lgp/errors.hpp"

#include <algorithm>
#include <array>
#include <string>
#include <utility>

namespace strider::lgp {

std::string register_name(int r) {
    // Appending (rather than "r" + ...) also avoids a false -Wrestrict in GCC 12.
    std::string name(1, 'r');
    name += std::to_string(r);
    return name;
}

std::string_view RegisterLayout::role(int r) const {
    if (io.contains(r)) {
        return "I/O";
    }
    if (calculation.contains(r)) {
        return "calculation";
    }
    if (constants.contains(r)) {
        return "constant";
    }
    if (sensors.contains(r)) {
        return "sensor";
    }
    return "unused";
}

std::string RegisterLayout::range_text(const RegisterRange& range) {
    if (range.size() == 0) {
        return "none";
    }
    if (range.size() == 1) {
        return register_name(range.first);
    }
    return register_name(range.first) + "–" + register_name(range.last);
}

const RegisterLayout& ode_layout() {
    static const RegisterLayout layout = [] {
        RegisterLayout l;
        l.name = "ode";
        l.count = 67;
        l.io = {1, 26};
        l.calculation = {27, 52};
        l.constants = {53, 55};
        l.constant_values = {0.001, 0.01, 0.1}; // C1, C2, C3 of Table 2
        l.sensors = {56, 67};
        l.outputs = {27, 52}; // ε(x) of these becomes the motor signals in r1–r26
        l.calculation_load = CalculationLoad::copy_io;
        return l;
    }();
    return layout;
}

const RegisterLayout& evodyn_layout() {
    static const RegisterLayout layout = [] {
        RegisterLayout l;
        l.name = "evodyn";
        l.count = 70;
        l.io = {1, 14};
        l.calculation = {15, 59};
        l.constants = {60, 62};
        l.constant_values = {0.1, 0.01, 0.001};
        l.sensors = {63, 70};
        l.outputs = {15, 56}; // rates of A (r15–r28), k (r29–r42), δ (r43–r56)
        l.calculation_load = CalculationLoad::zero;
        return l;
    }();
    return layout;
}

namespace {

// `base` with `extra` sensor registers after its last one, named `name`.
RegisterLayout extended(const RegisterLayout& base, std::string name, int extra) {
    RegisterLayout l = base;
    l.name = std::move(name);
    l.count += extra;
    l.sensors.last = l.count;
    return l;
}

// Every ode combination, index = touch + 2·tilt + 4·clock; built once.
const std::array<RegisterLayout, 8>& ode_layouts() {
    static const std::array<RegisterLayout, 8> layouts = [] {
        std::array<RegisterLayout, 8> all;
        for (int k = 0; k < 8; ++k) {
            const bool touch = (k & 1) != 0, tilt = (k & 2) != 0, clock = (k & 4) != 0;
            all[static_cast<std::size_t>(k)] =
                extended(ode_layout(),
                         std::string("ode") + (touch ? "+touch" : "") + (tilt ? "+tilt" : "") +
                             (clock ? "+clock" : ""),
                         (touch ? touch_registers : 0) + (tilt ? tilt_registers : 0) +
                             (clock ? clock_registers : 0));
        }
        return all;
    }();
    return layouts;
}

// Every evodyn combination, index = tilt + 2·clock; built once.
const std::array<RegisterLayout, 4>& evodyn_layouts() {
    static const std::array<RegisterLayout, 4> layouts = [] {
        std::array<RegisterLayout, 4> all;
        for (int k = 0; k < 4; ++k) {
            const bool tilt = (k & 1) != 0, clock = (k & 2) != 0;
            all[static_cast<std::size_t>(k)] =
                extended(evodyn_layout(),
                         std::string("evodyn") + (tilt ? "+tilt" : "") + (clock ? "+clock" : ""),
                         (tilt ? tilt_registers : 0) + (clock ? clock_registers : 0));
        }
        return all;
    }();
    return layouts;
}

} // namespace

const RegisterLayout& ode_layout_with(OdeExtensions e) {
    if (!e.touch && !e.tilt && !e.clock) {
        return ode_layout();
    }
    return ode_layouts()[static_cast<std::size_t>((e.touch ? 1 : 0) + (e.tilt ? 2 : 0) +
                                                  (e.clock ? 4 : 0))];
}

const RegisterLayout& evodyn_layout_with(EvoDynExtensions e) {
    if (!e.tilt && !e.clock) {
        return evodyn_layout();
    }
    return evodyn_layouts()[static_cast<std::size_t>((e.tilt ? 1 : 0) + (e.clock ? 2 : 0))];
}

std::vector<std::string> layout_names() {
    std::vector<std::string> names = {"ode", "evodyn"};
    for (std::size_t k = 1; k < ode_layouts().size(); ++k) {
        names.push_back(ode_layouts()[k].name);
    }
    for (std::size_t k = 1; k < evodyn_layouts().size(); ++k) {
        names.push_back(evodyn_layouts()[k].name);
    }
    return names;
}

std::string layout_choices() {
    return "ode, evodyn, ode with +touch, +tilt, +clock, or evodyn with +tilt, +clock (in that "
           "order)";
}

const RegisterLayout& layout_by_name(std::string_view name) {
    if (name == "ode") {
        return ode_layout();
    }
    if (name == "evodyn") {
        return evodyn_layout();
    }
    for (const RegisterLayout& layout : ode_layouts()) {
        if (layout.name == name) {
            return layout;
        }
    }
    for (const RegisterLayout& layout : evodyn_layouts()) {
        if (layout.name == name) {
            return layout;
        }
    }
    throw LayoutError("unknown layout '" + std::string(name) + "' (layouts: " + layout_choices() +
                      ")");
}

void validate_layout(const RegisterLayout& layout) {
    const auto fail = [&](const std::string& what) {
        throw LayoutError("layout " + layout.name + ": " + what);
    };
    if (layout.count < 1 || layout.count > 255) {
        fail("register count " + std::to_string(layout.count) + " outside 1…255");
    }
    const std::array<std::pair<const char*, RegisterRange>, 4> roles = {{
        {"I/O", layout.io},
        {"calculation", layout.calculation},
        {"constant", layout.constants},
        {"sensor", layout.sensors},
    }};
    for (const auto& [name, range] : roles) {
        if (range.size() > 0 && (range.first < 1 || range.last > layout.count)) {
            fail(std::string(name) + " registers " + RegisterLayout::range_text(range) +
                 " outside r1–" + register_name(layout.count));
        }
    }
    for (std::size_t i = 0; i < roles.size(); ++i) {
        for (std::size_t j = i + 1; j < roles.size(); ++j) {
            const RegisterRange& a = roles[i].second;
            const RegisterRange& b = roles[j].second;
            if (a.size() > 0 && b.size() > 0 && a.first <= b.last && b.first <= a.last) {
                fail(std::string(roles[i].first) + " and " + roles[j].first + " registers overlap");
            }
        }
    }
    if (layout.calculation.size() == 0) {
        fail("no calculation registers: a program could write nothing");
    }
    if (static_cast<int>(layout.constant_values.size()) != layout.constants.size()) {
        fail(std::to_string(layout.constant_values.size()) + " constant values for " +
             std::to_string(layout.constants.size()) + " constant registers");
    }
    if (layout.outputs.size() > 0 &&
        (layout.outputs.first < 1 || layout.outputs.last > layout.count)) {
        fail("output registers outside r1–" + register_name(layout.count));
    }
    if (layout.calculation_load == CalculationLoad::copy_io &&
        layout.calculation.size() < layout.io.size()) {
        fail("copy_io needs at least as many calculation as I/O registers");
    }
}

void load_registers(const RegisterLayout& layout, std::span<double> registers) {
    // Constants: read-only in a run, so writing them again is only needed once,
    // but it is cheap and keeps a reused register file safe.
    std::copy(layout.constant_values.begin(), layout.constant_values.end(),
              registers.begin() + (layout.constants.first - 1));
    double* calculation = registers.data() + (layout.calculation.first - 1);
    switch (layout.calculation_load) {
    case CalculationLoad::zero:
        std::fill_n(calculation, layout.calculation.size(), 0.0);
        break;
    case CalculationLoad::copy_io: {
        // ODE mode: the joint angles in r1–r26 also go to r27–r52 (§3.1.2, step 1).
        const double* io = registers.data() + (layout.io.first - 1);
        std::copy_n(io, layout.io.size(), calculation);
        std::fill(calculation + layout.io.size(), calculation + layout.calculation.size(), 0.0);
        break;
    }
    }
}

} // namespace strider::lgp
