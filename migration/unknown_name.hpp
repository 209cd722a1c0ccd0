// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// The error the migration factories throw for a name they do not know.

#include <stdexcept>
#include <string>
#include <string_view>

namespace strider::migration::detail {

// E.g. `unknown migration topology "star" (allowed: ring, full)`.
template <class Names>
std::invalid_argument unknown_name(std::string_view what, std::string_view name,
                                   const Names& allowed) {
    std::string list;
    for (std::string_view known : allowed) {
        list += (list.empty() ? "" : ", ") + std::string(known);
    }
    return std::invalid_argument("unknown migration " + std::string(what) + " \"" +
                                 std::string(name) + "\" (allowed: " + list + ")");
}

} // namespace strider::migration::detail
