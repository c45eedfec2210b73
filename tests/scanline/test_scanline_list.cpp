#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "scanline/scanline_list.h"

namespace hexray {
namespace {

ScreenFootprint rect(int c0, int c1, int r0, int r1) { return ScreenFootprint{c0, c1, r0, r1}; }

std::set<ElementId> as_set(std::span<const ElementId> s) { return {s.begin(), s.end()}; }

TEST(ScanlineList, FilesElementsUnderTheirFirstScanline) {
    const ScanlineList list({rect(0, 1, 2, 5), rect(0, 1, 0, 0), rect(3, 4, 2, 3), ScreenFootprint{}}, 8);
    EXPECT_EQ(as_set(list.starting_at(0)), (std::set<ElementId>{1}));
    EXPECT_TRUE(list.starting_at(1).empty());
    EXPECT_EQ(as_set(list.starting_at(2)), (std::set<ElementId>{0, 2}));
    // The empty footprint is filed nowhere.
    std::size_t filed = 0;
    for (int r = 0; r < 8; ++r) filed += list.starting_at(r).size();
    EXPECT_EQ(filed, 3u);
}

TEST(ActiveList, GainsAndDropsElementsAsScanlinesAdvance) {
    const ScanlineList list({rect(0, 1, 2, 5), rect(0, 1, 0, 0), rect(3, 4, 2, 3)}, 8);
    ActiveList active;
    active.start(list, 0);
    EXPECT_EQ(as_set(active.elements()), (std::set<ElementId>{1}));
    active.advance(list);
    EXPECT_TRUE(active.elements().empty());
    active.advance(list);
    EXPECT_EQ(as_set(active.elements()), (std::set<ElementId>{0, 2}));
    active.advance(list);
    active.advance(list);
    EXPECT_EQ(active.row(), 4);
    EXPECT_EQ(as_set(active.elements()), (std::set<ElementId>{0}));
}

TEST(ActiveList, StartingMidwayEqualsAdvancingFromTheTop) {
    std::mt19937 rng(3);
    std::uniform_int_distribution<int> row(0, 63), len(0, 10);
    std::vector<ScreenFootprint> footprints;
    for (int i = 0; i < 500; ++i) {
        const int r0 = row(rng);
        footprints.push_back(rect(0, 0, r0, std::min(63, r0 + len(rng))));
    }
    const ScanlineList list(footprints, 64);
    ActiveList walked;
    walked.start(list, 0);
    for (int r = 1; r < 64; ++r) {
        walked.advance(list);
        ActiveList fresh;
        fresh.start(list, r);
        EXPECT_EQ(as_set(walked.elements()), as_set(fresh.elements())) << "row " << r;
        std::set<ElementId> expected;
        for (std::size_t e = 0; e < footprints.size(); ++e)
            if (footprints[e].row_min <= r && footprints[e].row_max >= r) expected.insert(static_cast<ElementId>(e));
        EXPECT_EQ(as_set(fresh.elements()), expected);
    }
}

TEST(PixelCandidates, ListsExactlyTheElementsCoveringEachColumn) {
    const ScanlineList list({rect(0, 3, 0, 0), rect(2, 2, 0, 0), rect(5, 9, 0, 0)}, 1);
    ActiveList active;
    active.start(list, 0);
    PixelCandidates candidates;
    candidates.build(active, list, 10);
    EXPECT_EQ(as_set(candidates.at(0)), (std::set<ElementId>{0}));
    EXPECT_EQ(as_set(candidates.at(2)), (std::set<ElementId>{0, 1}));
    EXPECT_TRUE(candidates.at(4).empty());
    EXPECT_EQ(as_set(candidates.at(9)), (std::set<ElementId>{2}));
    EXPECT_TRUE(candidates.at(10).empty());  // past the image
}

}  // namespace
}  // namespace hexray
