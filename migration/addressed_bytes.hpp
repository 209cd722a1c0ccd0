// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// A deme-to-deme message on a rank-to-rank channel: the source and destination demes
// (two little-endian uint32) in front of the payload, so that a rank holding several
// demes knows which of them a message is for. The payload is the codec's business.

#include <string>
#include <string_view>

namespace strider::migration {

struct AddressedBytes {
    int source = 0;      // the sending deme
    int destination = 0; // the receiving deme
    std::string payload; // empty: a sync epoch's "no migrants this time"
};

// The message: address, then payload. Throws std::invalid_argument for a negative deme.
std::string address(int source, int destination, std::string_view payload);

// Splits a message made by address(). Throws CodecError (migration/codec.hpp) for one
// shorter than the address, or naming a deme outside 0 … demes−1.
AddressedBytes read_address(std::string_view bytes, int demes);

} // namespace strider::migration
