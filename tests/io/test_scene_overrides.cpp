#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"
#include "io/scene_overrides.h"

namespace hexray {
namespace {

using ::testing::HasSubstr;

toml::table document() {
    return toml::parse("[image]\nwidth = 8\n[[object]]\ntype = \"mesh\"\n[[object]]\ntype = \"mesh\"\n");
}

TEST(SceneOverrides, ParsesKeyEqualsValue) {
    const SceneOverride o = parse_scene_override("object.0.grid=/data/a=b.xyz");
    EXPECT_EQ(o.key, "object.0.grid");
    EXPECT_EQ(o.value, "/data/a=b.xyz");  // only the first '=' splits
    EXPECT_THROW(parse_scene_override("no-equals"), InputError);
    EXPECT_THROW(parse_scene_override("=value"), InputError);
}

TEST(SceneOverrides, TypedValuesAndPlainStrings) {
    toml::table doc = document();
    apply_scene_overrides(doc, {{"image.width", "640"}, {"object.1.grid", "/data/fin.xyz"},
                                {"object.0.color", "[1, 0.5, 0]"}, {"camera.fov", "45.5"}});
    EXPECT_EQ(doc["image"]["width"].value<std::int64_t>(), 640);
    EXPECT_EQ(doc["object"][1]["grid"].value<std::string>(), "/data/fin.xyz");
    EXPECT_EQ(doc["object"][0]["color"][1].value<double>(), 0.5);
    EXPECT_EQ(doc["camera"]["fov"].value<double>(), 45.5);  // a new table
}

TEST(SceneOverrides, BadPathsAreErrorsNamingTheOverride) {
    toml::table doc = document();
    try {
        apply_scene_overrides(doc, {{"object.5.grid", "x"}});
        FAIL();
    } catch (const InputError& e) {
        EXPECT_THAT(e.what(), HasSubstr("--set object.5.grid=x"));
        EXPECT_THAT(e.what(), HasSubstr("not an index of the 2 entries"));
    }
    EXPECT_THROW(apply_scene_overrides(doc, {{"image.width.x", "1"}}), InputError);
    EXPECT_THROW(apply_scene_overrides(doc, {{"image..width", "1"}}), InputError);
}

}  // namespace
}  // namespace hexray
