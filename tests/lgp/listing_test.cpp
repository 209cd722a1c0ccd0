// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Tests of the readable listing: operator text, numbering, branch indentation, introns.

#include "lgp/listing.hpp"

#include "lgp/errors.hpp"

#include <gtest/gtest.h>

#include <string>

namespace strider::lgp {
namespace {

// ODE layout: every calculation register r27–r52 is an output, so the introns here
// are writes to r30 that the unguarded write in instruction 6 overwrites unread.
const Program branchy = {
    {3, 7, 6, 27},   // 1 if (r3 > r7)        intron: it guards an intron
    {1, 2, 1, 30},   // 2 r30 = r1 + r2       intron: r30 is rewritten by 6 before any read
    {3, 7, 6, 27},   // 3 if (r3 > r7)
    {4, 8, 7, 27},   // 4 if (r4 <= r8)       a chain: indented under 3
    {55, 51, 3, 42}, // 5 r42 = r55 * r51     indented under 3 and 4
    {5, 53, 2, 30},  // 6 r30 = r5 - r53
    {30, 30, 5, 31}, // 7 r31 = sin(r30)
    {42, 54, 4, 33}, // 8 r33 = r42 / r54
};

TEST(Listing, WritesEachOperatorAsInThePaper) {
    EXPECT_EQ(instruction_text({55, 51, 1, 42}), "r42 = r55 + r51");
    EXPECT_EQ(instruction_text({55, 51, 2, 42}), "r42 = r55 - r51");
    EXPECT_EQ(instruction_text({55, 51, 3, 42}), "r42 = r55 * r51");
    EXPECT_EQ(instruction_text({55, 51, 4, 42}), "r42 = r55 / r51");
    EXPECT_EQ(instruction_text({55, 51, 5, 42}), "r42 = sin(r55)");
    EXPECT_EQ(instruction_text({3, 7, 6, 42}), "if (r3 > r7)");
    EXPECT_EQ(instruction_text({3, 7, 7, 42}), "if (r3 <= r7)");
}

TEST(Listing, ShowsAnInvalidOperatorAsTheRawInstruction) {
    EXPECT_EQ(instruction_text({1, 2, 9, 30}), "invalid op 9 {1, 2, 9, 30}");
}

TEST(Listing, IndentsBranchChainsAndMarksIntrons) {
    EXPECT_EQ(format_listing(branchy, ode_layout(), Introns::mark),
              "# layout ode: 8 instructions, 6 effective\n"
              "  1  if (r3 > r7)  # intron\n"
              "  2    r30 = r1 + r2  # intron\n"
              "  3  if (r3 > r7)\n"
              "  4    if (r4 <= r8)\n"
              "  5      r42 = r55 * r51\n"
              "  6  r30 = r5 - r53\n"
              "  7  r31 = sin(r30)\n"
              "  8  r33 = r42 / r54\n");
}

TEST(Listing, OmitsIntronsAndKeepsTheOriginalNumbers) {
    EXPECT_EQ(format_listing(branchy, ode_layout(), Introns::omit),
              "# layout ode: 8 instructions, 6 effective\n"
              "  3  if (r3 > r7)\n"
              "  4    if (r4 <= r8)\n"
              "  5      r42 = r55 * r51\n"
              "  6  r30 = r5 - r53\n"
              "  7  r31 = sin(r30)\n"
              "  8  r33 = r42 / r54\n");
}

TEST(Listing, CountsWritesOutsideTheOutputsAsIntrons) {
    // EvoDyn: r57–r59 are calculation registers but not outputs (r15–r56).
    const Program program = {{60, 61, 3, 57}, {63, 64, 1, 15}};
    EXPECT_EQ(format_listing(program, evodyn_layout(), Introns::mark),
              "# layout evodyn: 2 instructions, 1 effective\n"
              "  1  r57 = r60 * r61  # intron\n"
              "  2  r15 = r63 + r64\n");
}

TEST(Listing, AlignsNumbersToTheWidestOne) {
    const Program program(1000, Instruction{1, 2, 1, 30});
    const std::string listing = format_listing(program, ode_layout(), Introns::mark);
    EXPECT_EQ(listing.rfind("# layout ode: 1000 instructions, 1 effective\n   1  r30 = r1 + r2  "
                            "# intron\n",
                            0),
              0u);
    EXPECT_NE(listing.find("\n 999  r30 = r1 + r2  # intron\n1000  r30 = r1 + r2\n"),
              std::string::npos);
}

TEST(Listing, ListsAnEmptyProgramAsItsHeader) {
    EXPECT_EQ(format_listing({}, ode_layout(), Introns::omit),
              "# layout ode: 0 instructions, 0 effective\n");
}

TEST(Listing, RefusesAnInvalidProgram) {
    EXPECT_THROW(format_listing({{1, 2, 1, 60}}, ode_layout(), Introns::mark), ProgramError);
}

} // namespace
} // namespace strider::lgp
