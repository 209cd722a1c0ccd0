// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// `strider program show|eval|export-c|random`: one LGP program at a time.

#include "app/program_command.hpp"

#include "app/register_assignment.hpp"
#include "app/register_dump.hpp"
#include "app/usage_error.hpp"
#include "lgp/c_export.hpp"
#include "lgp/listing.hpp"
#include "lgp/random.hpp"
#include "lgp/register_layout.hpp"
#include "lgp/text_format.hpp"
#include "lgp/variation.hpp"
#include "lgp/vrm.hpp"

#include <charconv>
#include <cstdint>
#include <iostream>
#include <memory>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace strider::app {

namespace {

// The longest ⟨L_i⟩ `program random` makes; programs then have up to 2047 instructions.
constexpr std::uint64_t max_mean_length = 1024;

struct ShowOptions {
    std::string file;
    std::string layout;
    bool effective = false;
};

struct EvalOptions {
    std::string file;
    std::string layout;
    std::vector<std::string> sets;
    bool json = false;
};

struct ExportOptions {
    std::string file;
    std::string layout;
    std::string name = "strider_program";
};

struct RandomOptions {
    std::string layout;
    std::string length = "128";
    std::string seed = "1";
};

// Writes a command's whole output, ending it with a newline.
void print(const std::string& text) {
    std::cout << text;
    if (!text.empty() && text.back() != '\n') {
        std::cout << '\n';
    }
}

// "ode|evodyn", for the help text.
std::string layout_choices() {
    std::string out;
    for (const std::string& name : lgp::layout_names()) {
        out += (out.empty() ? "" : "|") + name;
    }
    return out;
}

// A decimal whole number in lo…hi. (CLI11 would also read "010" as octal 8.)
std::uint64_t parse_whole_number(std::string_view option, const std::string& text, std::uint64_t lo,
                                 std::uint64_t hi) {
    std::uint64_t value = 0;
    const char* const last = text.data() + text.size();
    const auto result = std::from_chars(text.data(), last, value);
    if (text.empty() || result.ec != std::errc{} || result.ptr != last || value < lo ||
        value > hi) {
        throw UsageError(std::string(option) + " " + text + ": expected a whole number in " +
                         std::to_string(lo) + "…" + std::to_string(hi));
    }
    return value;
}

CLI::Option* add_file_argument(CLI::App& sub, std::string& file) {
    return sub
        .add_option("FILE", file,
                    "program file: one instruction a line as the paper's four integers "
                    "'src1 src2 op dst' (e.g. '55 51 3 42' is r42 = r55 * r51), '#' comments, "
                    "an optional '# layout: NAME' header")
        ->type_name("");
}

CLI::Option* add_layout_option(CLI::App& sub, std::string& layout) {
    return sub
        .add_option("--layout", layout,
                    "register layout: ode (67 registers, §3.1.3) or evodyn (70 registers, "
                    "§3.2.3); default: the file's '# layout:' header, which must agree when "
                    "both are given")
        ->type_name(layout_choices());
}

void add_show(CLI::App& program) {
    auto opt = std::make_shared<ShowOptions>();
    CLI::App* sub = program.add_subcommand(
        "show", "Print a program as readable instructions ('r42 = r55 * r51', 'if (r3 > r7)'), "
                "numbered as in the file, instructions guarded by a branch indented under it, "
                "and structural introns (instructions that cannot reach an output register) "
                "marked.");
    add_file_argument(*sub, opt->file)->required();
    add_layout_option(*sub, opt->layout);
    sub->add_flag("--effective", opt->effective,
                  "list only the effective program: leave out the structural introns, which "
                  "the outputs do not depend on");
    sub->callback([opt] {
        const lgp::LoadedProgram loaded = lgp::load_program_file(opt->file, opt->layout);
        print(lgp::format_listing(loaded.program, *loaded.layout,
                                  opt->effective ? lgp::Introns::omit : lgp::Introns::mark));
    });
}

void add_eval(CLI::App& program) {
    auto opt = std::make_shared<EvalOptions>();
    CLI::App* sub = program.add_subcommand(
        "eval",
        "Run a program once on the virtual register machine (VRM) and print every register "
        "afterwards. The register file starts at zero; --set values go into the I/O and "
        "sensor registers; then the run is prepared as in an episode: the constants are "
        "written and the calculation registers loaded (ode: r27–r52 receive r1–r26, the joint "
        "angles; evodyn: r15–r59 are zeroed); then --set values for calculation registers "
        "replace what the load put there.");
    add_file_argument(*sub, opt->file)->required();
    add_layout_option(*sub, opt->layout);
    sub->add_option("--set", opt->sets,
                    "set register rN (the paper's 1-based name) to VALUE before the run, e.g. "
                    "--set r1=0.5 --set r56=-9.81; I/O, sensor or calculation registers only (not "
                    "constants), each at most once; one rN=VALUE per --set, repeat it for more")
        ->type_name("rN=VALUE")
        ->allow_extra_args(false); // so that "--set r1=0.5 FILE" leaves FILE to FILE
    sub->add_flag("--json", opt->json,
                  "print one JSON line {\"registers\": {\"r1\": V, …, \"rN\": V}} instead "
                  "of a table (see below)");
    sub->footer(
        "Output: every register r1…rN of the layout in order. A table gives each register's "
        "name, value and role. --json gives one line; each finite value is written with "
        "printf's %.17g, so it reads back as exactly the same double (a negative zero as "
        "-0.0); non-finite values are written NaN, Infinity and -Infinity, which Python's "
        "json module reads.");
    sub->callback([opt] {
        const lgp::LoadedProgram loaded = lgp::load_program_file(opt->file, opt->layout);
        const lgp::RegisterLayout& layout = *loaded.layout;
        const std::vector<RegisterAssignment> sets = parse_register_assignments(opt->sets, layout);
        const lgp::DecodedProgram decoded(loaded.program, layout);

        // As an episode's control step does: inputs first, then the layout's load.
        std::vector<double> registers(static_cast<std::size_t>(layout.count), 0.0);
        apply_assignments(sets, layout.io, registers);
        apply_assignments(sets, layout.sensors, registers);
        lgp::load_registers(layout, registers);
        apply_assignments(sets, layout.calculation, registers);
        lgp::run(decoded, registers);

        print(opt->json ? registers_json(registers, layout) : registers_table(registers, layout));
    });
}

void add_export_c(CLI::App& program) {
    auto opt = std::make_shared<ExportOptions>();
    CLI::App* sub = program.add_subcommand(
        "export-c", "Print the program as a standalone C99 function 'void NAME(double r[N])', "
                    "where r[i-1] holds register ri. It includes only <math.h> and leaves every "
                    "register as the VRM does, bit for bit, when compiled without fused "
                    "multiply-add (an ISO mode such as -std=c99, or -ffp-contract=off).");
    add_file_argument(*sub, opt->file)->required();
    add_layout_option(*sub, opt->layout);
    sub->add_option("--name", opt->name,
                    "name of the C function: a C identifier, not a C keyword, main, sin or r")
        ->type_name("FUNCTION")
        ->capture_default_str();
    sub->callback([opt] {
        const lgp::LoadedProgram loaded = lgp::load_program_file(opt->file, opt->layout);
        print(lgp::export_c(loaded.program, *loaded.layout, opt->name));
    });
}

void add_random(CLI::App& program) {
    auto opt = std::make_shared<RandomOptions>();
    CLI::App* sub = program.add_subcommand(
        "random", "Print a random program in the program text format, made as the initial "
                  "population is (§2.2): its length is drawn uniformly from 1…2⟨L_i⟩−1, each "
                  "operator uniformly from Table 1's seven, each source from all registers and "
                  "each destination from the calculation registers.");
    sub->add_option("--layout", opt->layout,
                    "register layout of the program: ode (67 registers, §3.1.3) or evodyn (70 "
                    "registers, §3.2.3)")
        ->type_name(layout_choices())
        ->required();
    sub->add_option("--length", opt->length,
                    "⟨L_i⟩, the expected initial genome length: the length is drawn uniformly "
                    "from 1…2⟨L_i⟩−1; ⟨L_i⟩ in 1…" +
                        std::to_string(max_mean_length))
        ->type_name("N")
        ->capture_default_str();
    sub->add_option("--seed", opt->seed,
                    "seed of the random generator, 0…18446744073709551615; the same seed "
                    "gives the same program on every machine")
        ->type_name("S")
        ->capture_default_str();
    sub->callback([opt] {
        const lgp::RegisterLayout& layout = lgp::layout_by_name(opt->layout);
        const auto length = parse_whole_number("--length", opt->length, 1, max_mean_length);
        const auto seed = parse_whole_number("--seed", opt->seed, 0, UINT64_MAX);
        lgp::Rng rng(seed);
        const lgp::Program program = lgp::random_program(layout, static_cast<int>(length), rng);
        print(lgp::format_program_text(program, layout));
    });
}

} // namespace

void add_program_command(CLI::App& app) {
    CLI::App* program = app.add_subcommand(
        "program", "Work with one LGP program: a linear list of instructions, each the paper's "
                   "four integers 'src1 src2 op dst' (§3.1.3, Table 1), for a register layout "
                   "(ode or evodyn; ode+touch, ode+tilt, ode+clock and their combinations add "
                   "the sensor registers of sensors.touch, sensors.tilt and "
                   "sensors.clock_period_s after r67; evodyn+tilt, evodyn+clock and "
                   "evodyn+tilt+clock those of sensors.tilt and sensors.clock_period_s after "
                   "r70).");
    program->require_subcommand(1);
    add_show(*program);
    add_eval(*program);
    add_export_c(*program);
    add_random(*program);
}

} // namespace strider::app
