// --max-memory: sizes as people write them, the estimate's parts, and the
// refusal's message.

#include <fstream>
#include <limits>
#include <string>

#include "app/memory_budget.h"
#include "core/error.h"
#include "gtest/gtest.h"
#include "primitives/curvilinear_volume.h"
#include "support/test_files.h"

namespace hexray {
namespace {

TEST(MemoryBudget, ParsesSizesWithBinaryUnits) {
    EXPECT_EQ(parse_memory_size("4096"), 4096u);
    EXPECT_EQ(parse_memory_size("64K"), 64u << 10);
    EXPECT_EQ(parse_memory_size("512M"), 512u << 20);
    EXPECT_EQ(parse_memory_size("512mb"), 512u << 20);
    EXPECT_EQ(parse_memory_size("2G"), 2ull << 30);
    EXPECT_EQ(parse_memory_size("1.5GiB"), 3ull << 29);
    EXPECT_EQ(parse_memory_size("1T"), 1ull << 40);
    EXPECT_EQ(parse_memory_size("100B"), 100u);
}

TEST(MemoryBudget, RejectsWhatIsNotASize) {
    for (const char* text : {"", "M", "lots", "0", "0.4", "-1G", "12Q", "1GG", "1 G"})
        EXPECT_THROW(parse_memory_size(text), InputError) << text;
}

TEST(MemoryBudget, SizesReadAsPeopleWriteThem) {
    EXPECT_EQ(memory_text(100), "100 bytes");
    EXPECT_EQ(memory_text(1536), "1.5 KiB");
    EXPECT_EQ(memory_text(512u << 20), "512.0 MiB");
    EXPECT_EQ(memory_text(3ull << 30), "3.0 GiB");
}

TEST(MemoryBudget, DefaultLimitIsMemAvailable) {
    std::ifstream meminfo("/proc/meminfo");
    if (!meminfo) GTEST_SKIP() << "no /proc/meminfo";
    EXPECT_GT(available_memory(), 0u);
    EXPECT_LT(available_memory(), std::numeric_limits<std::uint64_t>::max());
    EXPECT_EQ(memory_limit(std::string("1G")), 1ull << 30);
}

TEST(MemoryBudget, AnImageCostsSixteenBytesAPixel) {
    const MemoryEstimate estimate = estimate_render_memory(SceneDescription{}, 640, 480);
    EXPECT_EQ(estimate.bytes, 640u * 480 * 16);
}

// The estimate comes from the scene's descriptions, parsed without loading anything.
SceneDescription described(const std::string& object) {
    return parse_scene(test::write_file(test::fresh_test_dir() / "s.toml", "[[object]]\n" + object));
}

TEST(MemoryBudget, GeneratedCurvilinearGridsCountTheirCellTables) {
    const SceneDescription scene =
        described("type = \"curvilinear_volume\"\nsource = \"generate:warped_box\"\ndims = [100, 100, 100]\n");
    const std::uint64_t nodes = 100 * 100 * 100;
    const MemoryEstimate estimate = estimate_render_memory(scene, 1, 1);
    // Positions as doubles (24 bytes a node) plus the volume's own tables at least.
    EXPECT_GE(estimate.bytes, nodes * (24 + CurvilinearVolume::table_bytes_per_cell()));
    EXPECT_GE(CurvilinearVolume::table_bytes_per_cell(), 2 * sizeof(double) * 8) << "two lazy trilinear fits";
    // The generator's default, 17^3.
    const SceneDescription small = described("type = \"curvilinear_volume\"\nsource = \"generate:warped_box\"\n");
    EXPECT_LT(estimate_render_memory(small, 1, 1).bytes, estimate.bytes);
}

TEST(MemoryBudget, MeshesAndGeneratedVolumesCountFromTheirDescriptions) {
    const SceneDescription sphere = described("type = \"mesh\"\nshape = \"sphere\"\nsegments = 100\n");
    EXPECT_EQ(estimate_render_memory(sphere, 1, 1).bytes, 16u + 100u * 100 * 256);  // segments² triangles
    const SceneDescription volume =
        described("type = \"rectilinear_volume\"\nsource = \"generate:linear\"\ndims = [10, 20, 30]\n");
    EXPECT_EQ(estimate_render_memory(volume, 1, 1).bytes, 16u + 10u * 20 * 30 * 5);  // float and mask a node
}

TEST(MemoryBudget, RefusesWorkAboveTheLimitWithTheEstimate) {
    MemoryEstimate estimate;
    estimate.add("image", 3u << 20);
    EXPECT_NO_THROW(check_memory_budget(estimate, 3u << 20, "scene.toml"));
    try {
        check_memory_budget(estimate, 1u << 20, "scene.toml");
        FAIL() << "not refused";
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(),
                     "scene.toml: the work needs an estimated 3145728 bytes (3.0 MiB) of memory, more than the limit "
                     "of 1048576 bytes (1.0 MiB) (expected a smaller input, or a larger --max-memory)");
    }
}

TEST(MemoryBudget, EstimatesSaturateInsteadOfWrapping) {
    MemoryEstimate estimate;
    estimate.add("a", std::numeric_limits<std::uint64_t>::max() - 1);
    estimate.add("b", 10);
    EXPECT_EQ(estimate.bytes, std::numeric_limits<std::uint64_t>::max());
}

}  // namespace
}  // namespace hexray
