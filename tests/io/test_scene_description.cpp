// parse_scene (src/io/scene_description.h): the scene parsed once into
// descriptions that own their keys — a key that does not apply to the chosen
// source is an error, nothing is loaded before build_scene, and the parsed
// scene prints back with every default filled in.

#include <filesystem>
#include <string>

#include "core/error.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "io/scene_description.h"
#include "io/scene_file.h"
#include "support/input_errors.h"
#include "support/test_files.h"

namespace hexray {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::StartsWith;

fs::path scene_with(const std::string& object) {
    return test::write_file(test::fresh_test_dir() / "s.toml", "[[object]]\n" + object);
}

std::string parse_error(const fs::path& scene, const std::vector<SceneOverride>& overrides = {}) {
    return test::input_error_of([&] { parse_scene(scene, overrides); }, "parse_scene");
}

TEST(SceneDescription, SolutionDoesNotApplyToAGeneratedGrid) {
    // Before: rendered happily, the solution never looked at.
    const fs::path scene = scene_with("type = \"curvilinear_volume\"\nsource = \"generate:warped_box\"\n"
                                      "solution = \"/nonexistent.q\"\n");
    const std::string message = parse_error(scene);
    EXPECT_THAT(message, StartsWith(scene.string() + ":4:1: key 'solution' in [[object]] #1: does not apply to a "
                                                     "generated grid"));
    EXPECT_THAT(message, HasSubstr("only keys for it: type, field"));
}

TEST(SceneDescription, Plot3dLayoutKeysDoNotApplyToAVtkGrid) {
    const fs::path dir = test::fresh_test_dir();
    test::write_file(dir / "g.vts", "<VTKFile/>");  // never read: the keys are checked first
    for (const std::string key : {"solution = \"g.q\"", "byte_order = \"big\"", "iblank = true"}) {
        const fs::path scene = test::write_file(dir / "s.toml", "[[object]]\ntype = \"curvilinear_volume\"\n"
                                                                "grid = \"g.vts\"\n" + key + "\n");
        EXPECT_THAT(parse_error(scene), HasSubstr("does not apply to a VTK structured grid")) << key;
    }
}

TEST(SceneDescription, GeneratorKeysDoNotApplyToAVolumeFile) {
    const fs::path dir = test::fresh_test_dir();
    test::write_file(dir / "v.vti", "not read");
    const fs::path scene = test::write_file(dir / "s.toml", "[[object]]\ntype = \"rectilinear_volume\"\n"
                                                            "file = \"v.vti\"\ndims = [8, 8, 8]\n");
    EXPECT_THAT(parse_error(scene), HasSubstr("key 'dims' in [[object]] #1: does not apply to a volume file"));
}

TEST(SceneDescription, ParsingLoadsNothingBuildingLoadsTheFiles) {
    const fs::path dir = test::fresh_test_dir();
    test::write_file(dir / "g.xyz", "garbage, not a PLOT3D grid");
    const fs::path scene = test::write_file(dir / "s.toml", "[[object]]\ntype = \"curvilinear_volume\"\ngrid = \"g.xyz\"\n");
    const SceneDescription description = parse_scene(scene);
    ASSERT_EQ(description.objects.size(), 1u);
    EXPECT_THROW(build_scene(description), InputError);
}

TEST(SceneDescription, PrintsEveryDefault) {
    const fs::path scene = scene_with("type = \"rectilinear_volume\"\nsource = \"generate:linear\"\n");
    const std::string printed = print_scene(parse_scene(scene));
    for (const char* expected :
         {"samples_per_pixel = 1", "projection = 'perspective'", "opacity_threshold = 0.99", "# no [[light]]: a headlight",
          "dims = [64, 64, 64]", "field = 'value'", "interpolation = 'trilinear'", "skip_empty = true",
          "preset = 'paper'", "opacity_unit = 1.0", "shininess = 32.0", "[[object]]"})
        EXPECT_THAT(printed, HasSubstr(expected)) << printed;
}

TEST(SceneDescription, PrintedSceneReadsBackToItself) {
    const fs::path dir = test::fresh_test_dir();
    const fs::path scene = test::write_file(
        dir / "s.toml",
        "[image]\nwidth = 64\n[[light]]\ntype = \"point\"\nposition = [1.0, 2.0, 3.0]\n"
        "[[object]]\ntype = \"mesh\"\nshape = \"cylinder\"\ntransform = { translate = [1.0, 0.0, 0.0] }\n"
        "[[object]]\ntype = \"curvilinear_volume\"\nsource = \"generate:o_grid_cylinder\"\nfield = \"pressure\"\n"
        "isosurfaces = [{ value = 0.7 }]\n");
    const auto body = [](const std::string& text) { return text.substr(text.find('\n')); };  // past "# FILE ..."
    const std::string printed = print_scene(parse_scene(scene));
    const fs::path again = test::write_file(dir / "again.toml", printed);
    EXPECT_EQ(body(print_scene(parse_scene(again))), body(printed));
}

TEST(SceneDescription, OverrideErrorsNameTheOption) {
    const fs::path scene = scene_with("type = \"rectilinear_volume\"\nsource = \"generate:linear\"\n");
    const std::string message = parse_error(scene, {{"object.0.transfer", "5"}});
    EXPECT_THAT(message, StartsWith("--set object.0.transfer: key 'transfer' in [[object]] #1: is an integer"));
    EXPECT_THAT(parse_error(scene, {{"object.0.transfer", "{ preset = \"jett\" }"}}),
                StartsWith("--set object.0.transfer: key 'preset'"));
    EXPECT_THAT(parse_error(scene, {{"object.0.colour", "1"}}),
                StartsWith("--set object.0.colour: unknown key 'colour'"));
}

TEST(SceneDescription, OverriddenPathsAreRelativeToTheCurrentDirectory) {
    const fs::path dir = test::fresh_test_dir();
    test::write_file(dir / "g.xyz", "only named: parsing reads no file");
    test::write_file(dir / "g.q", "");
    const fs::path scene = test::write_file(dir / "scenes" / "s.toml",
                                            "[[object]]\ntype = \"curvilinear_volume\"\ngrid = \"../g.xyz\"\n"
                                            "solution = \"../g.q\"\n");
    EXPECT_NO_THROW(parse_scene(scene));  // the file's own: relative to its folder
    const fs::path here = fs::current_path();
    fs::current_path(dir);
    const std::string message = test::input_error_of(
        [&] { parse_scene(scene, {{"object.0.grid", "../g.xyz"}}); }, "parse_scene");
    EXPECT_NO_THROW(parse_scene(scene, {{"object.0.grid", "g.xyz"}}));
    fs::current_path(here);
    EXPECT_THAT(message, StartsWith("--set object.0.grid: key 'grid'"));
    EXPECT_THAT(message, HasSubstr("no such file '../g.xyz'"));
}

}  // namespace
}  // namespace hexray
