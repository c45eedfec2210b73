// `type = "octree_volume"` in a scene (io/octree_volume_reader.cpp): its keys
// checked with located messages, defaults printed, the scene built into an
// OctreeVolume that renders.

#include <filesystem>
#include <string>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "io/scene_description.h"
#include "primitives/octree_volume.h"
#include "scanline/frame.h"
#include "support/input_errors.h"
#include "support/test_files.h"

namespace hexray {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::StartsWith;

fs::path octree_scene(const std::string& extra) {
    return test::write_file(test::fresh_test_dir() / "s.toml",
                            "[image]\nwidth = 24\nheight = 24\n[[object]]\ntype = \"octree_volume\"\n"
                            "source = \"generate:warped_box\"\ndims = [6, 6, 6]\n" + extra +
                                "[camera]\neye = [3.0, 2.0, 4.0]\nlook_at = [0.0, 0.0, 0.0]\n");
}

std::string parse_error(const fs::path& scene) {
    return test::input_error_of([&] { parse_scene(scene); }, "parse_scene");
}

TEST(OctreeScene, BadKeysGiveLocatedErrors) {
    struct Case {
        std::string line, message;
    };
    const Case cases[] = {
        {"max_samples = 0", ":8:1: key 'max_samples' in [[object]] #1: is 0 (expected an integer from 1 to 1048576)"},
        {"max_samples = 2.5", ":8:15: key 'max_samples' in [[object]] #1: is a float (expected an integer)"},
        {"sampling = \"nodes\"", ":8:1: key 'sampling' in [[object]] #1: is 'nodes' (expected \"leaf\" or \"original\")"},
        {"boundary = \"none\"", ":8:1: key 'boundary' in [[object]] #1: is 'none' (expected \"grid\" or \"empty\")"},
        {"step = -1.0", ":8:1: key 'step' in [[object]] #1: is not positive"},
        {"interpolation = \"cubic\"", ":8:1: key 'interpolation' in [[object]] #1: is 'cubic'"},
        {"strategy = \"walk\"", ":8:1: unknown key 'strategy' in [[object]] #1 (expected one of: type, field, interpolation, max_samples"},
        {"solution = \"q.q\"", ":8:1: key 'solution' in [[object]] #1: does not apply to a generated grid"},
    };
    for (const Case& c : cases) {
        const fs::path scene = octree_scene(c.line + "\n");
        EXPECT_THAT(parse_error(scene), StartsWith(scene.string() + c.message)) << c.line;
    }
}

TEST(OctreeScene, PrintsItsDefaultsAndReadsBack) {
    const fs::path scene = octree_scene("");
    const std::string printed = print_scene(parse_scene(scene));
    for (const char* expected : {"type = 'octree_volume'", "max_samples = 8", "sampling = 'leaf'", "boundary = 'grid'",
                                 "interpolation = 'isoparametric'", "source = 'generate:warped_box'"})
        EXPECT_THAT(printed, HasSubstr(expected)) << printed;
    const fs::path again = test::write_file(scene.parent_path() / "again.toml", printed);
    const auto body = [](const std::string& text) { return text.substr(text.find('\n')); };
    EXPECT_EQ(body(print_scene(parse_scene(again))), body(printed));
}

TEST(OctreeScene, BuildsAnOctreeVolumeThatRenders) {
    for (const char* sampling : {"leaf", "original"}) {
        const SceneDescription description =
            parse_scene(octree_scene("max_samples = 4\nsampling = \"" + std::string(sampling) + "\"\n"));
        Scene scene = build_scene(description);
        ASSERT_EQ(scene.objects.size(), 1u);
        const auto* octree = dynamic_cast<const OctreeVolume*>(scene.objects[0].get());
        ASSERT_NE(octree, nullptr);
        EXPECT_EQ(octree->tree().sample_count, 216u);
        EXPECT_GT(octree->tree().leaves.size(), 216u / 4u / 8u);
        scene.render.adaptive_tolerance = 0.0;
        const Image image = render_frame(scene);
        EXPECT_GT(image.at(12, 12).w, 0.1f) << sampling;  // the box [-1, 1]³ fills the middle of the view
    }
}

}  // namespace
}  // namespace hexray
