// The `hexray` command (src/app): runs the built binary as a user would, with
// stdout and stderr captured to files, and checks exit statuses, messages and
// the files it leaves behind.

#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "io/image_file.h"

#include "support/test_files.h"

namespace hexray {
namespace {

using test::write_file;

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::StartsWith;

fs::path work_and_logs_dir() {
    const fs::path dir = hexray::test::fresh_test_dir();
    fs::create_directories(dir / "work");
    fs::create_directories(dir / "logs");
    return dir;
}


std::string read_text(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string quoted(const std::string& s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}
std::string quoted(const fs::path& p) { return quoted(p.string()); }

std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
}

std::vector<std::string> names_in(const fs::path& dir) {
    std::vector<std::string> names;
    for (const auto& entry : fs::recursive_directory_iterator(dir))
        names.push_back(fs::relative(entry.path(), dir).string());
    std::sort(names.begin(), names.end());
    return names;
}

struct Result {
    int status = -1;
    std::string out;
    std::string err;
};

// Runs `hexray ARGS` in `dir`/work; its output goes to `dir`/logs, out of the
// way of the files the command writes.
Result hexray(const fs::path& dir, const std::string& args) {
    const fs::path out = dir / "logs" / "stdout.txt";
    const fs::path err = dir / "logs" / "stderr.txt";
    const std::string command = "cd " + quoted(dir / "work") + " && " +
                                quoted(std::string(HEXRAY_EXECUTABLE)) + " " + args + " >" + quoted(out) +
                                " 2>" + quoted(err) + " </dev/null";
    const int raw = std::system(command.c_str());
    Result r;
    r.status = (raw != -1 && WIFEXITED(raw)) ? WEXITSTATUS(raw) : -1;
    r.out = read_text(out);
    r.err = read_text(err);
    return r;
}

// A small lit scene: an opaque box in front of the camera, with room around it
// for the background. 16 × 12 pixels, 2 samples per pixel.
std::string small_scene(int width = 16, int height = 12, int spp = 2) {
    return "[image]\n"
           "width = " +
           std::to_string(width) +
           "\n"
           "height = " +
           std::to_string(height) +
           "\n"
           "samples_per_pixel = " +
           std::to_string(spp) +
           "\n"
           "background = [0.25, 0.5, 0.75]\n"
           "\n"
           "[camera]\n"
           "projection = \"orthographic\"\n"
           "eye = [0.0, 0.0, 10.0]\n"
           "look_at = [0.0, 0.0, 0.0]\n"
           "view_height = 4.0\n"
           "\n"
           "[[object]]\n"
           "type = \"mesh\"\n"
           "shape = \"box\"\n"
           "size = [2.0, 2.0, 2.0]\n"
           "color = [0.8, 0.2, 0.2]\n";
}

// Numbers of a flat JSON object, by key; strings are kept with their quotes.
std::map<std::string, std::string> json_fields(const std::string& line) {
    std::map<std::string, std::string> fields;
    static const std::regex field(R"re("([a-z_]+)"\s*:\s*("(?:[^"\\]|\\.)*"|[-+0-9.eE]+|null|true|false))re");
    for (auto it = std::sregex_iterator(line.begin(), line.end(), field); it != std::sregex_iterator(); ++it)
        fields[(*it)[1]] = (*it)[2];
    return fields;
}

TEST(CommandLine, VersionPrintsNameAndVersion) {
    const fs::path dir = work_and_logs_dir();
    const Result r = hexray(dir, "--version");
    EXPECT_EQ(r.status, 0);
    EXPECT_EQ(r.out, "hexray 0.1.0\n");
    EXPECT_EQ(r.err, "");
}

TEST(CommandLine, HelpExitsZeroAndNamesTheSubcommand) {
    const fs::path dir = work_and_logs_dir();
    const Result r = hexray(dir, "--help");
    EXPECT_EQ(r.status, 0);
    EXPECT_THAT(r.out, HasSubstr("render"));
    EXPECT_THAT(r.out, HasSubstr("--version"));
    EXPECT_EQ(r.err, "");
}

// main builds only the subcommand a command line names (start-up cost):
// --help still lists all six, and each one, built alone, runs and reports
// its own mistakes.
TEST(CommandLine, EverySubcommandWorksBuiltAloneAndHelpNamesThemAll) {
    const fs::path dir = work_and_logs_dir();
    const Result help = hexray(dir, "--help");
    EXPECT_EQ(help.status, 0);
    for (const char* name : {"render", "generate", "info", "resample", "splat", "bench"}) {
        SCOPED_TRACE(name);
        EXPECT_THAT(help.out, HasSubstr(std::string("  ") + name + " "));
        const Result own = hexray(dir, std::string(name) + " --help");
        EXPECT_EQ(own.status, 0);
        EXPECT_THAT(own.out, HasSubstr(std::string("hexray ") + name));
        const Result wrong = hexray(dir, std::string(name) + " --no-such-option");
        EXPECT_EQ(wrong.status, 2);
        EXPECT_THAT(wrong.err, HasSubstr(std::string("(see hexray ") + name + " --help)"));
        EXPECT_THAT(wrong.err, ::testing::Not(HasSubstr("internal error")));
    }
    const Result info = hexray(dir, "info no_such.xyz");  // a subcommand's own work, not only its parsing
    EXPECT_EQ(info.status, 2);
    EXPECT_THAT(info.err, HasSubstr("no_such.xyz"));
}

TEST(CommandLine, RenderHelpExitsZeroAndListsEveryOption) {
    const fs::path dir = work_and_logs_dir();
    const Result r = hexray(dir, "render --help");
    EXPECT_EQ(r.status, 0);
    for (const char* option : {"-o", "--output", "--width", "--height", "--threads", "--stats", "--quiet"})
        EXPECT_THAT(r.out, HasSubstr(option)) << option;
    EXPECT_THAT(r.out, HasSubstr("out/<scene name>.png")) << "says where the image goes by default";
    EXPECT_EQ(r.err, "");
    EXPECT_TRUE(names_in(dir / "work").empty());
}

TEST(CommandLine, GoodSceneWritesTheImageAndSaysWhere) {
    const fs::path dir = work_and_logs_dir();
    write_file(dir / "work" / "scene.toml", small_scene());
    const Result r = hexray(dir, "render scene.toml -o picture.png");
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, "wrote picture.png\n");
    EXPECT_EQ(r.err, "");
    const Image image = read_image(dir / "work" / "picture.png");
    EXPECT_EQ(image.width(), 16);
    EXPECT_EQ(image.height(), 12);
    EXPECT_EQ(names_in(dir / "work"), (std::vector<std::string>{"picture.png", "scene.toml"}))
        << "no temporary file left beside it";
}

// The picture is opaque by default: the background fills every pixel the
// objects leave, and alpha is 1 everywhere (issue 12).
TEST(CommandLine, TheBackgroundIsOpaqueByDefault) {
    const fs::path dir = work_and_logs_dir();
    write_file(dir / "work" / "scene.toml", small_scene(16, 12, 1));
    const Result r = hexray(dir, "render scene.toml -o picture.exr");
    ASSERT_EQ(r.status, 0) << r.err;
    const Image image = read_image(dir / "work" / "picture.exr");
    ASSERT_EQ(image.width(), 16);
    // The view is 4 × (4·16/12) world units; the 2 × 2 box covers the middle
    // half of the rows and 3/8 of the columns; the corner sees only background.
    EXPECT_EQ(image.at(0, 0), glm::vec4(0.25f, 0.5f, 0.75f, 1.0f));
    EXPECT_EQ(image.at(15, 11), glm::vec4(0.25f, 0.5f, 0.75f, 1.0f));
    const glm::vec4 centre = image.at(8, 6);
    EXPECT_EQ(centre.w, 1.0f);
    EXPECT_GT(centre.x, centre.y) << "the box is red";
}

// transparent_background keeps the objects' own alpha; EXR being
// premultiplied, RGB holds no background where nothing was hit, and a PNG
// stores the straight colour beside alpha.
TEST(CommandLine, ATransparentBackgroundLeavesTheBackgroundOut) {
    const fs::path dir = work_and_logs_dir();
    std::string scene = small_scene(16, 12, 1);
    scene.replace(scene.find("[camera]"), 8, "transparent_background = true\n\n[camera]");
    write_file(dir / "work" / "scene.toml", scene);
    ASSERT_EQ(hexray(dir, "render scene.toml -o picture.exr").status, 0);
    ASSERT_EQ(hexray(dir, "render scene.toml -o picture.png").status, 0);
    const Image exr = read_stored_image(dir / "work" / "picture.exr");
    EXPECT_EQ(exr.at(0, 0), glm::vec4(0.0f));
    EXPECT_EQ(exr.at(8, 6).w, 1.0f);
    const Image png = read_stored_image(dir / "work" / "picture.png");
    EXPECT_EQ(png.at(0, 0), glm::vec4(0.0f));
    EXPECT_EQ(png.at(8, 6).w, 1.0f);
}

// A linear background of 0.5 is stored in a PNG as sRGB 188 of 255.
TEST(CommandLine, PngHoldsTheBackgroundInSrgb) {
    const fs::path dir = work_and_logs_dir();
    std::string scene = small_scene(16, 12, 1);
    scene.replace(scene.find("background = [0.25, 0.5, 0.75]"), 30, "background = [0.5, 0.5, 0.5]  ");
    write_file(dir / "work" / "scene.toml", scene);
    ASSERT_EQ(hexray(dir, "render scene.toml -o picture.png").status, 0);
    const Image stored = read_stored_image(dir / "work" / "picture.png");
    EXPECT_EQ(stored.at(0, 0), glm::vec4(188.0f / 255.0f, 188.0f / 255.0f, 188.0f / 255.0f, 1.0f));
    EXPECT_EQ(image_color_space(dir / "work" / "picture.png"), "sRGB");
}

TEST(CommandLine, ScaleRendersAQuarterSizePreview) {
    const fs::path dir = work_and_logs_dir();
    write_file(dir / "work" / "scene.toml", small_scene(16, 12, 1));
    ASSERT_EQ(hexray(dir, "render scene.toml -o picture.png --scale 0.25").status, 0);
    const Image image = read_image(dir / "work" / "picture.png");
    EXPECT_EQ(image.width(), 4);
    EXPECT_EQ(image.height(), 3);
}

TEST(CommandLine, ListPresetsNamesEveryBuiltInColourMap) {
    const fs::path dir = work_and_logs_dir();
    const Result r = hexray(dir, "render --list-presets");
    ASSERT_EQ(r.status, 0) << r.err;
    for (const char* name : {"paper", "viridis", "inferno", "cool_to_warm", "jet", "grayscale"})
        EXPECT_NE(r.out.find(std::string(name) + " "), std::string::npos) << name << " in " << r.out;
}

// Without an eye, the camera frames the scene: a box far from the origin,
// which the old default camera at (0, 0, 10) missed, fills the middle.
TEST(CommandLine, WithoutACameraTheSceneIsFramed) {
    const fs::path dir = work_and_logs_dir();
    write_file(dir / "work" / "scene.toml",
               "[image]\nwidth = 32\nheight = 32\nbackground = [0.0, 0.0, 0.0]\n"
               "[[object]]\ntype = \"mesh\"\nshape = \"box\"\nsize = [2.0, 2.0, 2.0]\n"
               "transform = { translate = [40.0, -30.0, 25.0] }\n");
    const Result r = hexray(dir, "render scene.toml -o picture.exr");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "") << "no warning that nothing is in view";
    const Image image = read_image(dir / "work" / "picture.exr");
    EXPECT_GT(image.at(16, 16).x, 0.05f) << "the box is in the middle";
    EXPECT_EQ(image.at(0, 0), glm::vec4(0.0f, 0.0f, 0.0f, 1.0f)) << "and inside the view";
}

TEST(CommandLine, BadSceneExitsTwoWithOneLocatedLineAndWritesNothing) {
    const fs::path dir = work_and_logs_dir();
    write_file(dir / "work" / "bad.toml",
               "[image]\n"
               "width = 16\n"
               "height = 12\n"
               "[camera]\n"
               "fov = \"wide\"\n");
    const Result r = hexray(dir, "render bad.toml -o picture.png");
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.out, "");
    const auto lines = lines_of(r.err);
    ASSERT_EQ(lines.size(), 1u) << r.err;
    EXPECT_THAT(lines[0], StartsWith("hexray: bad.toml:5:7: "));
    EXPECT_THAT(lines[0], HasSubstr("'fov'"));
    EXPECT_EQ(names_in(dir / "work"), std::vector<std::string>{"bad.toml"});
}

TEST(CommandLine, BadSceneWithDefaultOutputCreatesNothing) {
    const fs::path dir = work_and_logs_dir();
    write_file(dir / "work" / "bad.toml", "[image]\nwidht = 16\n");
    const Result r = hexray(dir, "render bad.toml");
    EXPECT_EQ(r.status, 2);
    EXPECT_THAT(r.err, StartsWith("hexray: bad.toml:2:1: unknown key 'widht'"));
    EXPECT_FALSE(fs::exists(dir / "work" / "out" / "bad.png"));
}

TEST(CommandLine, FailedRunKeepsThePreviousImage) {
    const fs::path dir = work_and_logs_dir();
    write_file(dir / "work" / "scene.toml", small_scene());
    ASSERT_EQ(hexray(dir, "render scene.toml -o picture.png").status, 0);
    const std::string before = read_text(dir / "work" / "picture.png");
    write_file(dir / "work" / "scene.toml", small_scene() + "bogus = 1\n");
    EXPECT_EQ(hexray(dir, "render scene.toml -o picture.png").status, 2);
    EXPECT_EQ(read_text(dir / "work" / "picture.png"), before);
}

TEST(CommandLine, MissingSceneFileExitsTwo) {
    const fs::path dir = work_and_logs_dir();
    const Result r = hexray(dir, "render nowhere.toml -o picture.png");
    EXPECT_EQ(r.status, 2);
    EXPECT_THAT(r.err, StartsWith("hexray: nowhere.toml: "));
    EXPECT_EQ(lines_of(r.err).size(), 1u);
    EXPECT_TRUE(names_in(dir / "work").empty());
}

TEST(CommandLine, MissingMeshFileExitsTwoNamingTheSceneLine) {
    const fs::path dir = work_and_logs_dir();
    write_file(dir / "work" / "scenes" / "s.toml", "[[object]]\ntype = \"mesh\"\nfile = \"cow.obj\"\n");
    const Result r = hexray(dir, "render scenes/s.toml -o picture.png");
    EXPECT_EQ(r.status, 2);
    EXPECT_THAT(r.err, StartsWith("hexray: scenes/s.toml:3:1: key 'file'"));
    EXPECT_THAT(r.err, HasSubstr("scenes/cow.obj"));
    EXPECT_FALSE(fs::exists(dir / "work" / "picture.png"));
}

TEST(CommandLine, UnsupportedOutputExtensionExitsTwoAndRendersNothing) {
    const fs::path dir = work_and_logs_dir();
    write_file(dir / "work" / "scene.toml", small_scene());
    const Result r = hexray(dir, "render scene.toml -o picture.bmp --stats");
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.out, "") << "no render stats: nothing was rendered";
    const auto lines = lines_of(r.err);
    ASSERT_EQ(lines.size(), 1u) << r.err;
    EXPECT_THAT(lines[0], StartsWith("hexray: picture.bmp: unsupported image format '.bmp'"));
    EXPECT_THAT(lines[0], HasSubstr(".png"));
    EXPECT_EQ(names_in(dir / "work"), std::vector<std::string>{"scene.toml"});
}

TEST(CommandLine, UnsupportedExtensionIsReportedEvenWhenTheSceneIsBad) {
    // The cheaper check comes first, so the user learns about -o at once.
    const fs::path dir = work_and_logs_dir();
    write_file(dir / "work" / "bad.toml", "nonsense = 1\n");
    const Result r = hexray(dir, "render bad.toml -o picture.jpg");
    EXPECT_EQ(r.status, 2);
    EXPECT_THAT(r.err, StartsWith("hexray: picture.jpg: "));
}

TEST(CommandLine, OutputIntoMissingFolderExitsTwoAndLeavesNothing) {
    const fs::path dir = work_and_logs_dir();
    write_file(dir / "work" / "scene.toml", small_scene());
    const Result r = hexray(dir, "render scene.toml -o missing/picture.png");
    EXPECT_EQ(r.status, 2);
    const auto lines = lines_of(r.err);
    ASSERT_EQ(lines.size(), 1u) << r.err;
    EXPECT_THAT(lines[0], StartsWith("hexray: missing/picture.png: "));
    EXPECT_THAT(lines[0], HasSubstr("does not exist"));
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(names_in(dir / "work"), std::vector<std::string>{"scene.toml"});
}

TEST(CommandLine, StatsPrintsOneJsonObjectAsTheLastLine) {
    const fs::path dir = work_and_logs_dir();
    write_file(dir / "work" / "scene.toml", small_scene(16, 12, 3));
    const Result r = hexray(dir, "render scene.toml -o picture.png --stats");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto lines = lines_of(r.out);
    ASSERT_FALSE(lines.empty());
    const std::string& json = lines.back();
    EXPECT_THAT(json, StartsWith("{"));
    EXPECT_EQ(json.back(), '}');
    EXPECT_EQ(std::count(json.begin(), json.end(), '{'), 1) << "one flat object";
    const auto fields = json_fields(json);
    for (const char* key :
         {"load_ms", "prepare_ms", "render_ms", "total_ms", "rays", "pixels_traced", "width", "height"}) {
        ASSERT_TRUE(fields.count(key)) << key << " missing from " << json;
        EXPECT_GE(std::stod(fields.at(key)), 0.0) << key;
    }
    EXPECT_EQ(fields.at("width"), "16");
    EXPECT_EQ(fields.at("height"), "12");
    // Adaptive refinement (on by default) interpolates some pixels.
    const int traced = std::stoi(fields.at("pixels_traced"));
    EXPECT_GT(traced, 0);
    EXPECT_LE(traced, 16 * 12);
    EXPECT_EQ(fields.at("rays"), std::to_string(traced * 3)) << "pixels traced · samples_per_pixel";
    if (fields.count("samples_per_pixel")) {
        EXPECT_EQ(fields.at("samples_per_pixel"), "3");
    }
    if (fields.count("output")) {
        EXPECT_EQ(fields.at("output"), "\"picture.png\"");
    }
    EXPECT_TRUE(fs::exists(dir / "work" / "picture.png"));
}

TEST(CommandLine, WidthAndHeightOverrideTheScene) {
    const fs::path dir = work_and_logs_dir();
    write_file(dir / "work" / "scene.toml", small_scene(16, 12, 1));
    const Result r = hexray(dir, "render scene.toml -o picture.exr --width 9 --height 5 --stats");
    ASSERT_EQ(r.status, 0) << r.err;
    const Image image = read_image(dir / "work" / "picture.exr");
    EXPECT_EQ(image.width(), 9);
    EXPECT_EQ(image.height(), 5);
    auto fields = json_fields(lines_of(r.out).back());
    EXPECT_EQ(fields["width"], "9");
    EXPECT_EQ(fields["height"], "5");
    EXPECT_EQ(fields["rays"], "45");
}

TEST(CommandLine, WidthAloneKeepsTheScenesAspectRatio) {
    const fs::path dir = work_and_logs_dir();
    write_file(dir / "work" / "scene.toml", small_scene(16, 12, 1));
    ASSERT_EQ(hexray(dir, "render scene.toml -o picture.png --width 4").status, 0);
    const Image image = read_image(dir / "work" / "picture.png");
    EXPECT_EQ(image.width(), 4);
    EXPECT_EQ(image.height(), 3) << "16 x 12 at a width of 4";
}

TEST(CommandLine, DefaultOutputIsOutSceneStemPngInTheWorkingDirectory) {
    const fs::path dir = work_and_logs_dir();
    write_file(dir / "work" / "scenes" / "little ball.toml", small_scene(8, 6, 1));
    const Result r = hexray(dir, "render 'scenes/little ball.toml'");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, "wrote out/little ball.png\n");
    const fs::path image_path = dir / "work" / "out" / "little ball.png";
    ASSERT_TRUE(fs::exists(image_path));
    EXPECT_EQ(read_image(image_path).width(), 8);
    EXPECT_FALSE(fs::exists(dir / "work" / "scenes" / "out"))
        << "relative to the working directory, not the scene";
    EXPECT_EQ(names_in(dir / "work" / "out"), std::vector<std::string>{"little ball.png"});
}

TEST(CommandLine, QuietPrintsNothing) {
    const fs::path dir = work_and_logs_dir();
    write_file(dir / "work" / "scene.toml", small_scene());
    const Result r = hexray(dir, "render scene.toml -o picture.png --quiet");
    EXPECT_EQ(r.status, 0);
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(r.err, "");
    EXPECT_TRUE(fs::exists(dir / "work" / "picture.png"));
}

TEST(CommandLine, ShortQuietFlag) {
    const fs::path dir = work_and_logs_dir();
    write_file(dir / "work" / "scene.toml", small_scene());
    const Result r = hexray(dir, "render scene.toml -o picture.png -q");
    EXPECT_EQ(r.status, 0);
    EXPECT_EQ(r.out + r.err, "");
}

TEST(CommandLine, ThreadCountDoesNotChangeTheImage) {
    const fs::path dir = work_and_logs_dir();
    // More rows than one band, so several threads really share the frame.
    write_file(dir / "work" / "scene.toml", small_scene(24, 40, 3));
    ASSERT_EQ(hexray(dir, "render scene.toml -o one.exr --threads 1 -q").status, 0);
    ASSERT_EQ(hexray(dir, "render scene.toml -o many.exr --threads 5 -q").status, 0);
    const Image one = read_image(dir / "work" / "one.exr");
    const Image many = read_image(dir / "work" / "many.exr");
    ASSERT_EQ(one.width(), many.width());
    ASSERT_EQ(one.height(), many.height());
    for (int y = 0; y < one.height(); ++y)
        for (int x = 0; x < one.width(); ++x) ASSERT_EQ(one.at(x, y), many.at(x, y)) << x << "," << y;
}

TEST(CommandLine, StatsReportsTheThreadCountGiven) {
    const fs::path dir = work_and_logs_dir();
    write_file(dir / "work" / "scene.toml", small_scene());
    const Result r = hexray(dir, "render scene.toml -o picture.png --threads 3 --stats");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto fields = json_fields(lines_of(r.out).back());
    if (fields.count("threads")) {
        EXPECT_EQ(fields.at("threads"), "3");
    }
}

TEST(CommandLine, UnknownOptionExitsTwo) {
    const fs::path dir = work_and_logs_dir();
    write_file(dir / "work" / "scene.toml", small_scene());
    const Result r = hexray(dir, "render scene.toml --bogus");
    EXPECT_EQ(r.status, 2);
    EXPECT_THAT(r.err, HasSubstr("--bogus"));
    EXPECT_TRUE(names_in(dir / "work") == std::vector<std::string>{"scene.toml"});
}

TEST(CommandLine, UnknownSubcommandExitsTwo) {
    const fs::path dir = work_and_logs_dir();
    EXPECT_EQ(hexray(dir, "paint scene.toml").status, 2);
}

TEST(CommandLine, NoSubcommandExitsTwo) {
    const fs::path dir = work_and_logs_dir();
    const Result r = hexray(dir, "");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err, "");
}

TEST(CommandLine, RenderWithoutSceneExitsTwo) {
    const fs::path dir = work_and_logs_dir();
    EXPECT_EQ(hexray(dir, "render").status, 2);
}

TEST(CommandLine, BadNumbersOnTheCommandLineExitTwo) {
    const fs::path dir = work_and_logs_dir();
    write_file(dir / "work" / "scene.toml", small_scene());
    for (const char* args :
         {"--width 0", "--height -4", "--width abc", "--width 1.5", "--threads 0", "--width 40000"}) {
        const Result r = hexray(dir, std::string("render scene.toml -o picture.png ") + args);
        EXPECT_EQ(r.status, 2) << args;
        EXPECT_NE(r.err, "") << args;
    }
    EXPECT_FALSE(fs::exists(dir / "work" / "picture.png"));
}

TEST(CommandLine, DemoSceneRendersSmall) {
    const fs::path dir = work_and_logs_dir();
    const fs::path demo = fs::path(HEXRAY_SOURCE_DIR) / "scenes" / "demo.toml";
    const Result r = hexray(dir, "render " + quoted(demo) + " -o demo.png --width 32 --height 24 --stats");
    ASSERT_EQ(r.status, 0) << r.err;
    const Image image = read_image(dir / "work" / "demo.png");
    EXPECT_EQ(image.width(), 32);
    // Something was hit: at least one pixel is opaque.
    bool any_opaque = false;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) any_opaque = any_opaque || image.at(x, y).w == 1.0f;
    EXPECT_TRUE(any_opaque);
}

}  // namespace
}  // namespace hexray

namespace hexray {
namespace {

// The small scene's box seen from behind an eye that looks away from it.
std::string scene_looking_away() {
    std::string scene = small_scene();
    const std::string from = "look_at = [0.0, 0.0, 0.0]";
    scene.replace(scene.find(from), from.size(), "look_at = [0.0, 0.0, 20.0]");
    return scene;
}

TEST(CommandLine, ASceneWithNothingInViewWarnsOnce) {
    const fs::path dir = work_and_logs_dir();
    write_file(dir / "work" / "scene.toml", scene_looking_away());
    const Result r = hexray(dir, "render scene.toml -o picture.png");
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "hexray: warning: no object of scene.toml is in view of the camera\n");
    EXPECT_EQ(r.out, "wrote picture.png\n");
    EXPECT_TRUE(fs::exists(dir / "work" / "picture.png"));
}

TEST(CommandLine, NothingInViewIsNotReportedWithQuiet) {
    const fs::path dir = work_and_logs_dir();
    write_file(dir / "work" / "scene.toml", scene_looking_away());
    const Result r = hexray(dir, "render scene.toml -o picture.png --quiet");
    EXPECT_EQ(r.status, 0);
    EXPECT_EQ(r.err, "");
    EXPECT_EQ(r.out, "");
}

}  // namespace
}  // namespace hexray
