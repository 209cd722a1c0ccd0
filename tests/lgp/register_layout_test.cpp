// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// The paper's register layouts (§3.1.3, §3.2.3), their checks and loading before a run.

#include "lgp/errors.hpp"
#include "lgp/register_layout.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace strider::lgp {
namespace {

TEST(RegisterLayout, OdeModeHasThePapersSixtySevenRegisters) {
    const RegisterLayout& l = ode_layout();
    EXPECT_EQ(l.count, 67);
    EXPECT_EQ(l.io, (RegisterRange{1, 26}));
    EXPECT_EQ(l.calculation, (RegisterRange{27, 52}));
    EXPECT_EQ(l.constants, (RegisterRange{53, 55}));
    EXPECT_EQ(l.constant_values, (std::vector<double>{0.001, 0.01, 0.1}));
    EXPECT_EQ(l.sensors, (RegisterRange{56, 67}));
    EXPECT_EQ(l.outputs, (RegisterRange{27, 52}));
    EXPECT_EQ(l.calculation_load, CalculationLoad::copy_io);
    EXPECT_NO_THROW(validate_layout(l));
}

TEST(RegisterLayout, EvoDynModeHasThePapersSeventyRegisters) {
    const RegisterLayout& l = evodyn_layout();
    EXPECT_EQ(l.count, 70);
    EXPECT_EQ(l.io, (RegisterRange{1, 14}));
    EXPECT_EQ(l.calculation, (RegisterRange{15, 59}));
    EXPECT_EQ(l.constants, (RegisterRange{60, 62}));
    EXPECT_EQ(l.constant_values, (std::vector<double>{0.1, 0.01, 0.001}));
    EXPECT_EQ(l.sensors, (RegisterRange{63, 70}));
    EXPECT_EQ(l.outputs, (RegisterRange{15, 56})); // A r15–r28, k r29–r42, δ r43–r56
    EXPECT_EQ(l.calculation_load, CalculationLoad::zero);
    EXPECT_NO_THROW(validate_layout(l));
}

TEST(RegisterLayout, NamesEachRegistersRole) {
    const RegisterLayout& l = ode_layout();
    EXPECT_EQ(l.role(1), "I/O");
    EXPECT_EQ(l.role(26), "I/O");
    EXPECT_EQ(l.role(27), "calculation");
    EXPECT_EQ(l.role(55), "constant");
    EXPECT_EQ(l.role(56), "sensor");
    EXPECT_EQ(l.role(67), "sensor");
    EXPECT_EQ(l.role(68), "unused");
    EXPECT_TRUE(l.writable(52));
    EXPECT_FALSE(l.writable(53));
    EXPECT_FALSE(l.writable(26));
}

TEST(RegisterLayout, FindsBuiltInLayoutsByNameAndListsThemWhenUnknown) {
    EXPECT_EQ(&layout_by_name("ode"), &ode_layout());
    EXPECT_EQ(&layout_by_name("evodyn"), &evodyn_layout());
    try {
        layout_by_name("odee");
        FAIL() << "no error";
    } catch (const LayoutError& e) {
        EXPECT_STREQ(e.what(), "unknown layout 'odee' (layouts: ode, evodyn, ode with +touch, "
                               "+tilt, +clock, or evodyn with +tilt, +clock (in that order))");
    }
}

TEST(RegisterLayout, OdeExtensionsAddSensorRegistersAfterR67) {
    const RegisterLayout& ode = ode_layout();
    EXPECT_EQ(&ode_layout_with({}), &ode);
    const RegisterLayout& all = ode_layout_with({true, true, true});
    EXPECT_EQ(all.name, "ode+touch+tilt+clock");
    EXPECT_EQ(all.count, 67 + 8 + 4 + 2);
    EXPECT_EQ(all.sensors, (RegisterRange{56, 81}));
    // r1–r67 are the paper's: a program that reads no new register runs as under ode.
    EXPECT_EQ(all.io, ode.io);
    EXPECT_EQ(all.calculation, ode.calculation);
    EXPECT_EQ(all.constants, ode.constants);
    EXPECT_EQ(all.constant_values, ode.constant_values);
    EXPECT_EQ(all.outputs, ode.outputs);
    EXPECT_EQ(all.calculation_load, ode.calculation_load);
    EXPECT_EQ(layout_by_name("ode+clock").count, 69);
    EXPECT_EQ(layout_by_name("ode+tilt").sensors, (RegisterRange{56, 71}));
    EXPECT_EQ(&layout_by_name("ode+touch+clock"), &ode_layout_with({true, false, true}));
    const std::vector<std::string> names = layout_names();
    // ode, evodyn, the seven extended ode layouts and the three extended evodyn ones
    EXPECT_EQ(names.size(), 12u);
    for (const std::string& name : names) {
        EXPECT_EQ(layout_by_name(name).name, name);
        EXPECT_NO_THROW(validate_layout(layout_by_name(name))) << name;
    }
    EXPECT_THROW(layout_by_name("ode+tilt+touch"), LayoutError); // one order only
}

TEST(RegisterLayout, EvoDynExtensionsAddSensorRegistersAfterR70) {
    const RegisterLayout& evodyn = evodyn_layout();
    EXPECT_EQ(&evodyn_layout_with({}), &evodyn);
    const RegisterLayout& all = evodyn_layout_with({true, true});
    EXPECT_EQ(all.name, "evodyn+tilt+clock");
    EXPECT_EQ(all.count, 70 + 4 + 2);
    // The touch sensors r63–r70 stay first; tilt r71–r74, clock r75–r76 after them.
    EXPECT_EQ(all.sensors, (RegisterRange{63, 76}));
    EXPECT_EQ(all.io, evodyn.io);
    EXPECT_EQ(all.calculation, evodyn.calculation);
    EXPECT_EQ(all.constants, evodyn.constants);
    EXPECT_EQ(all.constant_values, evodyn.constant_values);
    EXPECT_EQ(all.outputs, evodyn.outputs);
    EXPECT_EQ(all.calculation_load, evodyn.calculation_load);
    EXPECT_EQ(evodyn_layout_with({true, false}).sensors, (RegisterRange{63, 74}));
    EXPECT_EQ(layout_by_name("evodyn+clock").count, 72);
    EXPECT_EQ(&layout_by_name("evodyn+tilt"), &evodyn_layout_with({true, false}));
    EXPECT_THROW(layout_by_name("evodyn+touch"), LayoutError); // touch is the paper's own
    EXPECT_THROW(layout_by_name("evodyn+clock+tilt"), LayoutError);
}

TEST(RegisterLayout, OdeLoadCopiesJointAnglesIntoCalculationRegisters) {
    const RegisterLayout& l = ode_layout();
    std::vector<double> r(67, -7.0);
    for (int k = 1; k <= 26; ++k) {
        r[k - 1] = 0.25 * k; // joint angles in r1–r26
    }
    load_registers(l, r);
    for (int k = 1; k <= 26; ++k) {
        EXPECT_EQ(r[26 + k - 1], 0.25 * k) << "r" << 26 + k;
        EXPECT_EQ(r[k - 1], 0.25 * k) << "r" << k;
    }
    EXPECT_EQ(r[52], 0.001);
    EXPECT_EQ(r[53], 0.01);
    EXPECT_EQ(r[54], 0.1);
    EXPECT_EQ(r[55], -7.0); // sensors are the caller's
}

TEST(RegisterLayout, EvoDynLoadZeroesCalculationRegisters) {
    const RegisterLayout& l = evodyn_layout();
    std::vector<double> r(70, 3.0);
    load_registers(l, r);
    for (int k = 15; k <= 59; ++k) {
        EXPECT_EQ(r[k - 1], 0.0) << "r" << k;
    }
    EXPECT_EQ(r[59], 0.1);
    EXPECT_EQ(r[60], 0.01);
    EXPECT_EQ(r[61], 0.001);
    EXPECT_EQ(r[0], 3.0);
    EXPECT_EQ(r[69], 3.0);
}

TEST(RegisterLayout, RefusesInconsistentLayouts) {
    RegisterLayout overlap = ode_layout();
    overlap.constants = {52, 54};
    EXPECT_THROW(validate_layout(overlap), LayoutError);

    RegisterLayout values = ode_layout();
    values.constant_values.pop_back();
    EXPECT_THROW(validate_layout(values), LayoutError);

    RegisterLayout outside = ode_layout();
    outside.sensors = {56, 68};
    EXPECT_THROW(validate_layout(outside), LayoutError);

    RegisterLayout too_many = ode_layout();
    too_many.count = 256;
    EXPECT_THROW(validate_layout(too_many), LayoutError);

    RegisterLayout short_copy = ode_layout();
    short_copy.calculation = {27, 40};
    short_copy.outputs = {27, 40};
    EXPECT_THROW(validate_layout(short_copy), LayoutError);
}

TEST(RegisterLayout, WritesRangesAsThePaperDoes) {
    EXPECT_EQ(RegisterLayout::range_text({27, 52}), "r27–r52");
    EXPECT_EQ(RegisterLayout::range_text({5, 5}), "r5");
    EXPECT_EQ(RegisterLayout::range_text({5, 4}), "none");
}

} // namespace
} // namespace strider::lgp
