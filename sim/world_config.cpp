// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Spring-to-ERP/CFM conversion and the range checks of a WorldConfig.

#include "sim/world_config.hpp"

#include "sim/errors.hpp"

#include <charconv>
#include <cmath>
#include <string>

namespace strider::sim {

namespace {

// Shortest text that reads back as the same double ("0.009", not "0.0089999...").
std::string number_text(double value) {
    if (std::isnan(value)) {
        return "nan";
    }
    if (std::isinf(value)) {
        return value > 0 ? "inf" : "-inf";
    }
    char buffer[64];
    auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    return std::string(buffer, result.ptr);
}

[[noreturn]] void fail(const char* key, const std::string& value, const char* allowed) {
    throw SettingError(std::string(key) + " = " + value + ": must be " + allowed);
}

// Every check is written so that NaN fails it.
void check(bool ok, const char* key, double value, const char* allowed) {
    if (!ok) {
        fail(key, number_text(value), allowed);
    }
}

void check(bool ok, const char* key, int value, const char* allowed) {
    if (!ok) {
        fail(key, std::to_string(value), allowed);
    }
}

} // namespace

ErpCfm erp_cfm_from_spring(double kp, double kd, double dt) {
    const double denominator = dt * kp + kd;
    return {dt * kp / denominator, 1.0 / denominator};
}

ErpCfm contact_erp_cfm(const WorldConfig& config) {
    check(config.motor_erp >= 0.0 && config.motor_erp <= 1.0, "world.motor_erp", config.motor_erp,
          "in [0, 1]");
    check(config.motor_slack >= 0.0 && config.motor_slack <= 1.0, "world.motor_slack",
          config.motor_slack, "in [0, 1] rad");

    const ContactConfig& c = config.contact;
    if (c.spring_kp && c.damper_kd) {
        return erp_cfm_from_spring(*c.spring_kp, *c.damper_kd, config.dt);
    }
    return {c.erp, c.cfm};
}

void validate(const WorldConfig& config) {
    check(config.dt >= min_dt && config.dt <= 0.1, "world.dt", config.dt, "in [1e-06, 0.1] s");
    check(config.quick_iterations >= 1 && config.quick_iterations <= 1000, "world.quick_iterations",
          config.quick_iterations, "in 1…1000");
    check(std::isfinite(config.gravity), "world.gravity", config.gravity, "finite (m/s²)");
    check(config.erp >= 0.0 && config.erp <= 1.0, "world.erp", config.erp, "in [0, 1]");
    check(config.cfm >= 0.0 && std::isfinite(config.cfm), "world.cfm", config.cfm,
          "finite and ≥ 0");

    check(config.motor_erp >= 0.0 && config.motor_erp <= 1.0, "world.motor_erp", config.motor_erp,
          "in [0, 1]");
    check(config.motor_slack >= 0.0 && config.motor_slack <= 1.0, "world.motor_slack",
          config.motor_slack, "in [0, 1] rad");

    const ContactConfig& c = config.contact;
    check(c.friction >= 0.0 && std::isfinite(c.friction), "world.contact.friction", c.friction,
          "finite and ≥ 0");
    // Half a spring is almost certainly a typo; falling back to erp/cfm silently would hide it.
    if (c.spring_kp.has_value() != c.damper_kd.has_value()) {
        throw SettingError(std::string("world.contact.") +
                           (c.spring_kp ? "spring_kp is set but world.contact.damper_kd is not"
                                        : "damper_kd is set but world.contact.spring_kp is not") +
                           ": give both (a spring with its damper) or neither (erp/cfm)");
    }
    if (c.spring_kp) {
        check(*c.spring_kp > 0.0 && std::isfinite(*c.spring_kp), "world.contact.spring_kp",
              *c.spring_kp, "finite and > 0 (N/m)");
        check(*c.damper_kd >= 0.0 && std::isfinite(*c.damper_kd), "world.contact.damper_kd",
              *c.damper_kd, "finite and ≥ 0 (N·s/m)");
        // A spring too weak for the step with no damper gives ERP = 0/0 and CFM = 1/0:
        // NaN in every contact, and ODE aborts inside the step.
        const ErpCfm spring = erp_cfm_from_spring(*c.spring_kp, *c.damper_kd, config.dt);
        if (!std::isfinite(spring.erp) || !std::isfinite(spring.cfm)) {
            throw SettingError("world.contact.spring_kp = " + number_text(*c.spring_kp) +
                               " with damper_kd = " + number_text(*c.damper_kd) +
                               " and world.dt = " + number_text(config.dt) +
                               ": the contact's ERP dt·kp/(dt·kp + kd) and CFM 1/(dt·kp + kd) "
                               "are not finite; give a stiffer spring or a damper");
        }
    }
    // Checked even when the spring overrides them: a bad value is a bad config either way.
    check(c.erp >= 0.0 && c.erp <= 1.0, "world.contact.erp", c.erp, "in [0, 1]");
    check(c.cfm >= 0.0 && std::isfinite(c.cfm), "world.contact.cfm", c.cfm, "finite and ≥ 0");
    check(c.surface_layer >= 0.0 && c.surface_layer <= 0.1, "world.contact.surface_layer",
          c.surface_layer, "in [0, 0.1] m");
    check(c.max_points >= 1 && c.max_points <= 64, "world.contact.max_points", c.max_points,
          "in 1…64");
}

} // namespace strider::sim
