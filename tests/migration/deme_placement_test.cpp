// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Demes dealt to ranks, and the address in front of a deme-to-deme message.

#include "migration/addressed_bytes.hpp"
#include "migration/codec.hpp"
#include "migration/deme_placement.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

namespace strider::migration {
namespace {

using Demes = std::vector<int>;

TEST(DemePlacement, DealsDemesRoundTheRanks) {
    const DemePlacement placement(10, 4);
    EXPECT_EQ(placement.demes_of(0), (Demes{0, 4, 8}));
    EXPECT_EQ(placement.demes_of(1), (Demes{1, 5, 9}));
    EXPECT_EQ(placement.demes_of(3), (Demes{3, 7}));
    for (int d = 0; d < 10; ++d) {
        const Demes held = placement.demes_of(placement.owner(d));
        EXPECT_NE(std::find(held.begin(), held.end(), d), held.end()) << d;
    }
}

TEST(DemePlacement, OneRankHoldsEveryDemeAndOneDemeARankIsTheClassicLayout) {
    EXPECT_EQ(DemePlacement(4, 1).demes_of(0), (Demes{0, 1, 2, 3}));
    const DemePlacement classic(3, 3);
    for (int r = 0; r < 3; ++r) {
        EXPECT_EQ(classic.demes_of(r), Demes{r});
        EXPECT_EQ(classic.owner(r), r);
    }
}

TEST(DemePlacement, ADedicatedCollectorHoldsNoDemeAndTheOthersShareThem) {
    const DemePlacement placement(5, 3, 1);
    EXPECT_EQ(placement.deme_ranks(), 2);
    EXPECT_EQ(placement.demes_of(0), Demes{});
    EXPECT_EQ(placement.demes_of(1), (Demes{0, 2, 4}));
    EXPECT_EQ(placement.demes_of(2), (Demes{1, 3}));
    EXPECT_EQ(placement.owner(4), 1);
    EXPECT_EQ(placement.owner(3), 2);
    EXPECT_THROW(DemePlacement(1, 1, 1), std::invalid_argument); // no rank left for demes
    EXPECT_THROW(DemePlacement(1, 3, 1), std::invalid_argument); // rank 2 would have none
}

TEST(DemePlacement, RefusesARankWithoutADemeAndNamesOutOfRange) {
    EXPECT_THROW(DemePlacement(2, 3), std::invalid_argument);
    EXPECT_THROW(DemePlacement(2, 0), std::invalid_argument);
    const DemePlacement placement(4, 2);
    EXPECT_THROW((void)placement.owner(4), std::out_of_range);
    EXPECT_THROW((void)placement.owner(-1), std::out_of_range);
    EXPECT_THROW((void)placement.demes_of(2), std::out_of_range);
}

TEST(AddressedBytes, CarriesBothDemesAndThePayloadUnchanged) {
    const std::string payload("migrants\0with a zero", 20);
    const AddressedBytes back = read_address(address(7, 300, payload), 301);
    EXPECT_EQ(back.source, 7);
    EXPECT_EQ(back.destination, 300);
    EXPECT_EQ(back.payload, payload);
    EXPECT_EQ(read_address(address(1, 0, ""), 2).payload, "");
}

TEST(AddressedBytes, RefusesAShortMessageAndDemesOutsideTheRun) {
    EXPECT_THROW(read_address(std::string(7, '\0'), 4), CodecError);
    EXPECT_THROW(read_address(address(4, 0, "x"), 4), CodecError);
    EXPECT_THROW(read_address(address(0, 4, "x"), 4), CodecError);
    EXPECT_THROW(address(-1, 0, "x"), std::invalid_argument);
}

} // namespace
} // namespace strider::migration
