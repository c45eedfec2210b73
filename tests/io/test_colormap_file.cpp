#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.h"
#include "io/colormap_file.h"

#include "support/test_files.h"

namespace hexray {
namespace {

using test::fresh_test_dir;

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::StartsWith;


fs::path write_file(const std::string& name, const std::string& contents) {
    const fs::path path = fresh_test_dir() / name;
    std::ofstream(path, std::ios::binary) << contents;
    return path;
}

/// The InputError's message; fails the test when none is thrown.
std::string error_from(const fs::path& path, std::string_view preset = {}) {
    try {
        read_paraview_colormap(path, preset);
    } catch (const InputError& e) {
        return e.what();
    }
    ADD_FAILURE() << "expected an InputError for " << path;
    return {};
}

const char* const two_presets = R"([
  {
    "ColorSpace" : "Diverging",
    "Name" : "Cool to Warm",
    "NanColor" : [1, 1, 0],
    "RGBPoints" : [0, 0.23, 0.299, 0.754, 0.5, 0.865, 0.865, 0.865, 1, 0.706, 0.016, 0.15]
  },
  {
    "Name" : "Gray",
    "RGBPoints" : [-2.5, 0, 0, 0, 4, 1, 1, 1]
  }
])";

void expect_point(const ColorPoint& point, double value, glm::dvec3 color) {
    EXPECT_EQ(point.value, value);
    EXPECT_EQ(point.color, color);
}

TEST(ColormapFile, ReadsTheFirstPresetWhenNoNameIsGiven) {
    const auto points = read_paraview_colormap(write_file("presets.json", two_presets));
    ASSERT_EQ(points.size(), 3u);
    expect_point(points[0], 0.0, {0.23, 0.299, 0.754});
    expect_point(points[1], 0.5, {0.865, 0.865, 0.865});
    expect_point(points[2], 1.0, {0.706, 0.016, 0.15});
}

TEST(ColormapFile, ReadsAPresetByName) {
    const auto points = read_paraview_colormap(write_file("presets.json", two_presets), "Gray");
    ASSERT_EQ(points.size(), 2u);
    expect_point(points[0], -2.5, {0.0, 0.0, 0.0});
    expect_point(points[1], 4.0, {1.0, 1.0, 1.0});
}

TEST(ColormapFile, ReadsASinglePresetObject) {
    const auto path =
        write_file("one.json", R"({"Name": "Ramp", "RGBPoints": [1e-3, 1, 0, 0, 2E2, 0, 0.5, 1]})");
    const auto points = read_paraview_colormap(path);
    ASSERT_EQ(points.size(), 2u);
    expect_point(points[0], 1e-3, {1.0, 0.0, 0.0});
    expect_point(points[1], 200.0, {0.0, 0.5, 1.0});
    EXPECT_EQ(read_paraview_colormap(path, "Ramp").size(), 2u);
}

TEST(ColormapFile, PointsFeedATransferFunction) {
    const auto colors = read_paraview_colormap(write_file("presets.json", two_presets), "Gray");
    const TransferFunction transfer(colors, {{-2.5, 0.0}, {4.0, 1.0}});
    EXPECT_EQ(transfer.domain_min(), -2.5);
    EXPECT_EQ(transfer.domain_max(), 4.0);
}

TEST(ColormapFile, AMissingFileIsNamed) {
    const fs::path path = fresh_test_dir() / "absent.json";
    EXPECT_THAT(error_from(path), StartsWith(path.string() + ": no such colour-map file"));
    EXPECT_THAT(error_from(fresh_test_dir()), HasSubstr("is a folder"));
}

TEST(ColormapFile, MalformedJsonGivesTheLineAndColumn) {
    const auto path = write_file("bad.json", "[\n  {\"Name\": \"A\",\n   \"RGBPoints\": [0, 1, 2 3]}\n]\n");
    const std::string message = error_from(path);
    // The '3' after "2 " is the first byte that cannot continue the array.
    EXPECT_THAT(message, StartsWith(path.string() + ":3:26: malformed JSON")) << message;
    EXPECT_THAT(message, Not(HasSubstr("json.exception")));

    const auto truncated = write_file("cut.json", "[{\"Name\": \"A\"");
    EXPECT_THAT(error_from(truncated), StartsWith(truncated.string() + ":1:")) << error_from(truncated);
    const auto empty = write_file("empty.json", "");
    EXPECT_THAT(error_from(empty), StartsWith(empty.string() + ":1:1: malformed JSON"));
}

TEST(ColormapFile, MissingRgbPointsIsReportedAtThePreset) {
    const auto path = write_file("indexed.json",
                                 "[\n  {\"Name\": \"Ok\", \"RGBPoints\": [0, 0, 0, 0]},\n"
                                 "  {\"Name\": \"Categories\", \"IndexedColors\": [1, 0, 0]}\n]");
    const std::string message = error_from(path, "Categories");
    EXPECT_THAT(message, StartsWith(path.string() + ":3:3: preset \"Categories\" has no \"RGBPoints\""))
        << message;
}

TEST(ColormapFile, ALengthThatIsNotAMultipleOfFourIsReportedAtTheKey) {
    const auto path =
        write_file("short.json", "{\n  \"Name\": \"Short\",\n  \"RGBPoints\": [0, 1, 0, 0, 1, 1]\n}");
    const std::string message = error_from(path);
    EXPECT_THAT(message, StartsWith(path.string() + ":3:3: preset \"Short\": \"RGBPoints\" is an array of 6"))
        << message;
    EXPECT_THAT(message, HasSubstr("multiple of 4"));
    const auto empty = write_file("empty.json", R"([{"Name": "E", "RGBPoints": []}])");
    EXPECT_THAT(error_from(empty), StartsWith(empty.string() + ":1:16: preset \"E\""));
}

TEST(ColormapFile, BadEntriesAreRejected) {
    const auto text = write_file("text.json", R"([{"Name": "T", "RGBPoints": [0, 1, "red", 0]}])");
    EXPECT_THAT(error_from(text), HasSubstr("entry 2 is not a finite number"));
    const auto bright =
        write_file("bright.json", R"([{"Name": "B", "RGBPoints": [0, 1, 0, 0, 1, 255, 0, 0]}])");
    EXPECT_THAT(error_from(bright), HasSubstr("point 1 has a colour component outside [0, 1]"));
    const auto backwards =
        write_file("back.json", R"([{"Name": "B", "RGBPoints": [1, 1, 0, 0, 0, 0, 0, 0]}])");
    EXPECT_THAT(error_from(backwards), HasSubstr("point 1 has a value below the one before it"));
    const auto not_object = write_file("number.json", "[\n 7\n]");
    EXPECT_THAT(error_from(not_object), StartsWith(not_object.string() + ":2:2: preset 1 is number"));
    const auto scalar = write_file("scalar.json", "\"hello\"");
    EXPECT_THAT(error_from(scalar), StartsWith(scalar.string() + ":1:1: the JSON document is string"));
    const auto none = write_file("none.json", "[]");
    EXPECT_THAT(error_from(none), StartsWith(none.string() + ": holds no presets"));
}

TEST(ColormapFile, AnUnknownPresetNameListsThePresentOnes) {
    const auto path = write_file("presets.json", two_presets);
    const std::string message = error_from(path, "Viridis");
    EXPECT_THAT(message, StartsWith(path.string() + ": no colour-map preset named \"Viridis\""));
    EXPECT_THAT(message, HasSubstr("\"Cool to Warm\", \"Gray\""));
}

TEST(ColormapFile, KeysNamedLikeRgbPointsInsideStringsOrNestedObjectsAreNotMistaken) {
    // A nested "RGBPoints" key and a string value "RGBPoints" must not move the
    // reported position away from the preset's own key.
    const auto path = write_file("nested.json",
                                 "[{\"Name\": \"RGBPoints\", \"Extra\": {\"RGBPoints\": 1},\n"
                                 "  \"RGBPoints\": [0, 0, 0]}]");
    EXPECT_THAT(error_from(path), StartsWith(path.string() + ":2:3: preset \"RGBPoints\""));
}

}  // namespace
}  // namespace hexray
