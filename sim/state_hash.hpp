// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// A 64-bit hash of a robot's whole dynamic state, for determinism checks.

#include "sim/robot.hpp"

#include <cstdint>

namespace strider::sim {

// FNV-1a over the bytes of every body's position, quaternion, linear and angular
// velocity, in body order: equal states give equal hashes, and one bit of
// difference anywhere changes it.
std::uint64_t state_hash(const Robot& robot);

} // namespace strider::sim
