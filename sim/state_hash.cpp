// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// FNV-1a of the bodies' states.

#include "sim/state_hash.hpp"

#include <bit>
#include <cstring>

namespace strider::sim {

namespace {

constexpr std::uint64_t fnv_offset = 0xcbf29ce484222325ULL;
constexpr std::uint64_t fnv_prime = 0x100000001b3ULL;

void mix(std::uint64_t& hash, const dReal* values, int count) {
    for (int k = 0; k < count; ++k) {
        std::uint64_t bits = std::bit_cast<std::uint64_t>(static_cast<double>(values[k]));
        for (int byte = 0; byte < 8; ++byte) {
            hash ^= bits & 0xff;
            hash *= fnv_prime;
            bits >>= 8;
        }
    }
}

} // namespace

std::uint64_t state_hash(const Robot& robot) {
    std::uint64_t hash = fnv_offset;
    for (const Body& body : robot.bodies) {
        mix(hash, dBodyGetPosition(body.id), 3);
        mix(hash, dBodyGetQuaternion(body.id), 4);
        mix(hash, dBodyGetLinearVel(body.id), 3);
        mix(hash, dBodyGetAngularVel(body.id), 3);
    }
    return hash;
}

} // namespace strider::sim
