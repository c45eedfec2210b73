// resample/carving: M §4.3's node ranges become the sampler's cell ranges.

#include <gtest/gtest.h>

#include "core/error.h"
#include "resample/carving.h"

namespace hexray {
namespace {

TEST(Carving, InclusiveNodeRangesBecomeHalfOpenCellRanges) {
    NodeRanges r;
    r.axes[0] = std::array<std::size_t, 2>{2, 5};
    r.axes[2] = std::array<std::size_t, 2>{0, 1};
    const CellRange c = carve_cells(r, {10, 4, 3});
    EXPECT_EQ(c.i0, 2u);
    EXPECT_EQ(c.i1, 5u);  // cells 2, 3, 4: between nodes 2 and 5
    EXPECT_EQ(c.j0, 0u);  // no range: the whole axis, cells 0..2
    EXPECT_EQ(c.j1, 3u);
    EXPECT_EQ(c.k0, 0u);
    EXPECT_EQ(c.k1, 1u);
    EXPECT_EQ(carved_dims(c), (GridDims{4, 4, 2}));
}

TEST(Carving, TheWholeGridIsEveryCell) {
    const CellRange c = carve_cells(NodeRanges{}, {40, 32, 32});
    EXPECT_EQ(carved_dims(c), (GridDims{40, 32, 32}));
    const CellRange all = all_cells({40, 32, 32});
    EXPECT_EQ(all.i1, 39u);
    EXPECT_EQ(all.k1, 31u);
}

TEST(Carving, RangesPastTheGridOrWithoutACellAreRefused) {
    NodeRanges past;
    past.axes[1] = std::array<std::size_t, 2>{0, 4};
    try {
        carve_cells(past, {10, 4, 3});
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("--carve: j range 0:4 runs past the grid's last node 3"),
                  std::string::npos)
            << e.what();
    }
    NodeRanges single;
    single.axes[0] = std::array<std::size_t, 2>{3, 3};
    EXPECT_THROW(carve_cells(single, {10, 4, 3}), InputError);
    NodeRanges backwards;
    backwards.axes[2] = std::array<std::size_t, 2>{2, 1};
    EXPECT_THROW(carve_cells(backwards, {10, 4, 3}), InputError);
}

}  // namespace
}  // namespace hexray
