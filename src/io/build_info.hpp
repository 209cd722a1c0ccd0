// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// What the running build is: version, git commit, libraries. Stored in run files
// and checkpoints, so a run says what made it.

#include <string>

namespace strider::io {

std::string strider_version();
std::string git_hash();     // of the source tree at configure time, or "unknown"
std::string ode_version();  // as Debian's ode.pc gave it at build time
std::string hdf5_version(); // of the library loaded now
std::string host_name();
std::string utc_now(); // ISO 8601, e.g. "2026-12-12T11:15:38Z"

} // namespace strider::io
