// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// Bytes written as hexadecimal text, for archives that older Striders wrote.

#include <cstddef>
#include <string>

namespace strider::testing {

// "0a1b" → the bytes 0x0a, 0x1b; `hex` holds an even number of hex digits.
inline std::string from_hex(const std::string& hex) {
    std::string bytes;
    for (std::size_t k = 0; k + 1 < hex.size(); k += 2) {
        bytes.push_back(static_cast<char>(std::stoi(hex.substr(k, 2), nullptr, 16)));
    }
    return bytes;
}

} // namespace strider::testing
