// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Tests of configuration loading: defaults, file, overrides, every error kind, round trips.

#include "io/config.hpp"
#include "io/config_keys.hpp"
#include "support/temp_dir.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <set>
#include <string>

namespace strider::io {
namespace {

namespace fs = std::filesystem;

fs::path write_file(const fs::path& path, const std::string& text) {
    std::ofstream(path) << text;
    return path;
}

// The message of the ConfigError `action` throws, or "" when it throws none.
std::string error_of(const std::function<void()>& action) {
    try {
        action();
    } catch (const ConfigError& e) {
        return e.what();
    }
    return "";
}

class ConfigTest : public ::testing::Test {
protected:
    // `text` as a config file; returns its path.
    fs::path file(const std::string& text) {
        return write_file(dir_.path() / ("c" + std::to_string(count_++) + ".toml"), text);
    }
    // The error message of loading `text` as a file, with the file name replaced by FILE.
    std::string file_error(const std::string& text) {
        const fs::path path = file(text);
        std::string message = error_of([&] { load_config(path); });
        if (const auto at = message.find(path.string()); at != std::string::npos) {
            message.replace(at, path.string().size(), "FILE");
        }
        return message;
    }
    std::string set_error(const std::vector<std::string>& overrides) {
        return error_of([&] { load_config(std::nullopt, overrides); });
    }

    testing::TempDir dir_{"strider_config_test"};
    int count_ = 0;
};

TEST_F(ConfigTest, DefaultsAreEpisodeConfigDefaults) {
    const Config loaded = load_config(std::nullopt);
    EXPECT_EQ(format_config(loaded), format_config(Config{}));
    const control::EpisodeConfig defaults;
    EXPECT_EQ(loaded.episode.world.dt, defaults.world.dt);
    EXPECT_EQ(loaded.episode.control.interval_steps, defaults.control.interval_steps);
    EXPECT_FALSE(loaded.episode.control.interval_s.has_value());
    EXPECT_EQ(loaded.episode.world.contact.spring_kp, defaults.world.contact.spring_kp);
}

TEST_F(ConfigTest, FileSetsKeys) {
    const Config c = load_config(file(R"(
[world]
stepper = "world"
dt = 0.005
random_seed = 7

[world.contact]
friction = 0.8
spring_kp = "none"
damper_kd = "none"

[control]
kappa = 0.2
motor_signal = "literal"

[termination]
early_stop = false
early_stop_ic = 500

[fitness]
function = "eq8"
)"));
    EXPECT_EQ(c.episode.world.stepper, sim::Stepper::world);
    EXPECT_EQ(c.episode.world.dt, 0.005);
    EXPECT_EQ(c.episode.world.random_seed, 7u);
    EXPECT_EQ(c.episode.world.contact.friction, 0.8);
    EXPECT_FALSE(c.episode.world.contact.spring_kp.has_value());
    EXPECT_FALSE(c.episode.world.contact.damper_kd.has_value());
    EXPECT_EQ(c.episode.control.kappa, 0.2);
    EXPECT_EQ(c.episode.control.motor_signal, control::MotorSignal::literal);
    EXPECT_FALSE(c.episode.termination.early_stop);
    EXPECT_EQ(c.episode.termination.early_stop_ic, 500);
    EXPECT_EQ(c.episode.fitness, sim::FitnessFunction::eq8);
    // Keys not in the file keep their defaults.
    EXPECT_EQ(c.episode.control.max_torque, control::ControlConfig{}.max_torque);
}

TEST_F(ConfigTest, GenerationalEvolutionKeysHaveTheirDefaultsAndSetTheEvolutionConfig) {
    const deme::EvolutionConfig defaults = load_config(std::nullopt).evolution;
    EXPECT_EQ(defaults.replacement, deme::ReplacementScheme::steady_state); // §3.1.4
    EXPECT_EQ(defaults.elitism, 1);
    EXPECT_EQ(defaults.generations, 400);
    EXPECT_EQ(defaults.real_mutation, 0.012);
    EXPECT_EQ(defaults.real_mutation_sigma, 0.1);
    EXPECT_TRUE(defaults.real_genes.empty()); // set by the mode, not by a key

    const deme::EvolutionConfig c = load_config(file(R"(
[run]
generations = 250

[evolution]
replacement_scheme = "generational"
elitism = 0
real_mutation = 0.05
real_mutation_sigma = 0.25
)"))
                                        .evolution;
    EXPECT_EQ(c.replacement, deme::ReplacementScheme::generational);
    EXPECT_EQ(c.elitism, 0);
    EXPECT_EQ(c.generations, 250);
    EXPECT_EQ(c.real_mutation, 0.05);
    EXPECT_EQ(c.real_mutation_sigma, 0.25);
}

TEST_F(ConfigTest, GenerationalEvolutionKeysRefuseValuesOutsideTheirRanges) {
    EXPECT_EQ(set_error({"evolution.replacement_scheme=generationl"}),
              "--set: evolution.replacement_scheme = \"generationl\": must be one of "
              "\"steady_state\", \"generational\"");
    EXPECT_EQ(set_error({"evolution.elitism=-1"}),
              "--set: evolution.elitism = -1: must be in [0, 999999]");
    EXPECT_EQ(set_error({"run.generations=0"}),
              "--set: run.generations = 0: must be in [1, 1000000000]");
    EXPECT_EQ(set_error({"evolution.real_mutation=1.5"}),
              "--set: evolution.real_mutation = 1.5: must be in [0, 1]");
    EXPECT_EQ(set_error({"evolution.real_mutation_sigma=-0.1"}),
              "--set: evolution.real_mutation_sigma = -0.1: must be in [0, 100]");
}

TEST_F(ConfigTest, ElitismMustLeaveAChildPerGeneration) {
    EXPECT_EQ(set_error({"population.size=8", "evolution.elitism=8"}),
              "config: evolution.elitism = 8: must be below population.size = 8 (E best are "
              "kept, P − E children are made each generation)");
    EXPECT_EQ(
        load_config(std::nullopt, {"population.size=8", "evolution.elitism=7"}).evolution.elitism,
        7);
    // The last value given counts: a smaller P given later is checked against E too.
    EXPECT_NE(set_error({"evolution.elitism=20", "population.size=16"}), "");
}

TEST_F(ConfigTest, EliteNichesAreOffByDefaultAndNeedGenerationalReplacement) {
    EXPECT_EQ(load_config(std::nullopt).evolution.elite_niches, deme::EliteNiches::none);
    EXPECT_EQ(load_config(std::nullopt, {"evolution.replacement_scheme=generational",
                                         "evolution.elite_niches=time_and_step"})
                  .evolution.elite_niches,
              deme::EliteNiches::time_and_step);
    EXPECT_EQ(set_error({"evolution.elite_niches=time_and_step"}),
              "config: evolution.elite_niches = \"time_and_step\" needs "
              "evolution.replacement_scheme = \"generational\" (a steady-state deme keeps no "
              "elite)");
    EXPECT_EQ(set_error({"evolution.elite_niches=time"}),
              "--set: evolution.elite_niches = \"time\": must be one of \"none\", "
              "\"time_and_step\"");
}

TEST_F(ConfigTest, DottedKeysAndInlineTablesWorkLikeTables) {
    const Config c = load_config(file("world.dt = 0.004\nworld.contact = { max_points = 2 }\n"));
    EXPECT_EQ(c.episode.world.dt, 0.004);
    EXPECT_EQ(c.episode.world.contact.max_points, 2);
}

TEST_F(ConfigTest, IntegerIsAcceptedForAFloatKey) {
    const Config c = load_config(std::nullopt, {"control.max_torque=12"});
    EXPECT_EQ(c.episode.control.max_torque, 12.0);
}

TEST_F(ConfigTest, OverridesWinOverTheFileAndApplyInOrder) {
    const fs::path path = file("[control]\nkappa = 0.3\nmax_torque = 5.0\n");
    const Config c = load_config(path, {"control.kappa=0.4", "control.kappa = 0.5"});
    EXPECT_EQ(c.episode.control.kappa, 0.5);
    EXPECT_EQ(c.episode.control.max_torque, 5.0);
}

TEST_F(ConfigTest, OverrideBareWordIsAString) {
    const Config c =
        load_config(std::nullopt, {"world.stepper=world", "fitness.function=eq8",
                                   "world.contact.damper_kd=none", "world.contact.spring_kp=none"});
    EXPECT_EQ(c.episode.world.stepper, sim::Stepper::world);
    EXPECT_EQ(c.episode.fitness, sim::FitnessFunction::eq8);
    EXPECT_FALSE(c.episode.world.contact.damper_kd.has_value());
}

TEST_F(ConfigTest, OverrideQuotedStringAndBoolean) {
    const Config c = load_config(std::nullopt, {"world.stepper=\"world\"", "sensors.touch=true"});
    EXPECT_EQ(c.episode.world.stepper, sim::Stepper::world);
    EXPECT_TRUE(c.episode.sensors.touch);
}

TEST_F(ConfigTest, OverrideCannotSmuggleInAnotherKey) {
    EXPECT_EQ(set_error({"world.stepper=quick\nworld.dt = 1"}),
              "--set: world.stepper = \"quick\\u000Aworld.dt = 1\": must be one of \"quick\", "
              "\"world\"");
}

TEST_F(ConfigTest, OptionalKeysCanBeSetAgainAfterNone) {
    const Config c = load_config(file("[world.contact]\nspring_kp = \"none\"\n"),
                                 {"world.contact.spring_kp=1e6"});
    EXPECT_EQ(c.episode.world.contact.spring_kp, 1e6);
}

// Every error is one line naming the key, the value and what is allowed.

TEST_F(ConfigTest, UnknownKeyIsNamedWithANearSpelling) {
    EXPECT_EQ(file_error("[world]\ndtt = 0.01\n"),
              "config FILE: unknown key 'world.dtt' (did you mean 'world.dt'?)");
}

TEST_F(ConfigTest, KeyInTheWrongTableSuggestsItsTable) {
    EXPECT_EQ(file_error("[world]\nkappa = 0.1\n"),
              "config FILE: unknown key 'world.kappa' (did you mean 'control.kappa'?)");
}

TEST_F(ConfigTest, UnknownTableIsNamed) {
    EXPECT_EQ(file_error("[wrld]\ndt = 0.01\n"),
              "config FILE: unknown key 'wrld' (did you mean 'world'?)");
    EXPECT_EQ(file_error("[islands]\nsize = 128\n"), "config FILE: unknown key 'islands'");
}

TEST_F(ConfigTest, TableGivenAValueIsAnError) {
    EXPECT_EQ(file_error("world = 3\n"), "config FILE: world = 3: expected a table [world]");
}

TEST_F(ConfigTest, WrongTypeNamesKeyValueAndRange) {
    EXPECT_EQ(file_error("[world]\ndt = \"x\"\n"),
              "config FILE: world.dt = \"x\": expected a number in [1e-06, 0.1]");
    EXPECT_EQ(file_error("[sensors]\ntouch = 1\n"),
              "config FILE: sensors.touch = 1: expected true or false");
    EXPECT_EQ(file_error("[world.contact]\nspring_kp = true\n"),
              "config FILE: world.contact.spring_kp = true: expected a number in (0, 1e+12] or "
              "\"none\"");
    EXPECT_EQ(file_error("[world]\nstepper = 1\n"),
              "config FILE: world.stepper = 1: expected one of \"quick\", \"world\"");
}

TEST_F(ConfigTest, FloatForAnIntegerKeyIsRefused) {
    EXPECT_EQ(file_error("[control]\ninterval_steps = 8.0\n"),
              "config FILE: control.interval_steps = 8.0: expected an integer in [1, 1000000]");
}

TEST_F(ConfigTest, OutOfRangeNamesKeyValueAndRange) {
    EXPECT_EQ(file_error("[world]\ndt = -0.01\n"),
              "config FILE: world.dt = -0.01: must be in [1e-06, 0.1]");
    EXPECT_EQ(file_error("[world]\ndt = 0\n"),
              "config FILE: world.dt = 0: must be in [1e-06, 0.1]");
    EXPECT_EQ(file_error("[world]\ndt = nan\n"),
              "config FILE: world.dt = nan: must be in [1e-06, 0.1]");
    // A positive dt far below 1 µs overflowed ODE's 1/dt, which aborted inside a step.
    EXPECT_EQ(file_error("[world]\ndt = 5e-324\n"),
              "config FILE: world.dt = 5e-324: must be in [1e-06, 0.1]");
    EXPECT_EQ(file_error("[termination]\nearly_stop_ic = 0\n"),
              "config FILE: termination.early_stop_ic = 0: must be in [1, 1000000000]");
}

TEST_F(ConfigTest, BadChoiceListsTheChoices) {
    EXPECT_EQ(file_error("[world]\nstepper = \"fast\"\n"),
              "config FILE: world.stepper = \"fast\": must be one of \"quick\", \"world\"");
    EXPECT_EQ(file_error("[model]\nname = \"biped15\"\n"),
              "config FILE: model.name = \"biped15\": must be one of \"humanoid26\", "
              "\"biped14\"");
}

TEST_F(ConfigTest, OverrideErrorsNameSetInsteadOfTheFile) {
    EXPECT_EQ(set_error({"world.dt=-1"}), "--set: world.dt = -1: must be in [1e-06, 0.1]");
    EXPECT_EQ(set_error({"world.dtt=1"}),
              "--set: unknown key 'world.dtt' (did you mean 'world.dt'?)");
    EXPECT_EQ(set_error({"control.motor_signal=signum"}),
              "--set: control.motor_signal = \"signum\": must be one of \"dead_band\", "
              "\"literal\"");
}

TEST_F(ConfigTest, OverrideOfATableNamesOneOfItsKeys) {
    EXPECT_EQ(set_error({"world.contact=1"}),
              "--set: 'world.contact' is a table: give one of its keys, e.g. "
              "'world.contact.friction'");
}

TEST_F(ConfigTest, OverrideValueIsTomlWithComments) {
    EXPECT_EQ(load_config(std::nullopt, {"control.kappa = 0.25 # why"}).episode.control.kappa,
              0.25);
    EXPECT_EQ(set_error({"control.kappa="}),
              "--set: control.kappa = \"\": expected a number in [0, 1000]");
}

TEST_F(ConfigTest, MalformedOverride) {
    EXPECT_EQ(set_error({"world.dt"}), "--set world.dt: expected key=value");
    EXPECT_EQ(set_error({"=0.01"}), "--set =0.01: expected key=value");
}

TEST_F(ConfigTest, UnreadableFile) {
    const fs::path missing = dir_.path() / "missing.toml";
    EXPECT_EQ(error_of([&] { load_config(missing); }),
              "cannot read config " + missing.string() + ": " + std::strerror(ENOENT));
    EXPECT_EQ(error_of([&] { load_config(dir_.path()); }),
              "cannot read config " + dir_.path().string() + ": is a directory");
}

TEST_F(ConfigTest, SyntaxErrorGivesFileLineAndColumn) {
    const std::string message = file_error("[world]\ndt = 0.01\nstepper = [\"quick\",\n");
    EXPECT_TRUE(message.starts_with("config FILE:3:21: ")) << message; // the array's end
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

TEST_F(ConfigTest, DuplicateKeyIsASyntaxError) {
    const std::string message = file_error("[world]\ndt = 0.01\ndt = 0.02\n");
    EXPECT_TRUE(message.starts_with("config FILE:3:")) << message;
}

TEST_F(ConfigTest, EveryKeyRefusesAnArrayNamingTheKey) {
    for (const ConfigKey& key : config_keys()) {
        const std::string message = set_error({key.name + "=[1, 2]"});
        EXPECT_EQ(message, "--set: " + key.name + " = [...]: " + expected_type(key));
    }
}

TEST_F(ConfigTest, SimValidationErrorBecomesConfigError) {
    EXPECT_EQ(set_error({"world.contact.spring_kp=none"}),
              "config: world.contact.damper_kd is set but world.contact.spring_kp is not: give "
              "both (a spring with its damper) or neither (erp/cfm)");
}

TEST_F(ConfigTest, GatedSpeedFitnessRefusesEquation2AndTakesItsGate) {
    EXPECT_EQ(set_error({"fitness.function=gated_speed"}),
              "config: fitness.function = \"gated_speed\" with termination.early_stop = true: "
              "Eq. 2 is written for Eq. 5's sums; set termination.early_stop = false");
    const Config c =
        load_config(std::nullopt, {"fitness.function=gated_speed", "termination.early_stop=false",
                                   "fitness.target_speed_mps=0.5", "fitness.max_tilt_rad=0.25",
                                   "fitness.min_head_share=0.9"});
    EXPECT_EQ(c.episode.fitness, sim::FitnessFunction::gated_speed);
    EXPECT_EQ(c.episode.gated_speed.target_speed_mps, 0.5);
    EXPECT_EQ(c.episode.gated_speed.max_tilt_rad, 0.25);
    EXPECT_EQ(c.episode.gated_speed.min_head_share, 0.9);
    EXPECT_EQ(c.episode.gated_speed.bank_after_s, 0.0); // every gain at once unless asked
    EXPECT_EQ(
        load_config(std::nullopt, {"fitness.bank_after_s=2"}).episode.gated_speed.bank_after_s,
        2.0);
    EXPECT_NE(set_error({"fitness.bank_after_s=-1"}), "");
    EXPECT_EQ(c.episode.gated_speed.fall_forfeit, 0.0);      // a fall keeps its F unless asked
    EXPECT_NE(set_error({"fitness.fall_forfeit=1.5"}), "");  // a share: 0 … 1
    EXPECT_FALSE(c.episode.gated_speed.credit_on_touchdown); // a flight pays in the air
    EXPECT_EQ(c.episode.gated_speed.fall_watch_s, 0.0);      // nothing after T unless asked
    EXPECT_NE(set_error({"fitness.fall_watch_s=-0.5"}), "");
    EXPECT_FALSE(c.episode.gated_speed.cutoffs_forfeit); // a cut-off keeps its F
    EXPECT_FALSE(c.episode.gated_speed.balanced_end);    // the end is not read
    EXPECT_TRUE(
        load_config(std::nullopt, {"fitness.balanced_end=true"}).episode.gated_speed.balanced_end);
    EXPECT_EQ(c.episode.humanoid.start_knee_deg, 0.0);        // upright, knees straight
    EXPECT_EQ(c.episode.humanoid.foot_width_scale, 1.0);      // Winter's feet
    EXPECT_NE(set_error({"model.foot_width_scale=2.5"}), ""); // the feet would overlap
    EXPECT_NE(set_error({"model.start_knee_deg=-5"}), "");
    EXPECT_NE(set_error({"model.start_knee_deg=120"}), "");
    // A bend past a DOF's range is refused as the config is read (ankles: 5° at 0.25).
    EXPECT_EQ(set_error({"run.mode=evodyn", "model.name=biped14", "model.joint_range_scale=0.25",
                         "model.start_knee_deg=10"}),
              "");
    EXPECT_NE(set_error({"run.mode=evodyn", "model.name=biped14", "model.joint_range_scale=0.25",
                         "model.start_knee_deg=12"})
                  .find("right_ankle_pitch at -6°, outside its range -5 … 12.5°"),
              std::string::npos);
    // EvoDyn mode has no Eq. 2 to refuse.
    EXPECT_EQ(set_error({"run.mode=evodyn", "fitness.function=gated_speed"}), "");
    EXPECT_NE(set_error({"fitness.max_tilt_rad=1.6"}), ""); // past π/2
    EXPECT_NE(set_error({"fitness.target_speed_mps=0"}), "");
}

TEST_F(ConfigTest, EveryKeysDefaultIsWithinItsRangeAndPassesSimValidation) {
    // Each default written out and read back through the key's checks and sim::validate.
    for (const ConfigKey& key : config_keys()) {
        const std::string value = format_value(key.get(Config{}));
        EXPECT_NO_THROW(load_config(std::nullopt, {key.name + "=" + value})) << key.name;
    }
}

TEST_F(ConfigTest, WorldKeyRangesAgreeWithSimValidation) {
    // The ends of each world.* range are accepted by sim::validate too, so that the table
    // never promises what the simulator refuses.
    for (const ConfigKey& key : config_keys()) {
        if (!key.name.starts_with("world.")) {
            continue;
        }
        std::vector<ConfigValue> ends;
        if (key.type == KeyType::integer) {
            ends = {ConfigValue{key.int_min}, ConfigValue{key.int_max}};
        } else if (key.type == KeyType::number) {
            const double lo =
                key.num_min_open ? std::nextafter(key.num_min, key.num_max) : key.num_min;
            const double hi =
                key.num_max_open ? std::nextafter(key.num_max, key.num_min) : key.num_max;
            ends = {ConfigValue{lo}, ConfigValue{hi}};
        }
        for (const ConfigValue& end : ends) {
            const std::string setting = key.name + "=" + format_value(end);
            EXPECT_EQ(set_error({setting}), "") << setting;
        }
    }
}

// control.interval_s: K given in seconds.

TEST_F(ConfigTest, IntervalSecondsRoundsToSteps) {
    EXPECT_EQ(
        load_config(std::nullopt, {"control.interval_s=0.072"}).episode.control.interval_steps, 8);
    EXPECT_EQ(load_config(std::nullopt, {"control.interval_s=0.1"}).episode.control.interval_steps,
              11); // 11.1 steps of 0.009 s
    EXPECT_EQ(
        load_config(std::nullopt, {"control.interval_s=0.0045"}).episode.control.interval_steps,
        1); // half a step rounds up
}

TEST_F(ConfigTest, IntervalSecondsUsesTheFinalDt) {
    const Config c = load_config(file("[control]\ninterval_s = 0.08\n"), {"world.dt=0.01"});
    EXPECT_EQ(c.episode.control.interval_steps, 8);
}

TEST_F(ConfigTest, IntervalSecondsBelowHalfAStepIsAnError) {
    EXPECT_EQ(set_error({"control.interval_s=0.004"}),
              "config: control.interval_s = 0.004 with world.dt = 0.009 gives K = round(0.004 / "
              "0.009) = 0: K must be in [1, 1000000]");
}

TEST_F(ConfigTest, LaterIntervalStepsOverrideDropsIntervalSeconds) {
    const Config c =
        load_config(file("[control]\ninterval_s = 0.072\n"), {"control.interval_steps=10"});
    EXPECT_EQ(c.episode.control.interval_steps, 10);
    EXPECT_FALSE(c.episode.control.interval_s.has_value());
}

TEST_F(ConfigTest, IntervalGivenBothWaysInAFileMustAgree) {
    EXPECT_EQ(load_config(file("[control]\ninterval_s = 0.072\ninterval_steps = 8\n"))
                  .episode.control.interval_steps,
              8);
    EXPECT_EQ(file_error("[control]\ninterval_steps = 10\ninterval_s = 0.072\n"),
              "config FILE: control.interval_steps = 10 disagrees with control.interval_s = 0.072 "
              "(K = round(0.072 / 0.009) = 8): give one of them");
}

// format_config

TEST_F(ConfigTest, FormatWritesEveryKeyWithItsDoc) {
    const std::string text = format_config(Config{});
    for (const ConfigKey& key : config_keys()) {
        const auto dot = key.name.rfind('.');
        // Built by appending: GCC 12 at -O3 warns falsely (-Wrestrict) on "[" + substr.
        std::string section = "[";
        section.append(key.name, 0, dot).append("]");
        EXPECT_NE(text.find(section), std::string::npos) << key.name;
        EXPECT_NE(text.find("# " + key.doc + "; " + allowed_values(key) + "\n" +
                            key.name.substr(dot + 1) + " = "),
                  std::string::npos)
            << key.name;
    }
}

TEST_F(ConfigTest, RoundTripOfDefaults) {
    const Config defaults = load_config(std::nullopt);
    const Config again = load_config(file(format_config(defaults)));
    EXPECT_EQ(format_config(again), format_config(defaults));
}

TEST_F(ConfigTest, RoundTripOfUnsetOptionalKeys) {
    const Config erp_cfm =
        load_config(std::nullopt, {"world.contact.spring_kp=none", "world.contact.damper_kd=none"});
    const std::string text = format_config(erp_cfm);
    EXPECT_NE(text.find("\nspring_kp = \"none\"\n"), std::string::npos) << text;
    const Config again = load_config(file(text));
    EXPECT_FALSE(again.episode.world.contact.spring_kp.has_value());
    EXPECT_EQ(format_config(again), text);
}

TEST_F(ConfigTest, RoundTripOfManyChangedKeys) {
    const Config changed = load_config(std::nullopt, {"world.stepper=world",
                                                      "world.quick_iterations=50",
                                                      "world.dt=0.0033333333333333335",
                                                      "world.gravity=-1.625",
                                                      "world.erp=0.3",
                                                      "world.cfm=1e-7",
                                                      "world.random_seed=4294967295",
                                                      "world.contact.friction=0.7",
                                                      "world.contact.spring_kp=2e5",
                                                      "world.contact.damper_kd=123.456",
                                                      "world.contact.erp=0.1",
                                                      "world.contact.cfm=2e-5",
                                                      "world.contact.max_points=3",
                                                      "model.height=1.75",
                                                      "model.mass=70",
                                                      "model.joint_range_scale=0.25",
                                                      "model.stance_width_scale=0.5",
                                                      "model.foot_width_scale=1.5",
                                                      "evodyn.roll_friction=12.5",
                                                      "sensors.moving_average=25",
                                                      "sensors.touch=true",
                                                      "sensors.tilt=true",
                                                      "control.interval_s=0.1",
                                                      "control.kappa=0.1000000000000001",
                                                      "control.motor_signal=literal",
                                                      "control.motor_speed=2.5",
                                                      "control.max_torque=7",
                                                      "termination.duration_s=20",
                                                      "termination.energy_limit=false",
                                                      "termination.energy_budget=512",
                                                      "termination.early_stop=false",
                                                      "termination.early_stop_fc=10",
                                                      "termination.early_stop_ic=2000",
                                                      "termination.fall_pelvis_height=0.4",
                                                      "termination.fall_head_height=0.9",
                                                      "termination.fall_on_body_contact=false",
                                                      "termination.speed_cap=100",
                                                      "fitness.function=eq8",
                                                      "fitness.target_speed_mps=0.45",
                                                      "fitness.max_tilt_rad=0.3",
                                                      "fitness.min_head_share=0.8",
                                                      "fitness.slide_penalty=1.5",
                                                      "fitness.min_foot_lift_m=0.02",
                                                      "fitness.graded_lift=true",
                                                      "fitness.fall_forfeit=0.5",
                                                      "fitness.credit_on_touchdown=true",
                                                      "fitness.fall_watch_s=1.5",
                                                      "fitness.cutoffs_forfeit=true",
                                                      "fitness.balanced_end=true",
                                                      "model.start_knee_deg=8",
                                                      "control.hold_torque=2.5",
                                                      "shaping.torso_stiffness=300",
                                                      "shaping.torso_damping=12.5",
                                                      "shaping.weight_share=0.5",
                                                      "run.generations=123",
                                                      "evolution.replacement_scheme=generational",
                                                      "evolution.elitism=3",
                                                      "evolution.real_mutation=0.0125",
                                                      "evolution.real_mutation_sigma=0.05"});
    const Config again = load_config(file(format_config(changed)));
    EXPECT_EQ(format_config(again), format_config(changed));
    // Floats come back bit for bit, not merely to printed precision.
    EXPECT_EQ(again.episode.world.dt, 0.0033333333333333335);
    EXPECT_EQ(again.episode.control.kappa, 0.1000000000000001);
    EXPECT_EQ(again.episode.control.interval_s, 0.1);
    EXPECT_EQ(again.episode.control.interval_steps, 30); // round(0.1 / 0.00333…)
    EXPECT_EQ(again.episode.world.contact.spring_kp, 2e5);
    EXPECT_EQ(again.episode.world.contact.damper_kd, 123.456);
    EXPECT_EQ(again.episode.world.random_seed, 4294967295u);
    EXPECT_EQ(again.episode.humanoid.joint_range_scale, 0.25);
    EXPECT_EQ(again.episode.humanoid.stance_width_scale, 0.5);
    // And they differ from the defaults, so the round trip tested something.
    EXPECT_NE(format_config(changed), format_config(Config{}));
}

fs::path config_file(const char* name) {
    return fs::path(__FILE__).parent_path().parent_path().parent_path() / "configs" / name;
}

TEST_F(ConfigTest, PaperOdeConfigHasTable2Values) {
    const control::EpisodeConfig e = load_config(config_file("paper-ode.toml")).episode;
    EXPECT_EQ(e.control.kappa, 0.12);              // κ
    EXPECT_EQ(e.control.interval_steps, 8);        // K
    EXPECT_EQ(e.control.max_torque, 10.0);         // τ_max, N·m
    EXPECT_EQ(e.termination.early_stop_fc, 20.0);  // F_c
    EXPECT_EQ(e.termination.early_stop_ic, 1000);  // i_c
    EXPECT_EQ(e.world.dt, 0.009);                  // dt, s
    EXPECT_EQ(e.termination.duration_s, 36.0);     // T, s
    EXPECT_EQ(e.termination.energy_budget, 256.0); // E_i (Table 4's best)
    EXPECT_EQ(e.sensors.moving_average, 10);
    EXPECT_EQ(e.model, sim::Model::humanoid26);
    EXPECT_EQ(e.fitness, sim::FitnessFunction::eq5);
}

TEST_F(ConfigTest, EvoDynModeStartsFromItsOwnDefaults) {
    const Config c = load_config(std::nullopt, {"run.mode=evodyn"});
    EXPECT_EQ(c.run.mode, RunMode::evodyn);
    const control::EpisodeConfig& e = c.episode;
    EXPECT_EQ(e.model, sim::Model::biped14);
    EXPECT_EQ(e.world.dt, 0.002);              // §3.2.2
    EXPECT_EQ(e.termination.duration_s, 20.0); // T
    EXPECT_EQ(e.control.interval_steps, 25);   // K
    EXPECT_EQ(e.sensors.moving_average, 25);   // the touch sensors' filter
    EXPECT_EQ(e.fitness, sim::FitnessFunction::eq8);
    EXPECT_EQ(e.evodyn.max_torque, 70.0);
    EXPECT_EQ(e.evodyn.joint_friction, 0.0);  // free joints: the paper describes none
    EXPECT_EQ(e.evodyn.rate_crossing_s, 4.0); // Strider's reading of "vary slowly"
    EXPECT_EQ(e.evodyn.amplitude_share, 0.5); // A_i within ±τ_max/2
    EXPECT_FALSE(e.evodyn.joint_return_s.has_value());
    EXPECT_EQ(e.evodyn.limits.fall_com_height, 0.5);
    EXPECT_TRUE(e.evodyn.limits.upper_body_below_waist);
    EXPECT_FALSE(e.evodyn.limits.max_lateral_deviation.has_value());
    EXPECT_FALSE(e.evodyn.limits.max_first_step.has_value());
    // ODE mode keeps the paper's Table 2.
    const Config ode = load_config(std::nullopt);
    EXPECT_EQ(ode.episode.world.dt, 0.009);
    EXPECT_EQ(ode.episode.model, sim::Model::humanoid26);
}

TEST_F(ConfigTest, EvoDynDefaultsGiveWayToTheFileAndOverridesWhereverTheModeIsSet) {
    // The mode in the file, a key of its defaults in the file and in an override.
    const Config a = load_config(file("[run]\nmode = \"evodyn\"\n[world]\ndt = 0.001\n"),
                                 {"control.interval_steps=50"});
    EXPECT_EQ(a.episode.world.dt, 0.001);
    EXPECT_EQ(a.episode.control.interval_steps, 50);
    EXPECT_EQ(a.episode.termination.duration_s, 20.0);
    // The mode given by an override after a file that sets T.
    const Config b = load_config(file("[termination]\nduration_s = 5.0\n"), {"run.mode=evodyn"});
    EXPECT_EQ(b.episode.termination.duration_s, 5.0);
    EXPECT_EQ(b.episode.world.dt, 0.002);
    // The last mode given wins: back to ODE mode's defaults.
    const Config c = load_config(std::nullopt, {"run.mode=evodyn", "run.mode=ode"});
    EXPECT_EQ(c.episode.world.dt, 0.009);
    EXPECT_EQ(c.episode.model, sim::Model::humanoid26);
}

TEST_F(ConfigTest, EachModeDrivesItsOwnRobot) {
    EXPECT_EQ(set_error({"model.name=biped14"}),
              "config: model.name = \"biped14\" with run.mode = \"ode\": ODE mode (§3.1) drives "
              "humanoid26");
    EXPECT_EQ(set_error({"run.mode=evodyn", "model.name=humanoid26"}),
              "config: model.name = \"humanoid26\" with run.mode = \"evodyn\": EvoDyn mode "
              "(§3.2) drives biped14");
}

TEST_F(ConfigTest, TheSupportIsAnnealedOnlyWhenAsked) {
    const Config plain = load_config(std::nullopt);
    EXPECT_FALSE(plain.evolution.support_schedule.active()); // kept as set, as before
    EXPECT_EQ(plain.evolution.support_schedule.stages, 10);
    EXPECT_EQ(set_error({"shaping.anneal_stages=0"}),
              "--set: shaping.anneal_stages = 0: must be in [1, 1000]");
    EXPECT_EQ(set_error({"shaping.anneal_tournaments=-5"}),
              "--set: shaping.anneal_tournaments = -5: must be in [0, 1000000000]");
    EXPECT_EQ(plain.evolution.support_schedule.shape, deme::AnnealShape::linear);
    const Config changed =
        load_config(std::nullopt, {"shaping.anneal_tournaments=4000", "shaping.anneal_stages=8",
                                   "shaping.anneal_schedule=halving"});
    const Config again = load_config(file(format_config(changed)));
    EXPECT_EQ(again.evolution.support_schedule.shape, deme::AnnealShape::halving);
    EXPECT_EQ(again.evolution.support_schedule.anneal_tournaments, 4000);
    EXPECT_EQ(again.evolution.support_schedule.stages, 8);
    EXPECT_TRUE(again.evolution.support_schedule.active());
}

TEST_F(ConfigTest, ObjectivesAreFitnessUnlessAsked) {
    EXPECT_EQ(load_config(std::nullopt).evolution.objectives, deme::Objectives::fitness);
    const Config both = load_config(std::nullopt, {"evolution.objectives=fitness_and_time"});
    EXPECT_EQ(load_config(file(format_config(both))).evolution.objectives,
              deme::Objectives::fitness_and_time);
    EXPECT_NE(set_error({"evolution.objectives=time"}), "");
}

TEST_F(ConfigTest, OddDemesRankAsTheirKeySaysAndAllRankAlikeUnlessAsked) {
    const Config plain = load_config(std::nullopt, {"evolution.objectives=fitness_and_time"});
    EXPECT_FALSE(plain.evolution.odd_deme_objectives.has_value());
    for (int deme = 0; deme < 4; ++deme) {
        EXPECT_EQ(deme::objectives_of_deme(plain.evolution, deme),
                  deme::Objectives::fitness_and_time);
    }
    const Config two = load_config(std::nullopt, {"evolution.objectives=fitness_and_time",
                                                  "evolution.odd_deme_objectives="
                                                  "fitness_and_time_after_step"});
    // Written and read back, the same.
    const Config again = load_config(file(format_config(two)));
    ASSERT_EQ(again.evolution.odd_deme_objectives,
              std::optional(deme::Objectives::fitness_and_time_after_step));
    EXPECT_EQ(deme::objectives_of_deme(again.evolution, 0), deme::Objectives::fitness_and_time);
    EXPECT_EQ(deme::objectives_of_deme(again.evolution, 1),
              deme::Objectives::fitness_and_time_after_step);
    EXPECT_EQ(deme::objectives_of_deme(again.evolution, 2), deme::Objectives::fitness_and_time);
    EXPECT_EQ(deme::objectives_of_deme(again.evolution, 3),
              deme::Objectives::fitness_and_time_after_step);
    // Novelty needs behaviours that evolution.objectives alone turns on: not offered.
    EXPECT_NE(set_error({"evolution.odd_deme_objectives=novelty"}), "");
}

TEST_F(ConfigTest, NoveltyObjectivesMakeTheEpisodesRecordTheirBehaviour) {
    EXPECT_FALSE(load_config(std::nullopt).episode.behaviour_sample_s);
    // The novelty keys alone do not turn it on.
    EXPECT_FALSE(load_config(std::nullopt, {"novelty.sample_s=0.5"}).episode.behaviour_sample_s);
    const Config on = load_config(std::nullopt, {"evolution.objectives=fitness_and_novelty",
                                                 "novelty.sample_s=0.5", "novelty.neighbours=7",
                                                 "novelty.archive_probability=0.1",
                                                 "novelty.archive_capacity=300"});
    const Config again = load_config(file(format_config(on)));
    EXPECT_EQ(again.evolution.objectives, deme::Objectives::fitness_and_novelty);
    EXPECT_EQ(again.episode.behaviour_sample_s, 0.5);
    EXPECT_EQ(again.episode.behaviour, control::Behaviour::centre_of_mass);
    EXPECT_EQ(load_config(file(format_config(load_config(
                              std::nullopt, {"evolution.objectives=fitness_time_and_novelty"}))))
                  .evolution.objectives,
              deme::Objectives::fitness_time_and_novelty);
    EXPECT_TRUE(load_config(std::nullopt, {"evolution.objectives=fitness_time_and_novelty"})
                    .episode.behaviour_sample_s);
    EXPECT_EQ(load_config(std::nullopt, {"evolution.objectives=novelty", "novelty.behaviour=feet"})
                  .episode.behaviour,
              control::Behaviour::feet);
    EXPECT_EQ(again.evolution.novelty.neighbours, 7);
    EXPECT_EQ(again.evolution.novelty.archive_probability, 0.1);
    EXPECT_EQ(again.evolution.novelty.archive_capacity, 300);
    EXPECT_EQ(
        load_config(std::nullopt, {"evolution.objectives=novelty"}).episode.behaviour_sample_s,
        1.0);
    EXPECT_EQ(set_error({"evolution.objectives=novelty", "novelty.sample_s=40"}),
              "config: novelty.sample_s = 40.0: must be at most termination.duration_s = 36.0 "
              "(a behaviour needs at least one sample)");
    EXPECT_NE(set_error({"novelty.neighbours=0"}), "");
    EXPECT_NE(set_error({"novelty.archive_probability=1.5"}), "");
}

TEST_F(ConfigTest, RobustEvaluationIsOffUnlessTrialsAreAsked) {
    EXPECT_EQ(load_config(std::nullopt).evolution.robust.trials, 0);
    EXPECT_EQ(load_config(std::nullopt).evolution.robust.first_trial, 1);
    const Config on =
        load_config(std::nullopt, {"robust.trials=4", "robust.first_trial=3", "robust.score=mean",
                                   "robust.mass_share=0.1", "robust.friction_share=0.2",
                                   "robust.push_n=80", "robust.push_at_s=3"});
    const Config again = load_config(file(format_config(on)));
    const deme::RobustConfig& r = again.evolution.robust;
    EXPECT_EQ(r.trials, 4);
    EXPECT_EQ(r.first_trial, 3);
    EXPECT_EQ(r.score, deme::RobustScore::mean);
    EXPECT_EQ(r.mass_share, 0.1);
    EXPECT_EQ(r.friction_share, 0.2);
    EXPECT_EQ(r.push_n, 80.0);
    EXPECT_EQ(r.push_at_s, 3.0);
    EXPECT_NE(set_error({"robust.trials=10"}), "");
    EXPECT_NE(set_error({"robust.score=best"}), "");
    EXPECT_NE(set_error({"robust.mass_share=1"}), "");
    EXPECT_EQ(set_error({"robust.first_trial=8", "robust.trials=3"}),
              "config: robust.first_trial = 8 with robust.trials = 3 asks for trials 8 … 10: "
              "there are 1 … 9");
    EXPECT_NE(set_error({"robust.first_trial=0"}), "");
}

TEST_F(ConfigTest, MirroredSymmetryNeedsTheClockInOdeModeOnly) {
    EXPECT_EQ(load_config(std::nullopt).episode.control.symmetry, control::Symmetry::none);
    EXPECT_EQ(set_error({"control.symmetry=mirrored"}),
              "config: control.symmetry = \"mirrored\" needs sensors.clock_period_s in ODE "
              "mode (the right side runs the program half a clock period on)");
    EXPECT_NE(set_error({"control.symmetry=left"}), "");
    const Config on =
        load_config(std::nullopt, {"control.symmetry=mirrored", "sensors.clock_period_s=1.2"});
    EXPECT_EQ(load_config(file(format_config(on))).episode.control.symmetry,
              control::Symmetry::mirrored);
    // EvoDyn mode's mirrored legs shift their own sinusoids: no clock needed.
    const Config legs = load_config(std::nullopt, {"run.mode=evodyn", "control.symmetry=mirrored"});
    EXPECT_EQ(load_config(file(format_config(legs))).episode.control.symmetry,
              control::Symmetry::mirrored);
    EXPECT_FALSE(legs.episode.sensors.clock_period_s.has_value());
}

TEST_F(ConfigTest, PrefixReuseIsOffUnlessAsked) {
    EXPECT_FALSE(load_config(std::nullopt).evolution.prefix_reuse);
    const Config on = load_config(std::nullopt, {"evolution.prefix_reuse=true"});
    EXPECT_TRUE(load_config(file(format_config(on))).evolution.prefix_reuse);
    EXPECT_NE(set_error({"evolution.prefix_reuse=1"}), "");
}

TEST_F(ConfigTest, JointRangeScaleIsAShareOfTheModelsRanges) {
    EXPECT_EQ(load_config(std::nullopt).episode.humanoid.joint_range_scale, 1.0);
    EXPECT_EQ(set_error({"model.joint_range_scale=0"}),
              "--set: model.joint_range_scale = 0: must be in (0, 1]");
    EXPECT_EQ(set_error({"model.joint_range_scale=1.5"}),
              "--set: model.joint_range_scale = 1.5: must be in (0, 1]");
}

TEST_F(ConfigTest, EvoDynKeysAreCheckedAndRoundTrip) {
    EXPECT_EQ(set_error({"evodyn.max_torque=0"}),
              "--set: evodyn.max_torque = 0: must be in (0, 10000]");
    EXPECT_EQ(set_error({"evodyn.joint_friction=-1"}),
              "--set: evodyn.joint_friction = -1: must be in [0, 10000]");
    EXPECT_EQ(set_error({"evodyn.amplitude_share=0"}),
              "--set: evodyn.amplitude_share = 0: must be in (0, 1]");
    EXPECT_EQ(set_error({"evodyn.amplitude_share=1.5"}),
              "--set: evodyn.amplitude_share = 1.5: must be in (0, 1]");
    EXPECT_EQ(set_error({"evodyn.rate_crossing_s=0"}),
              "--set: evodyn.rate_crossing_s = 0: must be in [0.01, 10000]");
    EXPECT_EQ(set_error({"evodyn.joint_return_s=0"}),
              "--set: evodyn.joint_return_s = 0: must be in (0, 1000] or \"none\"");
    EXPECT_EQ(set_error({"run.mode=evodyn", "evodyn.joint_return_s=0.5"}),
              "config: evodyn.joint_return_s = 0.5 needs evodyn.joint_friction > 0: the joints "
              "return through their friction's motors");
    const Config changed = load_config(
        std::nullopt,
        {"run.mode=evodyn", "evodyn.max_torque=45.5", "evodyn.joint_friction=12.5",
         "evodyn.rate_crossing_s=40", "evodyn.joint_return_s=0.5", "evodyn.amplitude_share=0.75",
         "evodyn.fall_com_height=0.6", "evodyn.upper_body_below_waist=false",
         "evodyn.max_lateral_deviation=0.3", "evodyn.max_first_step=0.25"});
    const Config again = load_config(file(format_config(changed)));
    EXPECT_EQ(format_config(again), format_config(changed));
    EXPECT_EQ(again.run.mode, RunMode::evodyn);
    EXPECT_EQ(again.episode.evodyn.max_torque, 45.5);
    EXPECT_EQ(again.episode.evodyn.joint_friction, 12.5);
    EXPECT_EQ(again.episode.evodyn.rate_crossing_s, 40.0);
    EXPECT_EQ(again.episode.evodyn.amplitude_share, 0.75);
    EXPECT_EQ(again.episode.evodyn.joint_return_s, 0.5);
    EXPECT_EQ(again.episode.evodyn.limits.fall_com_height, 0.6);
    EXPECT_FALSE(again.episode.evodyn.limits.upper_body_below_waist);
    EXPECT_EQ(again.episode.evodyn.limits.max_lateral_deviation, 0.3);
    EXPECT_EQ(again.episode.evodyn.limits.max_first_step, 0.25);
    const Config off = load_config(std::nullopt, {"run.mode=evodyn", "evodyn.max_first_step=0.2",
                                                  "evodyn.max_first_step=none"});
    EXPECT_FALSE(off.episode.evodyn.limits.max_first_step.has_value());
}

TEST_F(ConfigTest, PaperEvoDynConfigHasSection3Point2sValues) {
    const Config c = load_config(config_file("paper-evodyn.toml"));
    const control::EpisodeConfig& e = c.episode;
    EXPECT_EQ(c.run.mode, RunMode::evodyn);
    EXPECT_EQ(e.model, sim::Model::biped14);
    EXPECT_EQ(e.world.dt, 0.002);              // "The time step length was 0.002 s"
    EXPECT_EQ(e.termination.duration_s, 20.0); // "the maximum simulation time ... 20 s"
    EXPECT_EQ(e.control.interval_steps, 25);   // K
    EXPECT_EQ(e.sensors.moving_average, 25);   // "a window size of 25 time steps"
    EXPECT_EQ(e.fitness, sim::FitnessFunction::eq8);
    EXPECT_EQ(c.evolution.tournament_size, 4);
    // The quick variant is the same episode.
    const Config quick = load_config(config_file("quick-evodyn.toml"));
    EXPECT_EQ(quick.run.mode, RunMode::evodyn);
    EXPECT_EQ(format_config(Config{quick.episode, c.evolution, c.run, c.migration}),
              format_config(Config{c.episode, c.evolution, c.run, c.migration}));
}

TEST(ConfigKeys, NamesAreUniqueAndDocumented) {
    std::set<std::string> names;
    for (const ConfigKey& key : config_keys()) {
        EXPECT_TRUE(names.insert(key.name).second) << key.name;
        EXPECT_FALSE(key.doc.empty()) << key.name;
        EXPECT_EQ(key.doc.find('\n'), std::string::npos) << key.name;
        EXPECT_NE(key.name.find('.'), std::string::npos) << key.name << " is not in a table";
    }
    ASSERT_NE(find_config_key("world.dt"), nullptr);
    EXPECT_EQ(find_config_key("world.dt")->name, "world.dt");
    EXPECT_EQ(find_config_key("world.dtt"), nullptr);
}

TEST(ConfigKeys, FloatsAreWrittenSoTheyReadBackAsFloats) {
    EXPECT_EQ(format_value(ConfigValue{9.0}), "9.0");
    EXPECT_EQ(format_value(ConfigValue{0.009}), "0.009");
    EXPECT_EQ(format_value(ConfigValue{1e-9}), "1e-09");
    EXPECT_EQ(format_value(ConfigValue{}), "\"none\"");
    EXPECT_EQ(format_value(ConfigValue{std::string("a\"b\\")}), "\"a\\\"b\\\\\"");
}

} // namespace
} // namespace strider::io
