// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// FNV-1a of the bodies' states.

#include "sim/state_hash.hpp"

#include "hash/fnv1a.hpp"

namespace strider::sim {

namespace {

void mix(hash::Fnv1a& hash, const dReal* values, int count) {
    for (int k = 0; k < count; ++k) {
        hash.real(static_cast<double>(values[k]));
    }
}

} // namespace

std::uint64_t state_hash(const Robot& robot) {
    hash::Fnv1a hash;
    for (const Body& body : robot.bodies) {
        mix(hash, dBodyGetPosition(body.id), 3);
        mix(hash, dBodyGetQuaternion(body.id), 4);
        mix(hash, dBodyGetLinearVel(body.id), 3);
        mix(hash, dBodyGetAngularVel(body.id), 3);
    }
    return hash.value();
}

} // namespace strider::sim
