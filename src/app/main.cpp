// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// The strider executable: builds the command line, runs the chosen subcommand, and
// turns every error into one line on stderr and exit code 2.

#include "app/bench_command.hpp"
#include "app/config_command.hpp"
#include "app/evolve_command.hpp"
#include "app/export_command.hpp"
#include "app/program_command.hpp"
#include "app/replay_command.hpp"
#include "app/report_command.hpp"
#include "app/survey_command.hpp"
#include "app/usage_error.hpp"
#include "app/view_command.hpp"
#include "io/checkpoint.hpp"
#include "io/config.hpp"
#include "io/trajectory_file.hpp"
#include "island/island_run.hpp"
#include "lgp/errors.hpp"
#include "sim/errors.hpp"

#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>
#include <string>
#include <string_view>
#include <vector>

#ifndef STRIDER_VERSION
#error "STRIDER_VERSION must be defined by the build (src/app/CMakeLists.txt)"
#endif

namespace {

constexpr int error_exit_code = 2;

constexpr const char* description =
    "Strider evolves gait controllers for simulated biped robots with Linear Genetic "
    "Programming (LGP), reproducing Wolff, Sandberg & Wahde (2007): a controller is a linear "
    "program of instructions 'src1 src2 op dst' that a virtual register machine (VRM) runs "
    "on the robot's registers (joint angles, calculation registers, constants, sensors) "
    "every control step. The subcommands below look at, run, export and make such programs, "
    "replay them on the simulated robot, and measure speed.";

// Prints "strider: MESSAGE" as exactly one line.
int fail(std::string_view message) {
    std::string line(message);
    for (char& c : line) {
        if (c == '\n' || c == '\r') {
            c = ' ';
        }
    }
    std::cout.flush();
    // One write of the whole line: under mpirun, stderr is forwarded in the pieces it
    // is written in, and mpirun's own abort banner can land between "strider: " and
    // the message when they are written apart.
    const std::string text = "strider: " + line + "\n";
    std::cerr.write(text.data(), static_cast<std::streamsize>(text.size()));
    std::cerr.flush();
    return error_exit_code;
}

// The subcommand the parser reached last: for "strider program eval …", `eval`.
const CLI::App& chosen_command(const CLI::App& app) {
    const CLI::App* current = &app;
    while (!current->get_subcommands().empty()) {
        current = current->get_subcommands().front();
    }
    return *current;
}

// "strider program eval" for `eval`, for the --help hint.
std::string command_path(const CLI::App& command) {
    const CLI::App* parent = command.get_parent();
    return parent == nullptr ? command.get_name()
                             : command_path(*parent) + " " + command.get_name();
}

// One line for a CLI11 parse error. CLI11 checks for a missing subcommand before
// it looks at unexpected arguments, so "strider frobnicate" would read "A subcommand
// is required"; say instead what was not understood.
std::string parse_error_message(const CLI::App& app, const CLI::Error& e) {
    const CLI::App& command = chosen_command(app);
    const std::vector<std::string> extra = app.remaining(true);
    std::string what = e.what();
    if (e.get_name() == "RequiredError" && !extra.empty()) {
        if (extra.front().starts_with("-")) {
            what = "unknown option " + extra.front();
        } else {
            std::string choices;
            for (const CLI::App* sub :
                 command.get_subcommands([](const CLI::App*) { return true; })) {
                choices += (choices.empty() ? "" : ", ") + sub->get_name();
            }
            what = "unknown subcommand '" + extra.front() + "'; subcommands: " + choices;
        }
    }
    return what + " (see " + command_path(command) + " --help)";
}

} // namespace

int main(int argc, char** argv) {
    try {
        CLI::App app(description, "strider");
        app.set_version_flag("--version", std::string("strider ") + STRIDER_VERSION,
                             "print the version (strider " STRIDER_VERSION ") and exit");
        app.require_subcommand(1);
        std::string command_line;
        for (int k = 0; k < argc; ++k) {
            command_line += (k ? " " : "") + std::string(argv[k]);
        }
        strider::app::add_program_command(app);
        strider::app::add_evolve_command(app, command_line);
        strider::app::add_replay_command(app);
        strider::app::add_report_command(app);
        strider::app::add_export_command(app);
        strider::app::add_survey_command(app);
        strider::app::add_view_command(app);
        strider::app::add_config_command(app);
        strider::app::add_bench_command(app);
        try {
            app.parse(argc, argv);
        } catch (const CLI::Error& e) {
            if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) {
                return app.exit(e); // --help or --version: printed on stdout, exit 0
            }
            return fail(parse_error_message(app, e));
        }
        std::cout.flush();
        if (!std::cout) {
            return fail("cannot write to standard output");
        }
        return 0;
    } catch (const strider::lgp::ProgramError& e) {
        return fail(e.what()); // already "FILE:LINE: what" or "cannot read FILE: why"
    } catch (const strider::lgp::LayoutError& e) {
        return fail(e.what());
    } catch (const strider::app::PeerFailed&) {
        return error_exit_code; // the failing rank printed the line
    } catch (const strider::island::ResumeRefused& e) {
        return fail(e.what());
    } catch (const strider::app::UsageError& e) {
        return fail(e.what());
    } catch (const strider::sim::SettingError& e) {
        return fail(e.what());
    } catch (const strider::io::ConfigError& e) {
        return fail(e.what());
    } catch (const strider::io::IoError& e) {
        return fail(e.what());
    } catch (const strider::io::CheckpointError& e) {
        return fail(e.what());
    } catch (const std::exception& e) {
        return fail(std::string("internal error: ") + e.what());
    } catch (...) {
        return fail("internal error: unknown exception");
    }
}
