// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// The error a subcommand throws for a bad argument; main prints it as one line and exits 2.

#include <stdexcept>

namespace strider::app {

// A command-line argument that parsed but makes no sense, e.g. "--set r53=1" on a
// constant register. The message names the option, the value and what is allowed.
class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Another MPI rank failed and has printed why: this one exits 2 without a word, so
// that a run prints one line, not one per rank.
class PeerFailed : public std::runtime_error {
public:
    PeerFailed() : std::runtime_error("another rank failed") {}
};

} // namespace strider::app
