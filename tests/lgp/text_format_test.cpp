// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Tests of the program text format: syntax, layout resolution, validation, round trips, files.

#include "lgp/text_format.hpp"

#include "lgp/errors.hpp"
#include "lgp/random.hpp"
#include "lgp/validate.hpp"
#include "lgp/variation.hpp"

#include "support/temp_dir.hpp"

#include <gtest/gtest.h>

#include <cerrno>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>
#include <vector>

namespace strider::lgp {
namespace {

// The message of the ProgramError that parsing `text` throws ("" when none).
std::string parse_error(std::string_view text) {
    try {
        parse_program_text(text, "prog.txt");
    } catch (const ProgramError& e) {
        return e.what();
    }
    return "";
}

std::string load_error(std::string_view text, std::string_view layout = {}) {
    try {
        load_program_text(text, "prog.txt", layout);
    } catch (const ProgramError& e) {
        return e.what();
    }
    return "";
}

std::string layout_error(std::string_view text, std::string_view layout = {}) {
    try {
        load_program_text(text, "prog.txt", layout);
    } catch (const LayoutError& e) {
        return e.what();
    }
    return "";
}

using strider::testing::TempDir;

TEST(TextFormat, ParsesInstructionsBetweenCommentsAndBlankLines) {
    const std::string text = "# strider program\n"
                             "\n"
                             "# layout: ode\n"
                             "55 51 3 42   # r42 = r55 * r51\n"
                             "\t1  2\t1 30\n"
                             "   \n"
                             "# 9 9 9 9 is only a comment\n"
                             "3 7 6 27#no space before the comment\n"
                             "42 54 4 33"; // no newline at the end
    const ProgramText parsed = parse_program_text(text, "prog.txt");
    EXPECT_EQ(parsed.layout, "ode");
    const Program expected = {{55, 51, 3, 42}, {1, 2, 1, 30}, {3, 7, 6, 27}, {42, 54, 4, 33}};
    EXPECT_EQ(parsed.program, expected);
    EXPECT_EQ(parsed.lines, (std::vector<int>{4, 5, 8, 9}));
}

TEST(TextFormat, KeepsTheFieldOrderOfThePaper) {
    // {55, 51, 3, 42} is r42 = r55 * r51: src1, src2, op, dst.
    const Instruction ins = parse_program_text("55 51 3 42\n", "prog.txt").program.at(0);
    EXPECT_EQ(ins.src1, 55);
    EXPECT_EQ(ins.src2, 51);
    EXPECT_EQ(ins.op, 3);
    EXPECT_EQ(ins.dst, 42);
}

TEST(TextFormat, AcceptsWindowsLineEndings) {
    const ProgramText parsed = parse_program_text("# layout: evodyn\r\n1 2 1 15\r\n", "p");
    EXPECT_EQ(parsed.layout, "evodyn");
    EXPECT_EQ(parsed.program, (Program{{1, 2, 1, 15}}));
}

TEST(TextFormat, ReadsTheLayoutHeaderWhateverTheWhitespace) {
    EXPECT_EQ(parse_program_text("#layout:evodyn\n", "p").layout, "evodyn");
    EXPECT_EQ(parse_program_text("  #   layout  :  evodyn \t\n", "p").layout, "evodyn");
    EXPECT_EQ(parse_program_text("1 2 1 30\n# layout: ode\n", "p").layout, "ode");
}

TEST(TextFormat, TreatsOtherCommentsAsComments) {
    EXPECT_EQ(parse_program_text("# layout notes: none\n# layouts: many\n", "p").layout, "");
    // A header is a whole comment line, not a comment after an instruction.
    const ProgramText parsed = parse_program_text("1 2 1 30 # layout: ode\n", "p");
    EXPECT_EQ(parsed.layout, "");
    EXPECT_EQ(parsed.program.size(), 1u);
}

TEST(TextFormat, IgnoresTheExportsProvenanceAndRealLines) {
    // What `strider export --format text` writes in EvoDyn mode, shortened: the program
    // is the two instructions, the rest comments.
    const LoadedProgram loaded =
        load_program_text("# exported from run.h5, deme 0, champion id 5 (origin deme 0), "
                          "fitness 1.25 at tournament 40\n"
                          "# strider program\n# layout: evodyn\n1 2 1 15\n60 61 3 59\n"
                          "# reals: the 84 reals of EvoDyn mode (A_i, k_i, δ_i, then their "
                          "rate constants c), one a line\n"
                          "# real A_1 = 12.5\n# real k_1 = -0.0\n# real c(δ_14) = 1e-300\n",
                          "e.txt");
    EXPECT_EQ(loaded.layout->name, "evodyn");
    EXPECT_EQ(loaded.program, (Program{{1, 2, 1, 15}, {60, 61, 3, 59}}));
}

TEST(TextFormat, ReportsTheLineOfASecondLayoutHeader) {
    EXPECT_EQ(parse_error("# layout: ode\n1 2 1 30\n\n# layout: ode\n"),
              "prog.txt:4: second layout header (the first is on line 1)");
}

TEST(TextFormat, ReportsALayoutHeaderWithoutOneName) {
    EXPECT_EQ(parse_error("\n# layout:\n"),
              "prog.txt:2: layout header names no layout (layouts: ode, evodyn, ode with "
              "+touch, +tilt, +clock, or evodyn with +tilt, +clock (in that order))");
    EXPECT_EQ(parse_error("# layout: ode evodyn\n"),
              "prog.txt:1: layout header must name one layout, found 'ode evodyn'");
}

TEST(TextFormat, ReportsTheLineOfAnInstructionWithTooFewIntegers) {
    EXPECT_EQ(parse_error("# layout: ode\n1 2 1 30\n55 51 3\n"),
              "prog.txt:3: expected 4 integers (src1 src2 op dst), found 3");
}

TEST(TextFormat, ReportsTheLineOfAnInstructionWithTooManyIntegers) {
    EXPECT_EQ(parse_error("1 2 1 30 31 # five\n"),
              "prog.txt:1: expected 4 integers (src1 src2 op dst), found 5");
    EXPECT_EQ(parse_error("55,51,3,42\n"),
              "prog.txt:1: expected 4 integers (src1 src2 op dst), found 1");
}

TEST(TextFormat, RejectsFieldsThatAreNotPlainDecimalIntegers) {
    EXPECT_EQ(parse_error("\n\n1 2 3.5 30\n"),
              "prog.txt:3: op '3.5' is not a decimal integer 0…255");
    EXPECT_EQ(parse_error("x 2 1 30\n"), "prog.txt:1: src1 'x' is not a decimal integer 0…255");
    EXPECT_EQ(parse_error("1 +-1 1 30\n"), "prog.txt:1: src2 '+-1' is not a decimal integer 0…255");
    EXPECT_EQ(parse_error("1 +2 1 30\n"), "prog.txt:1: src2 '+2' is not a decimal integer 0…255");
    EXPECT_EQ(parse_error("1 2 1 -1\n"), "prog.txt:1: dst '-1' is not a decimal integer 0…255");
    EXPECT_EQ(parse_error("1 2 1 30x\n"), "prog.txt:1: dst '30x' is not a decimal integer 0…255");
    EXPECT_EQ(parse_error("1 2 1 0x1e\n"), "prog.txt:1: dst '0x1e' is not a decimal integer 0…255");
}

TEST(TextFormat, RejectsIntegersAbove255) {
    EXPECT_EQ(parse_error("1 2 1 256\n"), "prog.txt:1: dst 256 is out of range 0…255");
    EXPECT_EQ(parse_error("1 99999999999999999999 1 30\n"),
              "prog.txt:1: src2 99999999999999999999 is out of range 0…255");
    EXPECT_EQ(parse_program_text("0 255 0 255\n", "p").program, (Program{{0, 255, 0, 255}}));
}

TEST(TextFormat, TakesTheLayoutFromTheHeader) {
    const LoadedProgram loaded = load_program_text("# layout: evodyn\n1 2 1 15\n", "prog.txt");
    ASSERT_NE(loaded.layout, nullptr);
    EXPECT_EQ(loaded.layout->name, "evodyn");
    EXPECT_EQ(loaded.program, (Program{{1, 2, 1, 15}}));
}

TEST(TextFormat, TakesTheLayoutFromTheArgumentWhenThereIsNoHeader) {
    const LoadedProgram loaded = load_program_text("1 2 1 15\n", "prog.txt", "evodyn");
    ASSERT_NE(loaded.layout, nullptr);
    EXPECT_EQ(loaded.layout->name, "evodyn");
}

TEST(TextFormat, AcceptsAnArgumentThatAgreesWithTheHeader) {
    const LoadedProgram loaded = load_program_text("# layout: ode\n1 2 1 30\n", "prog.txt", "ode");
    ASSERT_NE(loaded.layout, nullptr);
    EXPECT_EQ(loaded.layout->name, "ode");
}

TEST(TextFormat, RefusesAnArgumentThatContradictsTheHeader) {
    EXPECT_EQ(load_error("# layout: evodyn\n1 2 1 30\n", "ode"),
              "prog.txt: header says layout evodyn but --layout ode was given");
}

TEST(TextFormat, RefusesAProgramWithNoLayout) {
    EXPECT_EQ(load_error("1 2 1 30\n"),
              "prog.txt: no layout: add a '# layout: ode' header or "
              "pass --layout (layouts: ode, evodyn, ode with +touch, +tilt, +clock, or evodyn with "
              "+tilt, +clock (in that order))");
}

TEST(TextFormat, NamesTheFileOfAnUnknownLayoutInTheHeader) {
    const std::string e = layout_error("# layout: mars\n1 2 1 30\n");
    EXPECT_EQ(e.rfind("prog.txt: ", 0), 0u) << e;
    EXPECT_NE(e.find("mars"), std::string::npos) << e;
    EXPECT_NE(e.find("ode, evodyn"), std::string::npos) << e;
}

TEST(TextFormat, ReportsAnUnknownLayoutArgumentWithoutTheFile) {
    const std::string e = layout_error("1 2 1 30\n", "mars");
    EXPECT_NE(e.find("mars"), std::string::npos) << e;
    EXPECT_EQ(e.find("prog.txt"), std::string::npos) << e;
}

TEST(TextFormat, NamesLineAndInstructionOfAWriteToASensorRegister) {
    const std::string e = load_error("# layout: ode\n1 2 1 30\n\n55 51 3 60\n");
    EXPECT_EQ(e, "prog.txt:4: instruction 2: " + instruction_error({55, 51, 3, 60}, ode_layout()));
    EXPECT_EQ(e.rfind("prog.txt:4: instruction 2: dst r60 ", 0), 0u) << e;
    EXPECT_NE(e.find("r27–r52"), std::string::npos) << e;
}

TEST(TextFormat, NamesLineAndFieldOfARegisterOutsideTheLayout) {
    const std::string e = load_error("# layout: ode\n68 51 3 42\n");
    EXPECT_EQ(e, "prog.txt:2: instruction 1: " + instruction_error({68, 51, 3, 42}, ode_layout()));
    EXPECT_EQ(e.rfind("prog.txt:2: instruction 1: src1 r68 ", 0), 0u) << e;
    // r68 exists in evodyn (a touch sensor), so the same line is valid there.
    EXPECT_EQ(load_error("# layout: evodyn\n68 51 3 42\n"), "");
}

TEST(TextFormat, NamesLineAndFieldOfAnUnknownOperator) {
    const std::string e = load_error("# layout: ode\n1 2 1 30\n1 2 8 30\n");
    EXPECT_EQ(e.rfind("prog.txt:3: instruction 2: op 8 ", 0), 0u) << e;
    const std::string zero = load_error("# layout: ode\n1 2 0 30\n");
    EXPECT_EQ(zero.rfind("prog.txt:2: instruction 1: op 0 ", 0), 0u) << zero;
}

TEST(TextFormat, NamesLineAndFieldOfRegisterZero) {
    const std::string src2 = load_error("# layout: ode\n1 0 1 30\n");
    EXPECT_EQ(src2.rfind("prog.txt:2: instruction 1: src2 r0 ", 0), 0u) << src2;
    const std::string dst = load_error("# layout: ode\n# a comment\n1 2 1 0\n");
    EXPECT_EQ(dst.rfind("prog.txt:3: instruction 1: dst r0 ", 0), 0u) << dst;
}

TEST(TextFormat, AcceptsAnEmptyProgram) {
    const LoadedProgram loaded = load_program_text("# layout: ode\n# nothing yet\n", "prog.txt");
    EXPECT_TRUE(loaded.program.empty());
    EXPECT_EQ(load_program_text("", "prog.txt", "evodyn").program.size(), 0u);
}

TEST(TextFormat, WritesTheCanonicalText) {
    const Program program = {{55, 51, 3, 42}, {3, 7, 6, 27}};
    EXPECT_EQ(format_program_text(program, ode_layout()),
              "# strider program\n# layout: ode\n55 51 3 42\n3 7 6 27\n");
    EXPECT_EQ(format_program_text({}, evodyn_layout()), "# strider program\n# layout: evodyn\n");
}

TEST(TextFormat, RoundTripsRandomProgramsThroughText) {
    for (const RegisterLayout* layout : {&ode_layout(), &evodyn_layout()}) {
        for (std::uint64_t seed = 1; seed <= 20; ++seed) {
            Rng rng(seed);
            const Program program = random_program(*layout, 40, rng);
            const std::string text = format_program_text(program, *layout);
            const ProgramText parsed = parse_program_text(text, "p");
            EXPECT_EQ(parsed.program, program) << layout->name << " seed " << seed;
            EXPECT_EQ(parsed.layout, layout->name);
            const LoadedProgram loaded = load_program_text(text, "p");
            EXPECT_EQ(loaded.program, program);
            EXPECT_EQ(loaded.layout->name, layout->name);
            EXPECT_EQ(format_program_text(loaded.program, *loaded.layout), text);
        }
    }
}

TEST(TextFormat, RoundTripsCanonicalTextThroughAProgram) {
    const std::string canonical = "# strider program\n"
                                  "# layout: evodyn\n"
                                  "60 61 3 15\n"
                                  "63 64 7 59\n"
                                  "15 1 4 15\n"
                                  "70 70 5 56\n";
    const LoadedProgram loaded = load_program_text(canonical, "p");
    EXPECT_EQ(loaded.program.size(), 4u);
    EXPECT_EQ(format_program_text(loaded.program, *loaded.layout), canonical);
}

TEST(TextFormat, LoadsAProgramFile) {
    const TempDir dir("strider_text_format");
    const std::filesystem::path file = dir.path() / "walker.txt";
    std::ofstream(file) << "# layout: ode\n55 51 3 42\n";
    const LoadedProgram loaded = load_program_file(file);
    EXPECT_EQ(loaded.program, (Program{{55, 51, 3, 42}}));
    EXPECT_EQ(loaded.layout->name, "ode");
}

TEST(TextFormat, NamesTheFileInItsErrors) {
    const TempDir dir("strider_text_format");
    const std::filesystem::path file = dir.path() / "bad.txt";
    std::ofstream(file) << "# layout: ode\n55 51 3\n";
    try {
        load_program_file(file);
        FAIL() << "no error";
    } catch (const ProgramError& e) {
        EXPECT_EQ(std::string(e.what()),
                  file.string() + ":2: expected 4 integers (src1 src2 op dst), found 3");
    }
}

TEST(TextFormat, ReportsAMissingFile) {
    const TempDir dir("strider_text_format");
    const std::filesystem::path file = dir.path() / "missing.txt";
    try {
        load_program_file(file);
        FAIL() << "no error";
    } catch (const ProgramError& e) {
        EXPECT_EQ(std::string(e.what()),
                  "cannot read " + file.string() + ": " + std::generic_category().message(ENOENT));
    }
}

TEST(TextFormat, RefusesADirectory) {
    const TempDir dir("strider_text_format");
    try {
        load_program_file(dir.path());
        FAIL() << "no error";
    } catch (const ProgramError& e) {
        EXPECT_EQ(std::string(e.what()), "cannot read " + dir.path().string() + ": is a directory");
    }
}

} // namespace
} // namespace strider::lgp
