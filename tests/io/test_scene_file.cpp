// read_scene (src/io/scene_file.h): the TOML scene format of the Foundation
// issue, its defaults, and an InputError for every mistake, each starting with
// "FILE:LINE:COL: " at the exact place of the mistake.

#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "io/scene_file.h"
#include "primitives/rectilinear_volume.h"
#include "primitives/triangle_mesh.h"

#include "support/input_errors.h"
#include "support/test_files.h"

namespace hexray {
namespace {

using test::fresh_test_dir;
using test::write_file;

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;
using ::testing::StartsWith;



// "FILE:LINE:COL: " for the `occurrence`-th appearance of `needle` in `text`
// (1-based line and column, as an editor shows them).
std::string at(const fs::path& file, const std::string& text, const std::string& needle, int occurrence = 1) {
    std::size_t pos = std::string::npos;
    for (int i = 0; i < occurrence; ++i) {
        pos = text.find(needle, pos == std::string::npos ? 0 : pos + 1);
        if (pos == std::string::npos) {
            ADD_FAILURE() << "test bug: '" << needle << "' not in the scene text";
            return "?";
        }
    }
    int line = 1;
    std::size_t line_start = 0;
    for (std::size_t i = 0; i < pos; ++i)
        if (text[i] == '\n') {
            ++line;
            line_start = i + 1;
        }
    return file.string() + ":" + std::to_string(line) + ":" + std::to_string(pos - line_start + 1) + ": ";
}

// The message of the InputError read_scene throws (and a test failure when it
// throws nothing or something else).
std::string scene_error(const fs::path& scene) {
    return test::input_error_of([&] { read_scene(scene); }, "read_scene(" + scene.string() + ")");
}

// A scene holding `text`, and the error it gives.
struct Case {
    fs::path file;
    std::string text;
    std::string message;
};
Case scene_case(const std::string& text, const std::string& name = "scene.toml") {
    Case c;
    c.file = write_file(fresh_test_dir() / name, text);
    c.text = text;
    c.message = scene_error(c.file);
    return c;
}

const char* const kTriangle =
    "[[object]]\n"
    "type = \"mesh\"\n"
    "vertices = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]\n"
    "triangles = [[0, 1, 2]]\n";

const TriangleMesh& mesh_of(const Scene& scene, std::size_t index) {
    const auto* mesh = dynamic_cast<const TriangleMesh*>(scene.objects.at(index).get());
    if (!mesh) throw std::logic_error("object is not a TriangleMesh");
    return *mesh;
}

void expect_near(const glm::dvec3& actual, const glm::dvec3& expected, double tol = 1e-12) {
    EXPECT_NEAR(actual.x, expected.x, tol);
    EXPECT_NEAR(actual.y, expected.y, tol);
    EXPECT_NEAR(actual.z, expected.z, tol);
}

// --- syntax -----------------------------------------------------------------

TEST(SceneFileErrors, TomlSyntaxErrorNamesLineAndColumn) {
    const std::string text =
        "[image]\n"
        "width = 64\n"
        "height = = 48\n";
    const Case c = scene_case(text);
    // toml++ stops at the second '=', where a value should start.
    EXPECT_THAT(c.message, StartsWith(at(c.file, text, "= 48")));
    EXPECT_THAT(c.message, HasSubstr("TOML syntax error"));
}

TEST(SceneFileErrors, UnterminatedStringIsASyntaxErrorOnItsLine) {
    const std::string text =
        "# a comment\n"
        "\n"
        "[camera]\n"
        "projection = \"perspective\n";
    const Case c = scene_case(text);
    EXPECT_THAT(c.message, StartsWith(c.file.string() + ":4:"));
    EXPECT_THAT(c.message, HasSubstr("TOML syntax error"));
}

TEST(SceneFileErrors, DuplicateKeyIsASyntaxError) {
    const std::string text =
        "[image]\n"
        "width = 64\n"
        "width = 32\n";
    const Case c = scene_case(text);
    EXPECT_THAT(c.message, StartsWith(c.file.string() + ":3:"));
}

TEST(SceneFileErrors, MissingSceneFileNamesIt) {
    const fs::path file = fresh_test_dir() / "absent.toml";
    const std::string message = scene_error(file);
    EXPECT_THAT(message, StartsWith(file.string() + ": "));
    EXPECT_THAT(message, HasSubstr("no such file"));
}

// --- unknown keys -----------------------------------------------------------

TEST(SceneFileErrors, UnknownTopLevelKey) {
    const std::string text =
        "[image]\n"
        "width = 64\n"
        "\n"
        "[cameras]\n"
        "fov = 20.0\n";
    const Case c = scene_case(text);
    EXPECT_THAT(c.message, StartsWith(at(c.file, text, "cameras")));
    EXPECT_THAT(c.message, HasSubstr("unknown key 'cameras'"));
    EXPECT_THAT(c.message, HasSubstr("image, camera, render, light, object"));
}

TEST(SceneFileErrors, UnknownTopLevelBareKey) {
    const std::string text = "title = \"my scene\"\n";
    const Case c = scene_case(text);
    EXPECT_THAT(c.message, StartsWith(c.file.string() + ":1:1: "));
    EXPECT_THAT(c.message, HasSubstr("'title'"));
}

TEST(SceneFileErrors, UnknownKeyInImage) {
    const std::string text =
        "[image]\n"
        "width = 64\n"
        "  hieght = 48\n";
    const Case c = scene_case(text);
    EXPECT_THAT(c.message, StartsWith(at(c.file, text, "hieght")));
    EXPECT_THAT(c.message, HasSubstr("unknown key 'hieght' in [image]"));
    EXPECT_THAT(c.message, HasSubstr("width, height, samples_per_pixel, background"));
}

TEST(SceneFileErrors, UnknownKeyInCamera) {
    const std::string text =
        "[camera]\n"
        "eye = [0.0, 0.0, 5.0]\n"
        "look_at = [0.0, 0.0, 0.0]\n"
        "field_of_view = 40.0\n";
    const Case c = scene_case(text);
    EXPECT_THAT(c.message, StartsWith(at(c.file, text, "field_of_view")));
    EXPECT_THAT(c.message, HasSubstr("'field_of_view'"));
    EXPECT_THAT(c.message, HasSubstr("projection, eye, look_at, up, fov, view_height"));
}

TEST(SceneFileErrors, UnknownKeyInLight) {
    const std::string text =
        "[[light]]\n"
        "type = \"ambient\"\n"
        "intensity = 0.2\n"
        "\n"
        "[[light]]\n"
        "type = \"directional\"\n"
        "direction = [0.0, -1.0, 0.0]\n"
        "brightness = 2.0\n";
    const Case c = scene_case(text);
    EXPECT_THAT(c.message, StartsWith(at(c.file, text, "brightness")));
    EXPECT_THAT(c.message, HasSubstr("'brightness'"));
    EXPECT_THAT(c.message, HasSubstr("[[light]] #2")) << "names which light";
    EXPECT_THAT(c.message, HasSubstr("type, direction, intensity, color"));
}

TEST(SceneFileErrors, UnknownKeyInMeshObjectFromFile) {
    const fs::path dir = fresh_test_dir();
    write_file(dir / "tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    const std::string text =
        "[[object]]\n"
        "type = \"mesh\"\n"
        "file = \"tri.obj\"\n"
        "colour = [1.0, 0.0, 0.0]\n";
    const fs::path file = write_file(dir / "scene.toml", text);
    const std::string message = scene_error(file);
    EXPECT_THAT(message, StartsWith(at(file, text, "colour")));
    EXPECT_THAT(message, HasSubstr("'colour'"));
    EXPECT_THAT(message, HasSubstr("[[object]] #1"));
    EXPECT_THAT(message, HasSubstr("type, file, color, transform"));
}

TEST(SceneFileErrors, UnknownKeyInShapeObject) {
    const std::string text =
        "[[object]]\n"
        "type = \"mesh\"\n"
        "shape = \"sphere\"\n"
        "radius = 2.0\n"
        "size = [1.0, 1.0, 1.0]\n";
    const Case c = scene_case(text);
    EXPECT_THAT(c.message, StartsWith(at(c.file, text, "size")));
    EXPECT_THAT(c.message, HasSubstr("'size'"));
    EXPECT_THAT(c.message, HasSubstr("radius, segments"));
}

TEST(SceneFileErrors, UnknownKeyInInlineObject) {
    const std::string text = std::string(kTriangle) + "normal = [0.0, 0.0, 1.0]\n";
    const Case c = scene_case(text);
    EXPECT_THAT(c.message, StartsWith(at(c.file, text, "normal =")));
    EXPECT_THAT(c.message, HasSubstr("'normal'"));
}

TEST(SceneFileErrors, UnknownKeyInSecondObjectNamesIt) {
    const std::string text = std::string(kTriangle) + "\n" + kTriangle + "opacity = 0.5\n";
    const Case c = scene_case(text);
    EXPECT_THAT(c.message, StartsWith(at(c.file, text, "opacity")));
    EXPECT_THAT(c.message, HasSubstr("[[object]] #2"));
}

TEST(SceneFileErrors, UnknownKeyInRender) {
    const std::string text = "[render]\nopacity_treshold = 0.9\n";
    const Case c = scene_case(text);
    EXPECT_THAT(c.message, StartsWith(c.file.string() + ":2:1: "));
    EXPECT_THAT(c.message, HasSubstr("'opacity_treshold'"));
    EXPECT_THAT(c.message, HasSubstr("opacity_threshold"));
}

TEST(SceneFile, IntegrationDefaultsToPreintegratedAndIsReadFromRenderAndObjects) {
    const auto dir = fresh_test_dir();
    const Scene plain = read_scene(write_file(dir / "plain.toml", kTriangle));
    EXPECT_EQ(plain.render.integration, Integration::preintegrated);
    const Scene scene = read_scene(write_file(dir / "scene.toml",
                                              "[render]\nintegration = \"sampled\"\n"
                                              "[[object]]\ntype = \"rectilinear_volume\"\nsource = \"generate:constant\"\n"
                                              "dims = [4, 4, 4]\nintegration = \"preintegrated\"\n"
                                              "[[object]]\ntype = \"rectilinear_volume\"\nsource = \"generate:constant\"\n"
                                              "dims = [4, 4, 4]\n"));
    EXPECT_EQ(scene.render.integration, Integration::sampled);
    const auto& own = dynamic_cast<const RectilinearVolume&>(*scene.objects.at(0));
    const auto& inherits = dynamic_cast<const RectilinearVolume&>(*scene.objects.at(1));
    EXPECT_EQ(own.style().integration, Integration::preintegrated);
    EXPECT_FALSE(inherits.style().integration.has_value());  // [render]'s, at render time
}

TEST(SceneFileErrors, UnknownIntegrationNamesTheChoices) {
    const std::string text = "[render]\nintegration = \"exact\"\n";
    const Case c = scene_case(text);
    EXPECT_THAT(c.message, StartsWith(at(c.file, text, "integration")));
    EXPECT_THAT(c.message, HasSubstr("'exact'"));
    EXPECT_THAT(c.message, HasSubstr("\"preintegrated\" or \"sampled\""));
}

TEST(SceneFileErrors, StepScaleOutOfRange) {
    const std::string text = "[render]\nstep_scale = 0.0\n";
    const Case c = scene_case(text);
    EXPECT_THAT(c.message, HasSubstr("step_scale"));
}

TEST(SceneFileErrors, UnknownTransformStep) {
    const std::string text =
        std::string(kTriangle) + "transform = { translate = [1.0, 0.0, 0.0], shear = 2.0 }\n";
    const Case c = scene_case(text);
    EXPECT_THAT(c.message, StartsWith(at(c.file, text, "shear")));
    EXPECT_THAT(c.message, HasSubstr("'shear'"));
    EXPECT_THAT(c.message, HasSubstr("scale, rotate, translate"));
}

TEST(SceneFileErrors, UnknownTransformStepInArrayForm) {
    const std::string text =
        std::string(kTriangle) + "transform = [ { translate = [1.0, 0.0, 0.0] }, { mirror = 1.0 } ]\n";
    const Case c = scene_case(text);
    EXPECT_THAT(c.message, StartsWith(at(c.file, text, "1.0 }")));
    EXPECT_THAT(c.message, HasSubstr("unknown step 'mirror'"));
}

TEST(SceneFileErrors, UnknownKeyInRotate) {
    const std::string text =
        std::string(kTriangle) +
        "transform = { rotate = { axis = [0.0, 1.0, 0.0], angle = 30.0, degrees = true } }\n";
    const Case c = scene_case(text);
    EXPECT_THAT(c.message, StartsWith(at(c.file, text, "degrees")));
    EXPECT_THAT(c.message, HasSubstr("axis, angle"));
}

// --- wrong types ------------------------------------------------------------

TEST(SceneFileErrors, FovAsStringIsAWrongType) {
    const std::string text =
        "[camera]\n"
        "fov = \"wide\"\n";
    const Case c = scene_case(text);
    EXPECT_THAT(c.message, StartsWith(at(c.file, text, "\"wide\"")));
    EXPECT_THAT(c.message, HasSubstr("key 'fov' in [camera]: is a string"));
    EXPECT_THAT(c.message, HasSubstr("expected a number"));
}

TEST(SceneFileErrors, FractionalWidthIsAWrongType) {
    const std::string text =
        "[image]\n"
        "width = 1.5\n";
    const Case c = scene_case(text);
    EXPECT_THAT(c.message, StartsWith(at(c.file, text, "1.5")));
    EXPECT_THAT(c.message, HasSubstr("key 'width'"));
    EXPECT_THAT(c.message, HasSubstr("is a float"));
    EXPECT_THAT(c.message, HasSubstr("expected an integer"));
}

TEST(SceneFileErrors, EyeWithTwoElements) {
    const std::string text =
        "[camera]\n"
        "eye = [1, 2]\n";
    const Case c = scene_case(text);
    EXPECT_THAT(c.message, StartsWith(at(c.file, text, "[1, 2]")));
    EXPECT_THAT(c.message, HasSubstr("key 'eye'"));
    EXPECT_THAT(c.message, HasSubstr("has 2 elements"));
    EXPECT_THAT(c.message, HasSubstr("an array of 3 numbers"));
}

TEST(SceneFileErrors, NonNumberInsideAVectorPointsAtTheElement) {
    const std::string text =
        "[image]\n"
        "background = [0.1, \"dark\", 0.3]\n";
    const Case c = scene_case(text);
    EXPECT_THAT(c.message, StartsWith(at(c.file, text, "\"dark\"")));
    EXPECT_THAT(c.message, HasSubstr("key 'background'"));
}

TEST(SceneFileErrors, ProjectionAsNumber) {
    const std::string text = "[camera]\nprojection = 1\n";
    const Case c = scene_case(text);
    EXPECT_THAT(c.message, StartsWith(at(c.file, text, "1")));
    EXPECT_THAT(c.message, HasSubstr("key 'projection'"));
    EXPECT_THAT(c.message, HasSubstr("expected a string"));
}

TEST(SceneFileErrors, UnknownProjection) {
    const std::string text = "[camera]\nprojection = \"fisheye\"\n";
    const Case c = scene_case(text);
    EXPECT_THAT(c.message, StartsWith(at(c.file, text, "projection")));
    EXPECT_THAT(c.message, HasSubstr("'fisheye'"));
    EXPECT_THAT(c.message, HasSubstr("\"perspective\" or \"orthographic\""));
}

TEST(SceneFileErrors, ImageThatIsNotATable) {
    const std::string text = "image = 512\n";
    const Case c = scene_case(text);
    EXPECT_THAT(c.message, StartsWith(at(c.file, text, "512")));
    EXPECT_THAT(c.message, HasSubstr("key 'image'"));
    EXPECT_THAT(c.message, HasSubstr("expected a table"));
}

TEST(SceneFileErrors, ObjectThatIsASingleTable) {
    const std::string text = "[object]\ntype = \"mesh\"\n";
    const Case c = scene_case(text);
    EXPECT_THAT(c.message, StartsWith(c.file.string() + ":1:"));
    EXPECT_THAT(c.message, HasSubstr("key 'object'"));
    EXPECT_THAT(c.message, HasSubstr("[[object]]"));
}

TEST(SceneFileErrors, ColorAsString) {
    const std::string text = std::string(kTriangle) + "color = \"red\"\n";
    const Case c = scene_case(text);
    EXPECT_THAT(c.message, StartsWith(at(c.file, text, "\"red\"")));
    EXPECT_THAT(c.message, HasSubstr("key 'color'"));
}

TEST(SceneFileErrors, InfiniteFov) {
    const std::string text = "[camera]\nfov = inf\n";
    const Case c = scene_case(text);
    EXPECT_THAT(c.message, StartsWith(at(c.file, text, "inf")));
    EXPECT_THAT(c.message, HasSubstr("not finite"));
}

// --- missing required keys --------------------------------------------------

TEST(SceneFileErrors, ObjectWithoutType) {
    const std::string text =
        "[image]\n"
        "width = 8\n"
        "\n"
        "[[object]]\n"
        "shape = \"box\"\n";
    const Case c = scene_case(text);
    EXPECT_THAT(c.message, StartsWith(at(c.file, text, "[[object]]")));
    EXPECT_THAT(c.message, HasSubstr("[[object]] #1 has no key 'type'"));
}

TEST(SceneFileErrors, PointLightWithoutPosition) {
    const std::string text =
        "[[light]]\n"
        "type = \"ambient\"\n"
        "\n"
        "[[light]]\n"
        "type = \"point\"\n"
        "intensity = 0.5\n";
    const Case c = scene_case(text);
    EXPECT_THAT(c.message, StartsWith(at(c.file, text, "[[light]]", 2)));
    EXPECT_THAT(c.message, HasSubstr("[[light]] #2 has no key 'position'"));
    EXPECT_THAT(c.message, HasSubstr("position = [x, y, z]"));
}

TEST(SceneFileErrors, LightWithoutType) {
    const std::string text = "[[light]]\nintensity = 0.5\n";
    const Case c = scene_case(text);
    EXPECT_THAT(c.message, StartsWith(c.file.string() + ":1:1: "));
    EXPECT_THAT(c.message, HasSubstr("has no key 'type'"));
}

TEST(SceneFileErrors, UnknownLightType) {
    const std::string text = "[[light]]\ntype = \"spot\"\n";
    const Case c = scene_case(text);
    EXPECT_THAT(c.message, StartsWith(at(c.file, text, "type")));
    EXPECT_THAT(c.message, HasSubstr("'spot'"));
    EXPECT_THAT(c.message, HasSubstr("\"directional\", \"point\" or \"ambient\""));
}

TEST(SceneFileErrors, ZeroLightDirection) {
    const std::string text = "[[light]]\ntype = \"directional\"\ndirection = [0, 0, 0]\n";
    const Case c = scene_case(text);
    EXPECT_THAT(c.message, StartsWith(at(c.file, text, "direction =")));
    EXPECT_THAT(c.message, HasSubstr("is zero"));
}

TEST(SceneFileErrors, InlineMeshWithoutTriangles) {
    const std::string text =
        "[[object]]\n"
        "type = \"mesh\"\n"
        "vertices = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]\n";
    const Case c = scene_case(text);
    EXPECT_THAT(c.message, StartsWith(c.file.string() + ":1:1: "));
    EXPECT_THAT(c.message, HasSubstr("key 'triangles'"));
    EXPECT_THAT(c.message, HasSubstr("is missing"));
}

TEST(SceneFileErrors, RotateWithoutAngle) {
    const std::string text = std::string(kTriangle) + "transform = { rotate = { axis = [0.0, 1.0, 0.0] } }\n";
    const Case c = scene_case(text);
    EXPECT_THAT(c.message, StartsWith(at(c.file, text, "{ axis")));
    EXPECT_THAT(c.message, HasSubstr("has no key 'angle'"));
}

// --- mesh sources -----------------------------------------------------------

TEST(SceneFileErrors, MissingMeshFileNamesKeyAndResolvedPath) {
    const fs::path dir = fresh_test_dir();
    const std::string text =
        "[[object]]\n"
        "type = \"mesh\"\n"
        "file = \"meshes/fin.obj\"\n";
    const fs::path file = write_file(dir / "scene.toml", text);
    const std::string message = scene_error(file);
    EXPECT_THAT(message, StartsWith(at(file, text, "file =")));
    EXPECT_THAT(message, HasSubstr("key 'file'"));
    EXPECT_THAT(message, HasSubstr("'" + (dir / "meshes" / "fin.obj").string() + "'"));
}

TEST(SceneFileErrors, UnreadableMeshFileNamesTheMeshFile) {
    const fs::path dir = fresh_test_dir();
    const fs::path mesh = write_file(dir / "broken.obj", "v 0 0 0\nl 1 1\n");
    const fs::path file =
        write_file(dir / "scene.toml", "[[object]]\ntype = \"mesh\"\nfile = \"broken.obj\"\n");
    EXPECT_THAT(scene_error(file), StartsWith(mesh.string() + ": "));
}

TEST(SceneFileErrors, UnknownObjectType) {
    const std::string text =
        "[[object]]\n"
        "type = \"teapot\"\n";
    const Case c = scene_case(text);
    EXPECT_THAT(c.message, StartsWith(at(c.file, text, "type")));
    EXPECT_THAT(c.message, HasSubstr("'teapot'"));
    EXPECT_THAT(c.message, HasSubstr("\"mesh\""));
}

TEST(SceneFileErrors, UnknownShape) {
    const std::string text =
        "[[object]]\n"
        "type = \"mesh\"\n"
        "shape = \"torus\"\n";
    const Case c = scene_case(text);
    EXPECT_THAT(c.message, StartsWith(at(c.file, text, "shape")));
    EXPECT_THAT(c.message, HasSubstr("'torus'"));
    EXPECT_THAT(c.message, HasSubstr("box, sphere, plane or cylinder"));
}

TEST(SceneFileErrors, MoreThanOneMeshSource) {
    const std::string text =
        "[image]\n"
        "width = 8\n"
        "[[object]]\n"
        "type = \"mesh\"\n"
        "shape = \"box\"\n"
        "vertices = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]\n"
        "triangles = [[0, 1, 2]]\n";
    const Case c = scene_case(text);
    EXPECT_THAT(c.message, StartsWith(at(c.file, text, "[[object]]")));
    EXPECT_THAT(c.message, HasSubstr("names 2 mesh sources"));
    EXPECT_THAT(c.message, HasSubstr("exactly one of file, shape or vertices/triangles"));
}

// A misspelt source key is an unknown key, named where it is, not "no source".
TEST(SceneFileErrors, MisspeltMeshSourceIsNamedAsUnknownKey) {
    for (const char* line : {"files = \"tri.obj\"\n", "shpae = \"box\"\n", "vertex = [[0.0, 0.0, 0.0]]\n"}) {
        const std::string text = std::string("[[object]]\ntype = \"mesh\"\ncolor = [1.0, 1.0, 1.0]\n") + line;
        const Case c = scene_case(text);
        const std::string key = std::string(line).substr(0, std::string(line).find(' '));
        EXPECT_THAT(c.message, StartsWith(c.file.string() + ":4:1: ")) << line;
        EXPECT_THAT(c.message, HasSubstr("unknown key '" + key + "' in [[object]] #1")) << line;
        EXPECT_THAT(c.message, HasSubstr("file, shape")) << line;
    }
}

TEST(SceneFileErrors, NoMeshSource) {
    const std::string text = "[[object]]\ntype = \"mesh\"\ncolor = [1.0, 1.0, 1.0]\n";
    const Case c = scene_case(text);
    EXPECT_THAT(c.message, StartsWith(c.file.string() + ":1:1: "));
    EXPECT_THAT(c.message, HasSubstr("names 0 mesh sources"));
}

TEST(SceneFileErrors, TriangleIndexOutOfRange) {
    const std::string text =
        "[[object]]\n"
        "type = \"mesh\"\n"
        "vertices = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]\n"
        "triangles = [[0, 1, 2], [2, 1, 3]]\n";
    const Case c = scene_case(text);
    EXPECT_THAT(c.message, StartsWith(at(c.file, text, "3]]")));
    EXPECT_THAT(c.message, HasSubstr("key 'triangles'"));
    EXPECT_THAT(c.message, HasSubstr("an integer from 0 to 2"));
}

TEST(SceneFileErrors, NegativeTriangleIndex) {
    const std::string text =
        "[[object]]\n"
        "type = \"mesh\"\n"
        "vertices = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]\n"
        "triangles = [[0, -1, 2]]\n";
    const Case c = scene_case(text);
    EXPECT_THAT(c.message, StartsWith(at(c.file, text, "-1")));
}

TEST(SceneFileErrors, FractionalTriangleIndex) {
    const std::string text =
        "[[object]]\n"
        "type = \"mesh\"\n"
        "vertices = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]\n"
        "triangles = [[0, 1.0, 2]]\n";
    const Case c = scene_case(text);
    EXPECT_THAT(c.message, StartsWith(at(c.file, text, "1.0, 2]")));
}

TEST(SceneFileErrors, TriangleWithFourIndices) {
    const std::string text =
        "[[object]]\n"
        "type = \"mesh\"\n"
        "vertices = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]\n"
        "triangles = [[0, 1, 2, 0]]\n";
    const Case c = scene_case(text);
    EXPECT_THAT(c.message, StartsWith(at(c.file, text, "[0, 1, 2, 0]")));
    EXPECT_THAT(c.message, HasSubstr("three indices"));
}

TEST(SceneFileErrors, VertexWithTwoCoordinates) {
    const std::string text =
        "[[object]]\n"
        "type = \"mesh\"\n"
        "vertices = [[0.0, 0.0, 0.0], [1.0, 0.0], [0.0, 1.0, 0.0]]\n"
        "triangles = [[0, 1, 2]]\n";
    const Case c = scene_case(text);
    EXPECT_THAT(c.message, StartsWith(at(c.file, text, "[1.0, 0.0]")));
    EXPECT_THAT(c.message, HasSubstr("key 'vertices'"));
}

TEST(SceneFileErrors, WrongNumberOfNormals) {
    const std::string text = std::string(kTriangle) + "normals = [[0.0, 0.0, 1.0]]\n";
    const Case c = scene_case(text);
    EXPECT_THAT(c.message, StartsWith(at(c.file, text, "normals")));
    EXPECT_THAT(c.message, HasSubstr("one per vertex (3)"));
}

// --- out of range -----------------------------------------------------------

TEST(SceneFileErrors, ZeroWidth) {
    const std::string text =
        "[image]\n"
        "height = 48\n"
        "width = 0\n";
    const Case c = scene_case(text);
    EXPECT_THAT(c.message, StartsWith(at(c.file, text, "width")));
    EXPECT_THAT(c.message, HasSubstr("key 'width'"));
    EXPECT_THAT(c.message, HasSubstr("is 0"));
    EXPECT_THAT(c.message, HasSubstr("an integer from 1 to 32768"));
}

TEST(SceneFileErrors, AbsurdHeight) {
    const std::string text = "[image]\nheight = 100000000000\n";
    const Case c = scene_case(text);
    EXPECT_THAT(c.message, StartsWith(at(c.file, text, "height")));
    EXPECT_THAT(c.message, HasSubstr("is 100000000000"));
}

TEST(SceneFileErrors, ZeroSamplesPerPixel) {
    const std::string text =
        "[image]\n"
        "width = 16\n"
        "height = 16\n"
        "samples_per_pixel = 0\n";
    const Case c = scene_case(text);
    EXPECT_THAT(c.message, StartsWith(at(c.file, text, "samples_per_pixel")));
    EXPECT_THAT(c.message, HasSubstr("key 'samples_per_pixel'"));
    EXPECT_THAT(c.message, HasSubstr("an integer from 1 to"));
}

TEST(SceneFileErrors, OpacityThresholdAboveOne) {
    const std::string text =
        "[render]\n"
        "opacity_threshold = 1.5\n";
    const Case c = scene_case(text);
    EXPECT_THAT(c.message, StartsWith(at(c.file, text, "opacity_threshold")));
    EXPECT_THAT(c.message, HasSubstr("key 'opacity_threshold' in [render]"));
    EXPECT_THAT(c.message, HasSubstr("(0, 1]"));
}

TEST(SceneFileErrors, AdaptiveToleranceOutsideZeroToOne) {
    for (const char* value : {"-0.01", "1.5"}) {
        const std::string text = std::string("[render]\nadaptive_tolerance = ") + value + "\n";
        const Case c = scene_case(text);
        EXPECT_THAT(c.message, StartsWith(at(c.file, text, "adaptive_tolerance"))) << value;
        EXPECT_THAT(c.message, HasSubstr("[0, 1]")) << value;
    }
}

TEST(SceneFileErrors, OpacityThresholdZero) {
    const std::string text = "[render]\nopacity_threshold = 0.0\n";
    const Case c = scene_case(text);
    EXPECT_THAT(c.message, StartsWith(at(c.file, text, "opacity_threshold")));
}

TEST(SceneFileErrors, NegativeSphereRadius) {
    const std::string text = "[[object]]\ntype = \"mesh\"\nshape = \"sphere\"\nradius = -1.0\n";
    const Case c = scene_case(text);
    EXPECT_THAT(c.message, StartsWith(at(c.file, text, "radius")));
    EXPECT_THAT(c.message, HasSubstr("a positive number"));
}

TEST(SceneFileErrors, TooFewSegments) {
    const std::string text = "[[object]]\ntype = \"mesh\"\nshape = \"cylinder\"\nsegments = 2\n";
    const Case c = scene_case(text);
    EXPECT_THAT(c.message, StartsWith(at(c.file, text, "segments")));
    EXPECT_THAT(c.message, HasSubstr("an integer from 3 to 4096"));
}

TEST(SceneFileErrors, FlatBox) {
    const std::string text = "[[object]]\ntype = \"mesh\"\nshape = \"box\"\nsize = [1.0, 0.0, 1.0]\n";
    const Case c = scene_case(text);
    EXPECT_THAT(c.message, StartsWith(at(c.file, text, "size")));
}

TEST(SceneFileErrors, ZeroScaleTransform) {
    const std::string text = std::string(kTriangle) + "transform = { scale = 0.0 }\n";
    const Case c = scene_case(text);
    EXPECT_THAT(c.message, StartsWith(at(c.file, text, "transform")));
    EXPECT_THAT(c.message, HasSubstr("key 'transform'"));
    EXPECT_THAT(c.message, HasSubstr("singular"));
}

TEST(SceneFileErrors, ZeroRotationAxis) {
    const std::string text =
        std::string(kTriangle) + "transform = { rotate = { axis = [0.0, 0.0, 0.0], angle = 10.0 } }\n";
    const Case c = scene_case(text);
    EXPECT_THAT(c.message, StartsWith(at(c.file, text, "transform")));
    EXPECT_THAT(c.message, HasSubstr("axis is zero"));
}

// --- cameras that are no camera ---------------------------------------------

TEST(SceneFileErrors, UpParallelToTheView) {
    const std::string text =
        "[image]\n"
        "width = 8\n"
        "\n"
        "[camera]\n"
        "eye = [0.0, 10.0, 0.0]\n"
        "look_at = [0.0, 0.0, 0.0]\n"
        "up = [0.0, 1.0, 0.0]\n";
    const Case c = scene_case(text);
    // At the key that causes it: `up` on line 7.
    EXPECT_THAT(c.message, StartsWith(c.file.string() + ":7:1: key 'up' in [camera]"));
    EXPECT_THAT(c.message, HasSubstr("parallel"));
}

TEST(SceneFileErrors, EyeOnLookAt) {
    const std::string text = "[camera]\neye = [1.0, 2.0, 3.0]\nlook_at = [1.0, 2.0, 3.0]\n";
    const Case c = scene_case(text);
    EXPECT_THAT(c.message, StartsWith(c.file.string() + ":3:1: key 'look_at' in [camera]"));
    EXPECT_THAT(c.message, HasSubstr("the eye's position"));
}

TEST(SceneFileErrors, FovOf180Degrees) {
    const std::string text = "[camera]\nfov = 180.0\n";
    const Case c = scene_case(text);
    EXPECT_THAT(c.message, StartsWith(c.file.string() + ":2:1: key 'fov' in [camera]"));
    EXPECT_THAT(c.message, HasSubstr("strictly between 0 and 180"));
}

TEST(SceneFileErrors, OrthographicWithZeroViewHeight) {
    const std::string text = "[camera]\nprojection = \"orthographic\"\nview_height = 0.0\n";
    const Case c = scene_case(text);
    EXPECT_THAT(c.message, StartsWith(c.file.string() + ":3:1: key 'view_height' in [camera]"));
}

TEST(SceneFileErrors, ErrorNamesTheSceneFileEvenWhenItsFolderIsRelative) {
    // The path as the user gave it, not a rewritten one.
    const fs::path dir = fresh_test_dir();
    const fs::path file = write_file(dir / "sub dir" / "my scene.toml", "[image]\nwidth = -3\n");
    EXPECT_THAT(scene_error(file), StartsWith(file.string() + ":2:1: "));
}

// --- what a good scene gives ------------------------------------------------

TEST(SceneFile, EmptySceneHasTheDocumentedDefaults) {
    const fs::path file = write_file(fresh_test_dir() / "empty.toml", "");
    const Scene scene = read_scene(file);
    EXPECT_EQ(scene.source, file);
    EXPECT_EQ(scene.image.width, 512);
    EXPECT_EQ(scene.image.height, 512);
    EXPECT_EQ(scene.image.samples_per_pixel, 1);
    EXPECT_EQ(scene.image.background, glm::dvec3(0.0));
    EXPECT_EQ(scene.camera.projection, Projection::perspective);
    EXPECT_EQ(scene.camera.eye, glm::dvec3(0.0, 0.0, 10.0));
    EXPECT_EQ(scene.camera.look_at, glm::dvec3(0.0));
    EXPECT_EQ(scene.camera.up, glm::dvec3(0.0, 1.0, 0.0));
    EXPECT_EQ(scene.camera.fov_degrees, 30.0);
    EXPECT_EQ(scene.camera.view_height, 10.0);
    EXPECT_EQ(scene.render.opacity_threshold, 0.99);
    EXPECT_EQ(scene.render.adaptive_tolerance, 0.01);
    EXPECT_TRUE(scene.objects.empty());
}

TEST(SceneFile, DefaultLightsAreAHeadlightAlongTheViewAndSomeAmbient) {
    const std::string text =
        "[camera]\n"
        "eye = [1.0, 2.0, 3.0]\n"
        "look_at = [4.0, 0.0, -1.0]\n";
    const Scene scene = read_scene(write_file(fresh_test_dir() / "s.toml", text));
    ASSERT_EQ(scene.lights.size(), 2u);
    EXPECT_EQ(scene.lights[0].type, Light::Type::directional);
    EXPECT_EQ(scene.lights[0].direction, glm::dvec3(3.0, -2.0, -4.0)) << "from the eye toward look_at";
    EXPECT_EQ(scene.lights[0].intensity, 0.85);
    EXPECT_EQ(scene.lights[1].type, Light::Type::ambient);
    EXPECT_EQ(scene.lights[1].intensity, 0.15);
}

TEST(SceneFile, ExplicitLightsReplaceTheDefaults) {
    const std::string text =
        "[[light]]\n"
        "type = \"point\"\n"
        "position = [1.0, 2.0, 3.0]\n"
        "intensity = 0.4\n"
        "color = [1.0, 0.5, 0.25]\n"
        "[[light]]\n"
        "type = \"directional\"\n"
        "direction = [0, -1, 0]\n"
        "[[light]]\n"
        "type = \"ambient\"\n"
        "intensity = 0.1\n";
    const Scene scene = read_scene(write_file(fresh_test_dir() / "s.toml", text));
    ASSERT_EQ(scene.lights.size(), 3u);
    EXPECT_EQ(scene.lights[0].type, Light::Type::point);
    EXPECT_EQ(scene.lights[0].position, glm::dvec3(1.0, 2.0, 3.0));
    EXPECT_EQ(scene.lights[0].intensity, 0.4);
    EXPECT_EQ(scene.lights[0].color, glm::dvec3(1.0, 0.5, 0.25));
    EXPECT_EQ(scene.lights[1].type, Light::Type::directional);
    EXPECT_EQ(scene.lights[1].direction, glm::dvec3(0.0, -1.0, 0.0)) << "integers are numbers too";
    EXPECT_EQ(scene.lights[1].intensity, 1.0);
    EXPECT_EQ(scene.lights[1].color, glm::dvec3(1.0));
    EXPECT_EQ(scene.lights[2].type, Light::Type::ambient);
    EXPECT_EQ(scene.lights[2].intensity, 0.1);
}

TEST(SceneFile, EveryDocumentedKeyIsRead) {
    const std::string text =
        "[image]\n"
        "width = 320\n"
        "height = 200\n"
        "samples_per_pixel = 4\n"
        "background = [0.1, 0.2, 0.3]\n"
        "\n"
        "[camera]\n"
        "projection = \"orthographic\"\n"
        "eye = [26.0, 20.3, 40.8]\n"
        "look_at = [3.3, 4.2, 2.9]\n"
        "up = [0.0, 0.0, 1.0]\n"
        "fov = 45\n"
        "view_height = 12.5\n"
        "\n"
        "[render]\n"
        "opacity_threshold = 0.5\n"
        "adaptive_tolerance = 0\n";
    const Scene scene = read_scene(write_file(fresh_test_dir() / "s.toml", text));
    EXPECT_EQ(scene.image.width, 320);
    EXPECT_EQ(scene.image.height, 200);
    EXPECT_EQ(scene.image.samples_per_pixel, 4);
    EXPECT_EQ(scene.image.background, glm::dvec3(0.1, 0.2, 0.3));
    EXPECT_EQ(scene.camera.projection, Projection::orthographic);
    EXPECT_EQ(scene.camera.eye, glm::dvec3(26.0, 20.3, 40.8));
    EXPECT_EQ(scene.camera.look_at, glm::dvec3(3.3, 4.2, 2.9));
    EXPECT_EQ(scene.camera.up, glm::dvec3(0.0, 0.0, 1.0));
    EXPECT_EQ(scene.camera.fov_degrees, 45.0);
    EXPECT_EQ(scene.camera.view_height, 12.5);
    EXPECT_EQ(scene.render.opacity_threshold, 0.5);
    EXPECT_EQ(scene.render.adaptive_tolerance, 0.0);
}

TEST(SceneFile, ImageWithoutCameraKeepsCameraDefaults) {
    const Scene scene = read_scene(write_file(fresh_test_dir() / "s.toml", "[image]\nwidth = 10\n"));
    EXPECT_EQ(scene.image.width, 10);
    EXPECT_EQ(scene.image.height, 512) << "height keeps its default";
    EXPECT_EQ(scene.camera.eye, glm::dvec3(0.0, 0.0, 10.0));
}

TEST(SceneFile, InlineMeshKeepsItsVerticesTrianglesAndColor) {
    const std::string text =
        "[[object]]\n"
        "type = \"mesh\"\n"
        "color = [0.9, 0.1, 0.2]\n"
        "vertices = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]\n"
        "triangles = [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]]\n";
    const Scene scene = read_scene(write_file(fresh_test_dir() / "s.toml", text));
    ASSERT_EQ(scene.objects.size(), 1u);
    const TriangleMesh& mesh = mesh_of(scene, 0);
    EXPECT_EQ(mesh.triangle_count(), 4u);
    ASSERT_EQ(mesh.positions().size(), 4u);
    EXPECT_EQ(mesh.positions()[0], glm::dvec3(0.0, 0.0, 0.0));
    EXPECT_EQ(mesh.positions()[1], glm::dvec3(1.0, 0.0, 0.0));
    EXPECT_EQ(mesh.positions()[2], glm::dvec3(0.0, 1.0, 0.0));
    EXPECT_EQ(mesh.positions()[3], glm::dvec3(0.0, 0.0, 1.0));
    EXPECT_EQ(mesh.zero_area_count(), 0u);
}

TEST(SceneFile, InlineNormalsAreUsed) {
    const std::string text =
        std::string(kTriangle) + "normals = [[0.0, 0.0, 2.0], [0.0, 3.0, 0.0], [4.0, 0.0, 0.0]]\n";
    const Scene scene = read_scene(write_file(fresh_test_dir() / "s.toml", text));
    const TriangleMesh& mesh = mesh_of(scene, 0);
    ASSERT_EQ(mesh.normals().size(), 3u);
    expect_near(mesh.normals()[0], {0.0, 0.0, 1.0});
    expect_near(mesh.normals()[1], {0.0, 1.0, 0.0});
    expect_near(mesh.normals()[2], {1.0, 0.0, 0.0});
}

// Unit points on the axes through the table form: scale, then rotate, then
// translate, whatever order the table is written in.
TEST(SceneFile, TransformTableAppliesScaleRotateTranslate) {
    const std::string text =
        "[[object]]\n"
        "type = \"mesh\"\n"
        "vertices = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]\n"
        "triangles = [[0, 1, 2]]\n"
        "transform = { translate = [10.0, 0.0, 0.0], rotate = { axis = [0.0, 0.0, 2.0], angle = 90.0 }, "
        "scale = 2.0 }\n";
    const Scene scene = read_scene(write_file(fresh_test_dir() / "s.toml", text));
    const auto& p = mesh_of(scene, 0).positions();
    ASSERT_EQ(p.size(), 3u);
    // (1,0,0) -> (2,0,0) -> (0,2,0) -> (10,2,0), and so on.
    expect_near(p[0], {10.0, 2.0, 0.0});
    expect_near(p[1], {8.0, 0.0, 0.0});
    expect_near(p[2], {10.0, 0.0, 2.0});
}

TEST(SceneFile, TransformTableWithVectorScale) {
    const std::string text =
        std::string(kTriangle) + "transform = { scale = [2.0, 3.0, 4.0], translate = [0.0, 0.0, 1.0] }\n";
    const Scene scene = read_scene(write_file(fresh_test_dir() / "s.toml", text));
    const auto& p = mesh_of(scene, 0).positions();
    expect_near(p[0], {0.0, 0.0, 1.0});
    expect_near(p[1], {2.0, 0.0, 1.0});
    expect_near(p[2], {0.0, 3.0, 1.0});
}

TEST(SceneFile, TransformArrayAppliesStepsInTheOrderWritten) {
    const std::string text =
        "[[object]]\n"
        "type = \"mesh\"\n"
        "vertices = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]\n"
        "triangles = [[0, 1, 2]]\n"
        "transform = [ { translate = [10.0, 0.0, 0.0] },\n"
        "              { rotate = { axis = [0.0, 0.0, 1.0], angle = 90.0 } },\n"
        "              { scale = [1.0, 2.0, 3.0] } ]\n";
    const Scene scene = read_scene(write_file(fresh_test_dir() / "s.toml", text));
    const auto& p = mesh_of(scene, 0).positions();
    ASSERT_EQ(p.size(), 3u);
    // (1,0,0) -> (11,0,0) -> (0,11,0) -> (0,22,0)
    expect_near(p[0], {0.0, 22.0, 0.0});
    // (0,1,0) -> (10,1,0) -> (-1,10,0) -> (-1,20,0)
    expect_near(p[1], {-1.0, 20.0, 0.0});
    // (0,0,1) -> (10,0,1) -> (0,10,1) -> (0,20,3)
    expect_near(p[2], {0.0, 20.0, 3.0});
}

TEST(SceneFile, TransformArrayMayRepeatSteps) {
    const std::string text =
        std::string(kTriangle) +
        "transform = [ { translate = [1.0, 0.0, 0.0] }, { scale = 2.0 }, { translate = [1.0, 0.0, 0.0] } ]\n";
    const Scene scene = read_scene(write_file(fresh_test_dir() / "s.toml", text));
    const auto& p = mesh_of(scene, 0).positions();
    expect_near(p[0], {3.0, 0.0, 0.0});  // (0,0,0) -> (1,0,0) -> (2,0,0) -> (3,0,0)
    expect_near(p[1], {5.0, 0.0, 0.0});
    expect_near(p[2], {3.0, 2.0, 0.0});
}

TEST(SceneFile, TransformStepWithTwoKeysIsAnError) {
    const std::string text =
        std::string(kTriangle) + "transform = [ { translate = [1.0, 0.0, 0.0], scale = 2.0 } ]\n";
    const Case c = scene_case(text);
    EXPECT_THAT(c.message, StartsWith(at(c.file, text, "{ translate")));
    EXPECT_THAT(c.message, HasSubstr("one key"));
}

TEST(SceneFile, TransformOfWrongType) {
    const std::string text = std::string(kTriangle) + "transform = \"identity\"\n";
    const Case c = scene_case(text);
    EXPECT_THAT(c.message, StartsWith(at(c.file, text, "\"identity\"")));
    EXPECT_THAT(c.message, HasSubstr("a table or an array of steps"));
}

TEST(SceneFile, MeshFileIsResolvedAgainstTheSceneFolder) {
    const fs::path dir = fresh_test_dir();
    write_file(dir / "scenes" / "meshes" / "tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    // A file of the same name where the working directory would resolve it:
    // it must not be the one loaded.
    const std::string text =
        "[[object]]\n"
        "type = \"mesh\"\n"
        "file = \"meshes/tri.obj\"\n"
        "transform = { translate = [0.0, 0.0, -5.0] }\n";
    const fs::path file = write_file(dir / "scenes" / "scene.toml", text);
    ASSERT_NE(fs::current_path(), dir / "scenes");
    const Scene scene = read_scene(file);
    ASSERT_EQ(scene.objects.size(), 1u);
    const TriangleMesh& mesh = mesh_of(scene, 0);
    EXPECT_EQ(mesh.triangle_count(), 1u);
    ASSERT_EQ(mesh.positions().size(), 3u);
    for (const auto& p : mesh.positions()) EXPECT_EQ(p.z, -5.0);
}

TEST(SceneFile, MeshFileWithParentFolderPath) {
    const fs::path dir = fresh_test_dir();
    write_file(dir / "data" / "quad.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n");
    const fs::path file =
        write_file(dir / "scenes" / "s.toml", "[[object]]\ntype = \"mesh\"\nfile = \"../data/quad.obj\"\n");
    const Scene scene = read_scene(file);
    EXPECT_EQ(mesh_of(scene, 0).triangle_count(), 2u);
}

TEST(SceneFile, AbsoluteMeshPathIsUsedAsIs) {
    const fs::path dir = fresh_test_dir();
    const fs::path mesh =
        fs::absolute(write_file(dir / "elsewhere" / "tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"));
    const fs::path file = write_file(dir / "scenes" / "s.toml",
                                     "[[object]]\ntype = \"mesh\"\nfile = \"" + mesh.string() + "\"\n");
    EXPECT_EQ(mesh_of(read_scene(file), 0).triangle_count(), 1u);
}

TEST(SceneFile, BuiltInShapesLoad) {
    const std::string text =
        "[[object]]\ntype = \"mesh\"\nshape = \"box\"\nsize = [2.0, 4.0, 6.0]\n"
        "[[object]]\ntype = \"mesh\"\nshape = \"sphere\"\nradius = 3.0\nsegments = 8\n"
        "[[object]]\ntype = \"mesh\"\nshape = \"plane\"\nsize = [2.0, 8.0]\n"
        "[[object]]\ntype = \"mesh\"\nshape = \"cylinder\"\nradius = 0.5\nheight = 2.0\nsegments = 12\n";
    const Scene scene = read_scene(write_file(fresh_test_dir() / "s.toml", text));
    ASSERT_EQ(scene.objects.size(), 4u);
    // The box spans its size, centred on the origin.
    glm::dvec3 lo(1e300), hi(-1e300);
    for (const auto& p : mesh_of(scene, 0).positions()) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    expect_near(lo, {-1.0, -2.0, -3.0});
    expect_near(hi, {1.0, 2.0, 3.0});
    EXPECT_EQ(mesh_of(scene, 0).triangle_count(), 12u);
    // Every sphere vertex lies on its radius.
    for (const auto& p : mesh_of(scene, 1).positions()) EXPECT_NEAR(glm::length(p), 3.0, 1e-12);
    for (std::size_t i = 0; i < 4; ++i) {
        EXPECT_GT(mesh_of(scene, i).triangle_count(), 0u) << "object " << i;
        EXPECT_EQ(mesh_of(scene, i).zero_area_count(), 0u) << "object " << i;
    }
}

TEST(SceneFile, ObjectsKeepTheirOrder) {
    const std::string text = std::string(kTriangle) + "transform = { translate = [0.0, 0.0, 1.0] }\n" +
                             kTriangle + "transform = { translate = [0.0, 0.0, 2.0] }\n";
    const Scene scene = read_scene(write_file(fresh_test_dir() / "s.toml", text));
    ASSERT_EQ(scene.objects.size(), 2u);
    EXPECT_EQ(mesh_of(scene, 0).positions()[0].z, 1.0);
    EXPECT_EQ(mesh_of(scene, 1).positions()[0].z, 2.0);
}

TEST(SceneFile, DemoSceneLoads) {
    const fs::path demo = fs::path(HEXRAY_SOURCE_DIR) / "scenes" / "demo.toml";
    const Scene scene = read_scene(demo);
    ASSERT_EQ(scene.objects.size(), 2u) << "the O-grid's flow and its wall";
    EXPECT_EQ(scene.objects[0]->kind(), "curvilinear_volume");
    EXPECT_EQ(scene.objects[1]->kind(), "grid_surface");
    EXPECT_TRUE(scene.framing.has_value()) << "framed by default";
    EXPECT_TRUE(scene.image.legend);
    EXPECT_GE(scene.lights.size(), 1u);
}

// A message never runs to several lines: the command prints it as one.
TEST(SceneFileErrors, MessagesAreOneLine) {
    const std::string text = "[image]\nwidth = \"a\nb\"\n";
    const Case c = scene_case(text);
    EXPECT_THAT(c.message, Not(HasSubstr("\n")));
}

}  // namespace
}  // namespace hexray
