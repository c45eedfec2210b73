// The rectilinear volumes shipped in ../shared/data read to their known sizes
// and values (computed independently from the raw bytes).

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

#include "io/volume/volume_test_support.h"
#include "io/volume_file.h"

namespace hexray {
namespace {

std::filesystem::path shared_file(const char* name) {
    return std::filesystem::path(HEXRAY_SHARED_DATA) / "rectilinear" / name;
}

double mean_of(const std::vector<float>& v) {
    return std::accumulate(v.begin(), v.end(), 0.0) / double(v.size());
}

TEST(VolumeSharedData, IronProteinLegacyVtkIs68CubedBytes) {
    const auto path = shared_file("ironProt.vtk");
    if (!std::filesystem::exists(path)) GTEST_SKIP() << "shared data missing: " << path;
    const auto grid = read_volume(path);
    EXPECT_EQ(grid.dims(), (GridDims{68, 68, 68}));
    EXPECT_EQ(grid.bounds_min(), glm::dvec3(0.0));
    EXPECT_EQ(grid.uniform_spacing(), glm::dvec3(1.0));
    ASSERT_EQ(grid.field_names(), std::vector<std::string>{"scalars"});
    const auto& v = grid.field("scalars").values;
    EXPECT_EQ(*std::min_element(v.begin(), v.end()), 0.0f);
    EXPECT_EQ(*std::max_element(v.begin(), v.end()), 255.0f);
    EXPECT_NEAR(mean_of(v), 13.138258828617952, 1e-9);
    EXPECT_EQ(v[grid.node_index(34, 34, 34)], 131.0f);
    EXPECT_TRUE(grid.all_valid());
}

TEST(VolumeSharedData, HeadMrMetaImageIs48By62By42WithSpacing4) {
    const auto path = shared_file("HeadMRVolume.mhd");
    if (!std::filesystem::exists(path)) GTEST_SKIP() << "shared data missing: " << path;
    const auto grid = read_volume(path);
    EXPECT_EQ(grid.dims(), (GridDims{48, 62, 42}));
    EXPECT_EQ(grid.uniform_spacing(), glm::dvec3(4.0));
    EXPECT_EQ(grid.bounds_max(), glm::dvec3(47 * 4.0, 61 * 4.0, 41 * 4.0));
    const auto& v = grid.field("scalars").values;
    EXPECT_EQ(*std::min_element(v.begin(), v.end()), 0.0f);
    EXPECT_EQ(*std::max_element(v.begin(), v.end()), 255.0f);
    EXPECT_NEAR(mean_of(v), 24.46822196620584, 1e-9);
    EXPECT_EQ(v[grid.node_index(24, 31, 21)], 79.0f);
}

TEST(VolumeSharedData, IronProteinSurvivesConversionToEveryWritableFormat) {
    const auto path = shared_file("ironProt.vtk");
    if (!std::filesystem::exists(path)) GTEST_SKIP() << "shared data missing: " << path;
    const auto grid = read_volume(path);
    VolumeWriteOptions options;
    options.value_type = ValueType::UInt8;
    for (const std::string ext : {".vti", ".vtr", ".vtk", ".nrrd", ".nhdr"}) {
        const auto out = testing::temp_path("ironProt_copy" + ext);
        write_volume(out, grid, options);
        SCOPED_TRACE(ext);
        testing::expect_same_grid(grid, read_volume(out));
    }
}

}  // namespace
}  // namespace hexray
