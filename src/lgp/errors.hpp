// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// The errors LGP code throws at users: each message says what, where and what is allowed.

#include <stdexcept>

namespace strider::lgp {

// A register layout that is unknown or inconsistent.
class LayoutError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// A program that is malformed (text, bytes) or invalid for its layout.
class ProgramError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

} // namespace strider::lgp
