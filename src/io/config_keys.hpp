// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// The table of configuration keys: name, type, allowed values, doc, and access to Config.

#include "io/config.hpp"

#include <cstdint>
#include <functional>
#include <string>
#include <variant>
#include <vector>

namespace strider::io {

// A key's value; std::monostate is "none", an optional key left unset.
using ConfigValue = std::variant<std::monostate, bool, std::int64_t, double, std::string>;

enum class KeyType {
    boolean, // true or false
    integer, // a TOML integer in [int_min, int_max]
    number,  // a TOML float or integer in the interval of num_*
    choice,  // one of `choices`, as a string
    text,    // any non-empty string (a path)
};

struct ConfigKey {
    std::string name{}; // dotted, e.g. "world.dt"; its last part is the key in its TOML table
    KeyType type = KeyType::number;
    bool optional = false; // may be the string "none" (unset)
    std::int64_t int_min = 0;
    std::int64_t int_max = 0;
    double num_min = 0.0;
    double num_max = 0.0;
    bool num_min_open = false; // (num_min, …: num_min itself is not allowed
    bool num_max_open = false;
    std::vector<std::string> choices{};
    std::string doc{}; // one line, in the paper's names (κ, K, τ_max, E_i, F_c, i_c, T)
    std::function<ConfigValue(const Config&)> get{};
    std::function<void(Config&, const ConfigValue&)> set{}; // the value is already checked
};

// Every key, grouped by table in the order format_config writes them.
const std::vector<ConfigKey>& config_keys();

// The key named `name`, or nullptr.
const ConfigKey* find_config_key(std::string_view name);

// What `key` allows, as the end of an error message: "must be in [1e-06, 0.1]",
// "must be one of \"quick\", \"world\"".
std::string allowed_values(const ConfigKey& key);

// The TOML type `key` wants, as the end of an error message: "expected a number".
std::string expected_type(const ConfigKey& key);

// `value` as TOML text: 0.009, 8, true, "quick"; floats round-trip exactly.
std::string format_value(const ConfigValue& value);

} // namespace strider::io
