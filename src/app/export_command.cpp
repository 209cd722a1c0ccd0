// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// `strider export RUN.h5 --format text|c|json`: the champion program of a run file (or a
// member of a deme's last population), with its reals in EvoDyn mode, in a form to replay,
// to compile or to read from a script.

#include "app/export_command.hpp"

#include "app/json.hpp"
#include "app/real_lines.hpp"
#include "app/run_champion.hpp"
#include "app/usage_error.hpp"
#include "control/evodyn_genome.hpp"
#include "io/run_file.hpp"
#include "lgp/c_export.hpp"
#include "lgp/register_layout.hpp"
#include "lgp/text_format.hpp"

#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace strider::app {

namespace {

constexpr const char* default_function_name = "strider_champion";

struct ExportOptions {
    std::string file;
    std::optional<int> deme;
    std::optional<std::int64_t> individual;
    std::string format = "text";
    std::optional<std::string> name;
};

// The file name as a comment may hold it: control characters (a newline would end the
// comment) become spaces, and "*/" (which would end a C comment) "* /".
std::string comment_safe(std::string text) {
    for (char& c : text) {
        if (static_cast<unsigned char>(c) < 0x20) {
            c = ' ';
        }
    }
    for (std::size_t at = text.find("*/"); at != std::string::npos; at = text.find("*/", at)) {
        text.insert(at + 1, " ");
    }
    return text;
}

// "exported from RUN.h5, deme 1, champion id 5 (origin deme 0), fitness 1.25 at tournament
// 40", or for a member of a population "…, deme 1, individual 3 of the population, id 5 …".
std::string provenance(const std::string& file, const io::ChampionRecord& champion,
                       std::optional<std::int64_t> individual) {
    const deme::Individual& in = champion.individual;
    std::string text = "exported from ";
    text += comment_safe(file);
    text += ", deme ";
    text += std::to_string(champion.deme);
    text += individual ? ", individual " + std::to_string(*individual) + " of the population, id "
                       : std::string(", champion id ");
    text += std::to_string(in.id);
    text += " (origin deme ";
    text += std::to_string(in.origin_deme);
    text += "), fitness ";
    text += json_number(in.fitness());
    text += " at tournament ";
    text += std::to_string(champion.tournament);
    return text;
}

// A program file that `strider replay --program FILE` runs as it is, reals included.
std::string text_export(const std::string& file, const io::ChampionRecord& champion,
                        const lgp::RegisterLayout& layout, std::optional<std::int64_t> individual) {
    std::string text = "# ";
    text += provenance(file, champion, individual);
    text += '\n';
    text += lgp::format_program_text(champion.individual.program, layout);
    if (!champion.individual.reals.empty()) {
        text += format_real_lines(champion.individual.reals);
    }
    return text;
}

// The function, and in EvoDyn mode the reals beside it as an array NAME_reals.
std::string c_export(const std::string& file, const io::ChampionRecord& champion,
                     const lgp::RegisterLayout& layout, const std::string& name,
                     std::optional<std::int64_t> individual) {
    std::string text = "/* ";
    text += provenance(file, champion, individual);
    text += " */\n";
    text += lgp::export_c(champion.individual.program, layout, name);
    const std::vector<double>& reals = champion.individual.reals;
    if (reals.empty()) {
        return text;
    }
    text += "\n/* The individual's 84 reals in chromosome order: A_1 … A_14, k_1 … k_14, "
            "δ_1 … δ_14 (Eq. 6), then the rate constant c (Eq. 7) of each in the same order. */\n";
    // Not static, like the function: a static array that a file does not use is a warning
    // under -Wall, and the export compiles without any.
    text += "const double ";
    text += name;
    text += "_reals[";
    text += std::to_string(reals.size());
    text += "] = {\n";
    for (std::size_t j = 0; j < reals.size(); ++j) {
        text += "    ";
        text += json_number(reals[j]); // finite: checked when the run file was read
        text += ", /* ";
        text += control::evodyn_real_name(j);
        text += " */\n";
    }
    text += "};\n";
    return text;
}

std::string json_export(const std::string& file, const std::string& mode,
                        const io::ChampionRecord& champion, const lgp::RegisterLayout& layout) {
    const deme::Individual& in = champion.individual;
    const control::EpisodeResult& r = in.result;
    // As the run file stores them: the paper's four integers, registers 1-based.
    std::string instructions = "[";
    for (std::size_t i = 0; i < in.program.size(); ++i) {
        const lgp::Instruction& ins = in.program[i];
        instructions += i > 0 ? ", [" : "[";
        instructions += std::to_string(ins.src1);
        instructions += ", ";
        instructions += std::to_string(ins.src2);
        instructions += ", ";
        instructions += std::to_string(ins.op);
        instructions += ", ";
        instructions += std::to_string(ins.dst);
        instructions += "]";
    }
    instructions += "]";
    std::vector<std::string> names;
    for (std::size_t j = 0; j < in.reals.size(); ++j) {
        names.push_back(control::evodyn_real_name(j));
    }
    // Ids are (deme of birth << 48) | serial: within int64.
    return JsonObject()
        .add("file", file)
        .add("mode", mode)
        .add("deme", std::int64_t{champion.deme})
        .add("tournament", champion.tournament)
        .add("id", static_cast<std::int64_t>(in.id))
        .add("origin_deme", std::int64_t{in.origin_deme})
        .add("parent_1", static_cast<std::int64_t>(in.parents[0]))
        .add("parent_2", static_cast<std::int64_t>(in.parents[1]))
        .add("fitness", r.fitness)
        .add("steps", r.steps)
        .add("duration_s", r.duration_s)
        .add("distance_m", r.distance_m)
        .add("mean_speed_mps", r.mean_speed_mps)
        .add("energy_j", r.energy_j)
        .add("termination", sim::termination_name(r.termination))
        .add("program", lgp::format_program_text(in.program, layout))
        .add_raw("instructions", instructions)
        .add_raw("reals", json_array(in.reals))
        .add_raw("real_names", json_array(names))
        .str();
}

void run_export(const ExportOptions& opt) {
    if (opt.name && opt.format != "c") {
        throw UsageError("--name goes with --format c");
    }
    const io::RunContents run = io::read_run_file(opt.file);
    const lgp::RegisterLayout& layout = lgp::layout_by_name(io::layout_name(run.metadata));
    // A member of a deme's last population is exported as a champion record would be: its
    // deme, the checkpoint's tournament, the individual.
    io::ChampionRecord member;
    if (opt.individual) {
        const int deme = opt.deme.value_or(0);
        Population population = last_population(run, deme, opt.file, layout);
        const auto count = static_cast<std::int64_t>(population.individuals.size());
        if (*opt.individual < 0 || *opt.individual >= count) {
            throw UsageError("--individual " + std::to_string(*opt.individual) + ": deme " +
                             std::to_string(deme) + " of " + opt.file + " holds individuals 0…" +
                             std::to_string(count - 1));
        }
        member = {deme, population.tournament,
                  std::move(population.individuals[static_cast<std::size_t>(*opt.individual)])};
    }
    const io::ChampionRecord& champion =
        opt.individual ? member : chosen_champion(run, opt.deme, opt.file);
    if (opt.format == "c") {
        std::cout << c_export(opt.file, champion, layout, opt.name.value_or(default_function_name),
                              opt.individual);
    } else if (opt.format == "json") {
        std::cout << json_export(opt.file, run.metadata.mode, champion, layout) << '\n';
    } else {
        std::cout << text_export(opt.file, champion, layout, opt.individual);
    }
}

} // namespace

void add_export_command(CLI::App& app) {
    auto opt = std::make_shared<ExportOptions>();
    CLI::App* sub = app.add_subcommand(
        "export",
        "Print the champion program of a run file (strider evolve --out RUN.h5): the run's "
        "overall champion, or with --deme k deme k's last (best) champion, or with "
        "--individual I a member of a deme's last population, with its 84 reals in EvoDyn "
        "mode.");
    sub->add_option("RUN.h5", opt->file, "run file written by strider evolve")
        ->type_name("")
        ->required();
    sub->add_option("--deme", opt->deme, "the last champion of deme k instead of the run's")
        ->type_name("k");
    sub->add_option("--individual", opt->individual,
                    "individual I (from 0, in the order strider survey --from lists them) of "
                    "the last population of deme k (--deme, default 0), from its committed "
                    "checkpoint, instead of a champion")
        ->type_name("I");
    sub->add_option("--format", opt->format,
                    "text: a program file in the program text format (docs/program-format.md) "
                    "after a comment naming the run, deme, id, fitness and tournament, in EvoDyn "
                    "mode ending with '# real NAME = VALUE' lines, so that strider replay "
                    "--program FILE --config CFG replays it as it is. c: the program as a "
                    "standalone C99 function (as strider program export-c), in EvoDyn mode "
                    "followed by the array NAME_reals[84]. json: one line with the champion's "
                    "record (deme, tournament, id, parents, fitness, episode metrics, "
                    "termination), its program text, instructions [[src1, src2, op, dst], …] "
                    "and reals with their names; numbers read back exactly")
        ->check(CLI::IsMember({"text", "c", "json"}))
        ->type_name("text|c|json")
        ->capture_default_str();
    sub->add_option("--name", opt->name,
                    "--format c: name of the C function (default strider_champion): a C "
                    "identifier, not a C keyword, main, sin or r")
        ->type_name("FUNCTION");
    sub->callback([opt] { run_export(*opt); });
}

} // namespace strider::app
