// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Tests of the C export: its text, strict C99 compilation, and bit-for-bit agreement with the VRM.

#include "lgp/c_export.hpp"

#include "lgp/errors.hpp"
#include "lgp/random.hpp"
#include "lgp/text_format.hpp"
#include "lgp/variation.hpp"
#include "lgp/vrm.hpp"

#include "support/temp_dir.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include <dlfcn.h>

namespace strider::lgp {
namespace {

using ExportedFunction = void (*)(double*);

using strider::testing::TempDir;

// A shared library opened for the duration of a test.
class Library {
public:
    explicit Library(const std::filesystem::path& path)
        : handle_(::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL)) {}
    ~Library() {
        if (handle_ != nullptr) {
            ::dlclose(handle_);
        }
    }
    Library(const Library&) = delete;
    Library& operator=(const Library&) = delete;
    bool is_open() const { return handle_ != nullptr; }
    ExportedFunction function(const std::string& name) const {
        return std::bit_cast<ExportedFunction>(::dlsym(handle_, name.c_str()));
    }

private:
    void* handle_;
};

std::string quoted(const std::filesystem::path& path) {
    return "'" + path.string() + "'";
}

void write_file(const std::filesystem::path& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
    ASSERT_TRUE(out.good()) << path;
}

struct Case {
    const RegisterLayout* layout;
    Program program;
};

// Branch-heavy programs over a few registers, so that comparisons often meet equal
// values, writes are read again soon and branches form chains, also at the end.
Program branchy_program(const RegisterLayout& layout, Rng& rng, double p_branch, double p_div) {
    std::vector<int> pool;
    for (int k = 0; k < 6; ++k) {
        pool.push_back(rng.uniform_int(1, layout.count));
        pool.push_back(rng.uniform_int(layout.calculation.first, layout.calculation.last));
    }
    const auto pick = [&] { return pool[rng.below(pool.size())]; };
    Program program;
    const int length = rng.uniform_int(1, 40);
    for (int k = 0; k < length; ++k) {
        Instruction ins;
        if (rng.bernoulli(p_branch)) {
            ins.op = static_cast<std::uint8_t>(rng.uniform_int(6, 7));
        } else if (rng.bernoulli(p_div)) {
            ins.op = 4;
        } else {
            ins.op = static_cast<std::uint8_t>(rng.uniform_int(1, 5));
        }
        ins.src1 = static_cast<std::uint8_t>(pick());
        ins.src2 = static_cast<std::uint8_t>(pick());
        ins.dst = static_cast<std::uint8_t>(
            rng.uniform_int(layout.calculation.first, layout.calculation.last));
        if (rng.bernoulli(0.5)) {
            // Often into the pool, so that the next instructions read it.
            const int r = pick();
            if (layout.writable(r)) {
                ins.dst = static_cast<std::uint8_t>(r);
            }
        }
        program.push_back(ins);
    }
    // A branch as the last or second-to-last instruction jumps to the end.
    for (int k = rng.uniform_int(0, 2); k > 0; --k) {
        program.push_back({static_cast<std::uint8_t>(pick()), static_cast<std::uint8_t>(pick()),
                           static_cast<std::uint8_t>(rng.uniform_int(6, 7)),
                           static_cast<std::uint8_t>(layout.calculation.first)});
    }
    return program;
}

std::vector<Case> differential_cases() {
    std::vector<Case> cases;
    for (const RegisterLayout* layout : {&ode_layout(), &evodyn_layout()}) {
        Rng rng(2007, layout->count);
        for (int k = 0; k < 60; ++k) {
            cases.push_back({layout, random_program(*layout, 1 + k % 40, rng)});
        }
        for (int k = 0; k < 50; ++k) {
            cases.push_back({layout, branchy_program(*layout, rng, 0.5, 0.2)});
        }
        for (int k = 0; k < 20; ++k) {
            cases.push_back({layout, branchy_program(*layout, rng, 0.8, 0.1)});
        }
        for (int k = 0; k < 20; ++k) {
            cases.push_back({layout, branchy_program(*layout, rng, 0.2, 0.7)});
        }
    }
    // By hand: the empty program, branches at the end, chains, a destination that is a source.
    const RegisterLayout* ode = &ode_layout();
    cases.push_back({ode, {}});
    cases.push_back({ode, {{1, 2, 6, 27}}});
    cases.push_back({ode, {{1, 2, 7, 27}, {3, 4, 6, 27}}});
    cases.push_back({ode, {{27, 28, 1, 27}, {1, 2, 6, 27}, {1, 1, 1, 30}}});
    cases.push_back({ode,
                     {{1, 2, 6, 27},
                      {2, 3, 7, 27},
                      {3, 4, 6, 27},
                      {4, 5, 7, 27},
                      {5, 6, 6, 27},
                      {53, 54, 1, 40},
                      {40, 40, 3, 41}}});
    cases.push_back({ode,
                     {{27, 27, 4, 27},
                      {28, 29, 2, 28},
                      {28, 28, 4, 28},
                      {29, 29, 3, 29},
                      {30, 1, 5, 30},
                      {31, 31, 1, 31}}});
    return cases;
}

// Register files that reach the corners: zeros of both signs (protected division),
// equal values (> against <=), infinities and the machine's own NaN.
std::vector<double> input_registers(const RegisterLayout& layout, int kind, Rng& rng) {
    // NaN made at run time, so it has the bits every arithmetic NaN here has: then
    // the NaN an operation passes on does not depend on which operand the compiler
    // put first.
    volatile double infinity = std::numeric_limits<double>::infinity();
    const double nan = infinity - infinity;
    const double specials[] = {0.0,   -0.0,   1.0,     -1.0,  infinity, -infinity, nan,
                               1e308, 1e-310, -1e-310, 0.001, 0.1,      3.0,       -2.5};
    std::vector<double> r(static_cast<std::size_t>(layout.count));
    for (double& x : r) {
        x = 4.0 * rng.uniform01() - 2.0;
    }
    switch (kind % 4) {
    case 0: // the run's own loading: constants, and calculation registers by the layout's rule
        load_registers(layout, r);
        break;
    case 1: // half the registers zero, of either sign
        for (double& x : r) {
            if (rng.bernoulli(0.5)) {
                x = rng.bernoulli(0.5) ? 0.0 : -0.0;
            }
        }
        break;
    case 2: // special values
        for (double& x : r) {
            if (rng.bernoulli(0.5)) {
                x = specials[rng.below(std::size(specials))];
            }
        }
        break;
    case 3: // few distinct values, so comparisons meet equal operands
        for (double& x : r) {
            x = static_cast<double>(rng.uniform_int(-1, 1));
        }
        break;
    }
    return r;
}

TEST(CExport, ComputesTheSameRegistersAsTheVrmBitForBit) {
    const std::vector<Case> cases = differential_cases();
    ASSERT_GE(cases.size(), 200u);

    const TempDir dir("strider_c_export");
    std::string source;
    for (std::size_t k = 0; k < cases.size(); ++k) {
        source += export_c(cases[k].program, *cases[k].layout, "p" + std::to_string(k));
    }
    const std::filesystem::path c_file = dir.path() / "programs.c";
    const std::filesystem::path library = dir.path() / "programs.so";
    write_file(c_file, source);
    const std::string command = std::string(STRIDER_C_COMPILER) +
                                " -std=c99 -O1 -ffp-contract=off -fPIC -shared -o " +
                                quoted(library) + " " + quoted(c_file) + " -lm";
    ASSERT_EQ(std::system(command.c_str()), 0) << command;
    const Library lib(library);
    ASSERT_TRUE(lib.is_open()) << ::dlerror();

    Rng rng(42);
    std::size_t runs = 0;
    std::size_t runs_with_a_skip = 0;
    std::size_t protected_divisions = 0;
    for (std::size_t k = 0; k < cases.size(); ++k) {
        const Case& c = cases[k];
        const ExportedFunction function = lib.function("p" + std::to_string(k));
        ASSERT_NE(function, nullptr) << "p" << k;
        const DecodedProgram decoded(c.program, *c.layout);
        for (int kind = 0; kind < 8; ++kind) {
            const std::vector<double> input = input_registers(*c.layout, kind, rng);
            std::vector<double> by_vrm = input;
            std::vector<double> by_c = input;
            const std::size_t executed = run(decoded, by_vrm);
            function(by_c.data());
            ++runs;
            runs_with_a_skip += executed < c.program.size() ? 1 : 0;
            for (std::size_t i = 0; i < input.size(); ++i) {
                protected_divisions += by_vrm[i] == 1e8 && input[i] != 1e8 ? 1 : 0;
                ASSERT_EQ(std::bit_cast<std::uint64_t>(by_c[i]),
                          std::bit_cast<std::uint64_t>(by_vrm[i]))
                    << "r" << i + 1 << " after p" << k << " on input kind " << kind << ": C gives "
                    << by_c[i] << ", VRM " << by_vrm[i] << "\n"
                    << format_program_text(c.program, *c.layout);
            }
        }
    }
    // The corners were reached, not only the straight paths.
    EXPECT_GT(runs_with_a_skip, runs / 4);
    EXPECT_LT(runs_with_a_skip, runs);
    EXPECT_GT(protected_divisions, 100u);
}

TEST(CExport, CompilesWithoutWarningsAsStrictC99) {
    const TempDir dir("strider_c_export");
    const Program every_op = {{55, 51, 1, 42}, {55, 51, 2, 42}, {55, 51, 3, 42}, {42, 51, 4, 42},
                              {42, 1, 5, 43},  {3, 7, 6, 27},   {3, 7, 7, 27},   {1, 2, 1, 30},
                              {3, 4, 7, 27},   {5, 6, 6, 27}};
    const std::vector<Program> programs = {every_op, {}, {{1, 2, 6, 27}}};
    for (std::size_t k = 0; k < programs.size(); ++k) {
        const std::filesystem::path c_file = dir.path() / ("export" + std::to_string(k) + ".c");
        write_file(c_file, export_c(programs[k], ode_layout()));
        const std::string command = std::string(STRIDER_C_COMPILER) +
                                    " -std=c99 -Wall -Wextra -pedantic -Werror -c -o " +
                                    quoted(dir.path() / "export.o") + " " + quoted(c_file);
        EXPECT_EQ(std::system(command.c_str()), 0) << command;
    }
}

TEST(CExport, DeclaresTheFunctionOverTheLayoutsRegisters) {
    const std::string c = export_c({{55, 51, 3, 42}}, ode_layout());
    EXPECT_NE(c.find("#include <math.h>\n"), std::string::npos);
    EXPECT_NE(c.find("\nvoid strider_program(double r[67])\n{\n"), std::string::npos) << c;
    EXPECT_NE(c.find("r[i-1] holds ri"), std::string::npos) << c;
    EXPECT_NE(export_c({}, evodyn_layout(), "gait").find("\nvoid gait(double r[70])\n"),
              std::string::npos);
}

TEST(CExport, WritesOneStatementPerInstructionWithItsListingAsComment) {
    const std::string c =
        export_c({{55, 51, 3, 42}, {55, 51, 4, 42}, {55, 51, 5, 43}}, ode_layout());
    EXPECT_NE(c.find("    r[41] = r[54] * r[50]; /* 1: r42 = r55 * r51 */\n"), std::string::npos)
        << c;
    EXPECT_NE(
        c.find("    r[41] = (r[50] == 0.0) ? 1e8 : r[54] / r[50]; /* 2: r42 = r55 / r51 */\n"),
        std::string::npos)
        << c;
    EXPECT_NE(c.find("    r[42] = sin(r[54]); /* 3: r43 = sin(r55) */\n"), std::string::npos) << c;
    const std::string body = c.substr(c.find("\n{\n"));
    EXPECT_EQ(body.find("skip_"), std::string::npos) << "a label without a branch: " << c;
}

TEST(CExport, TurnsAFalseBranchIntoAJumpOverTheNextInstruction) {
    const std::string c =
        export_c({{3, 7, 6, 27}, {3, 7, 7, 27}, {1, 2, 1, 30}, {1, 2, 2, 31}}, ode_layout());
    EXPECT_NE(c.find("    if (!(r[2] > r[6])) goto skip_3; /* 1: if (r3 > r7) */\n"
                     "    if (!(r[2] <= r[6])) goto skip_4; /* 2: if (r3 <= r7) */\n"
                     "skip_3: ;\n"
                     "    r[29] = r[0] + r[1]; /* 3: r30 = r1 + r2 */\n"
                     "skip_4: ;\n"
                     "    r[30] = r[0] - r[1]; /* 4: r31 = r1 - r2 */\n}\n"),
              std::string::npos)
        << c;
}

TEST(CExport, JumpsToTheEndFromABranchNearTheEnd) {
    const std::string c = export_c({{1, 2, 1, 30}, {3, 7, 6, 27}, {3, 7, 7, 27}}, ode_layout());
    EXPECT_NE(c.find("goto skip_4;"), std::string::npos) << c;
    EXPECT_NE(c.find("\nskip_4: ;\n}\n"), std::string::npos) << c;
    EXPECT_EQ(c.find("skip_4: ;"), c.rfind("skip_4: ;")) << "one label for two jumps: " << c;
}

TEST(CExport, RefusesAFunctionNameThatIsNotACIdentifier) {
    for (const char* name :
         {"", "1abc", "a-b", "gait program", "ä", "int", "while", "__x", "_X", "sin", "main"}) {
        EXPECT_THROW(export_c({}, ode_layout(), name), ProgramError) << "'" << name << "'";
    }
    EXPECT_NO_THROW(export_c({}, ode_layout(), "_gait_2"));
}

TEST(CExport, RefusesAnInvalidProgram) {
    try {
        export_c({{1, 2, 1, 30}, {55, 51, 3, 60}}, ode_layout());
        FAIL() << "no error";
    } catch (const ProgramError& e) {
        EXPECT_EQ(std::string(e.what()).rfind("instruction 2: dst r60 ", 0), 0u) << e.what();
    }
}

} // namespace
} // namespace strider::lgp
