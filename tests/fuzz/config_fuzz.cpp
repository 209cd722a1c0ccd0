// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Fuzz target of the configuration reader: any text is refused with ConfigError, or
// gives a config whose resolved TOML reads back to a config with the same TOML.

#include "fuzz_check.hpp"
#include "io/config.hpp"

#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace strider;
    const std::string text(reinterpret_cast<const char*>(data), size);
    io::Config config;
    try {
        config = io::load_config_text(text, "fuzz.toml");
    } catch (const io::ConfigError&) {
        return 0;
    } catch (const std::exception& e) {
        fuzz::fail("load_config_text", e.what());
    }

    // format_config is a fixed point: what it writes reads back to the same text.
    const std::string formatted = io::format_config(config);
    try {
        const io::Config again = io::load_config_text(formatted, "formatted.toml");
        if (io::format_config(again) != formatted) {
            std::fprintf(stderr, "first:\n%s\nsecond:\n%s\n", formatted.c_str(),
                         io::format_config(again).c_str());
            fuzz::fail("format_config", "not a fixed point");
        }
    } catch (const std::exception& e) {
        fuzz::fail("load_config_text of format_config's text", e.what());
    }
    return 0;
}
