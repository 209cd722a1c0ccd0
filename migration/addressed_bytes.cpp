// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Eight bytes of address before a migrant message.

#include "migration/addressed_bytes.hpp"

#include "migration/codec.hpp"

#include <cstddef>
#include <cstdint>
#include <stdexcept>

namespace strider::migration {
namespace {

constexpr std::size_t address_bytes = 8;

void put_u32(std::string& out, std::uint32_t v) {
    for (int k = 0; k < 4; ++k) {
        out.push_back(static_cast<char>((v >> (8 * k)) & 0xffu));
    }
}

std::uint32_t get_u32(std::string_view in, std::size_t at) {
    std::uint32_t v = 0;
    for (std::size_t k = 0; k < 4; ++k) {
        v |= static_cast<std::uint32_t>(static_cast<unsigned char>(in[at + k])) << (8 * k);
    }
    return v;
}

} // namespace

std::string address(int source, int destination, std::string_view payload) {
    if (source < 0 || destination < 0) {
        throw std::invalid_argument("a migrant message's demes cannot be negative");
    }
    std::string out;
    out.reserve(address_bytes + payload.size());
    put_u32(out, static_cast<std::uint32_t>(source));
    put_u32(out, static_cast<std::uint32_t>(destination));
    out.append(payload);
    return out;
}

AddressedBytes read_address(std::string_view bytes, int demes) {
    if (bytes.size() < address_bytes) {
        throw CodecError(
            "cannot read a migrant message's address: " + std::to_string(bytes.size()) +
            " bytes, the address alone takes " + std::to_string(address_bytes));
    }
    const std::uint32_t source = get_u32(bytes, 0);
    const std::uint32_t destination = get_u32(bytes, 4);
    const auto limit = static_cast<std::uint32_t>(demes);
    if (source >= limit || destination >= limit) {
        throw CodecError("a migrant message is addressed from deme " + std::to_string(source) +
                         " to deme " + std::to_string(destination) + ", outside demes 0 … " +
                         std::to_string(demes - 1));
    }
    return {static_cast<int>(source), static_cast<int>(destination),
            std::string(bytes.substr(address_bytes))};
}

} // namespace strider::migration
