// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// The error sim/ throws at users: a setting outside its allowed range.

#include <stdexcept>

namespace strider::sim {

// A simulation setting that cannot be used. The message names the setting (as its
// config key, e.g. "world.dt"), the value and the allowed range.
class SettingError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

} // namespace strider::sim
