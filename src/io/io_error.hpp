// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// The error src/io throws when a file cannot be written or read.

#include <stdexcept>

namespace strider::io {

// A file that cannot be written or read: "cannot write FILE: reason", naming the
// object inside the file (e.g. "/observables/pelvis/value") where there is one.
class IoError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

} // namespace strider::io
