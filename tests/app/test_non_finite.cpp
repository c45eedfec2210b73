// NaN and infinity in what users hand hexray: coordinates (cells touching
// them are skipped, and `info` counts them), field values (empty nodes:
// transparent), scene numbers (refused, see MalformedInput), and whatever
// still slips through — the frame replaces a non-finite sample, so no image
// ever holds a NaN pixel.

#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include "gtest/gtest.h"
#include "io/image_file.h"
#include "io/volume_file.h"
#include "primitives/curvilinear_volume.h"
#include "scanline/frame.h"
#include "support/run_hexray.h"
#include "support/curvilinear_scenes.h"

namespace hexray {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

bool every_pixel_finite(const Image& image) {
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            const glm::vec4 p = image.at(x, y);
            if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z) || !std::isfinite(p.w)) return false;
        }
    return true;
}

double unit_field(const glm::dvec3&) { return 0.5; }

// The unit cube as 2 × 2 × 2 cells, seen from above, with `value` at the far corner (2, 2, 2).
Scene cube_with_corner_value(float value, std::size_t* usable_cells) {
    const auto box = test::warped_box(3, 0.0, unit_field);
    auto grid = std::make_shared<CurvilinearGrid>(box->dims(), box->points());
    std::vector<float> values(grid->node_count(), 0.5f);
    values[grid->node_index(2, 2, 2)] = value;
    grid->add_field("value", std::move(values));
    CurvilinearVolumeSettings settings;
    settings.field = "value";
    settings.step = 0.01;
    VolumeStyle style;
    style.transfer = TransferFunction({{0.0, glm::dvec3(1.0, 0.6, 0.2)}}, {{0.0, 1.0 - std::exp(-1.0)}});
    auto volume = std::make_unique<CurvilinearVolume>(grid, settings, style);
    *usable_cells = volume->usable_cell_count();
    Scene s;
    s.image.width = s.image.height = 4;
    s.render.adaptive_tolerance = 0.0;  // every pixel traced: each ray's samples are counted
    s.camera.projection = Projection::orthographic;
    s.camera.eye = {0.5, 0.5, 5.0};
    s.camera.look_at = {0.5, 0.5, 0.0};
    s.camera.view_height = 1.0;
    s.render.opacity_threshold = 1.0;
    s.objects.push_back(std::move(volume));
    return s;
}

TEST(NonFinite, FieldValuesMakeTheCellsTouchingThemTransparent) {
    for (float bad : {static_cast<float>(kNaN), static_cast<float>(kInf), static_cast<float>(-kInf)}) {
        std::size_t usable = 0;
        Scene s = cube_with_corner_value(bad, &usable);
        EXPECT_EQ(usable, 7u) << bad << ": only the corner cell (1, 1, 1) touches the far corner";
        FrameStats stats;
        const Image image = render_frame(s, &stats);
        EXPECT_TRUE(every_pixel_finite(image));
        EXPECT_EQ(stats.nonfinite_samples, 0u);
        // Pixel (3, 0) looks down x, y in [0.75, 1] (y flipped: row 0 is the top): half its column is the hole,
        // exactly as if the corner were blanked (CurvilinearVolume.BlankedCellsAreHoles).
        EXPECT_NEAR(image.at(3, 0).w, 1.0 - std::exp(-0.5), 1e-6) << bad;
        EXPECT_NEAR(image.at(0, 3).w, 1.0 - std::exp(-1.0), 1e-6) << bad;
    }
}

// A surface that shades itself NaN: a stand-in for any bug or unchecked value.
class PoisonedSurface final : public Renderable {
public:
    std::string_view kind() const override { return "poisoned"; }
    std::vector<ScreenFootprint> prepare(const Camera& camera) override {
        return {ScreenFootprint{0, camera.width() - 1, 0, camera.height() - 1}};  // the whole screen
    }
    void intersect(const Ray&, std::span<const ElementId>, std::uint32_t self, IntersectionList& list) const override {
        list.add({1.0, self, 0, IntersectionKind::surface, 0.0, 0.0});
    }
    void shade(const Ray&, const Intersection&, const DepthInterval&, const ShadeContext&, Pixel& pixel) const override {
        pixel.composite(glm::dvec3(kNaN, 0.5, kInf), kNaN);
    }
};

TEST(NonFinite, TheFrameReplacesNonFiniteSamplesAndCountsThem) {
    Scene s;
    s.image.width = 5;
    s.image.height = 3;
    s.render.adaptive_tolerance = 0.0;  // every pixel traced: each ray's samples are counted
    s.image.samples_per_pixel = 2;
    s.image.background = {0.25, 0.5, 0.75};
    s.objects.push_back(std::make_unique<PoisonedSurface>());
    FrameStats stats;
    Image image = render_frame(s, &stats);
    EXPECT_TRUE(every_pixel_finite(image));
    EXPECT_EQ(stats.nonfinite_samples, 5u * 3 * 2);
    EXPECT_EQ(image.at(2, 1), glm::vec4(0.0f)) << "nothing: the frame holds no background";
    add_background(image, s.image.background);
    EXPECT_EQ(image.at(2, 1), glm::vec4(0.25f, 0.5f, 0.75f, 1.0f)) << "the background, opaque";
}

TEST(NonFinite, RectilinearVolumeValuesThatAreNotFiniteAreEmptyNodes) {
    test::CommandFolder folder;
    std::string data;
    for (float v : {static_cast<float>(kNaN), 1.0f, 2.0f, 3.0f, 4.0f, static_cast<float>(kInf), 6.0f,
                    static_cast<float>(-kInf)})
        data.append(reinterpret_cast<const char*>(&v), sizeof v);  // little-endian hosts, as the header says
    folder.write("v.nrrd", "NRRD0004\ntype: float\ndimension: 3\nsizes: 2 2 2\nendian: little\nencoding: raw\n\n" + data);
    const RectilinearGrid grid = read_volume(folder.work() / "v.nrrd");
    for (std::size_t n = 0; n < 8; ++n) EXPECT_EQ(grid.is_valid(n), n != 0 && n != 5 && n != 7) << n;
}

// An ASCII PLOT3D grid of 3 × 2 × 2 nodes (two cells), its node `bad` at `value`, and a Q file of rest.
void write_two_cells(const test::CommandFolder& folder, int bad, const std::string& value) {
    std::string x[12] = {"0", "1", "2", "0", "1", "2", "0", "1", "2", "0", "1", "2"};
    x[bad] = value;
    std::string grid = "3 2 2\n";
    for (const auto& v : x) grid += v + " ";
    grid += "\n0 0 0 1 1 1 0 0 0 1 1 1\n0 0 0 0 0 0 1 1 1 1 1 1\n";
    folder.write("two.xyz", grid);
    folder.write("two.q", "3 2 2\n0.3 0 100000 0\n1 1 1 1 1 1 1 1 1 1 1 1\n" + std::string(3, ' ') +
                              "0 0 0 0 0 0 0 0 0 0 0 0\n0 0 0 0 0 0 0 0 0 0 0 0\n0 0 0 0 0 0 0 0 0 0 0 0\n"
                              "2.5 2.5 2.5 2.5 2.5 2.5 2.5 2.5 2.5 2.5 2.5 2.5\n");
}

TEST(NonFinite, InfoCountsNonFiniteNodesAndTheCellsTheyTouch) {
    test::CommandFolder folder;
    write_two_cells(folder, 0, "nan");  // node (0, 0, 0): only the first cell
    const test::CommandResult r = folder.hexray("info --json two.xyz");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("\"touches_invalid\":1,"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\"non_finite_nodes\":1,"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\"total\":2,"), std::string::npos) << r.out;
}

TEST(NonFinite, RenderSkipsCellsWithNonFiniteCoordinatesAndWritesNoNaNPixel) {
    for (const char* bad : {"nan", "inf", "-inf"}) {
        test::CommandFolder folder;
        write_two_cells(folder, 0, bad);
        folder.write("scene.toml",
                     "[image]\nwidth = 12\nheight = 8\ntransparent_background = true\n[camera]\nprojection = \"orthographic\"\n"
                     "eye = [1.0, 0.5, 5.0]\nlook_at = [1.0, 0.5, 0.5]\nview_height = 2.0\n"
                     "[[object]]\ntype = \"curvilinear_volume\"\ngrid = \"two.xyz\"\nsolution = \"two.q\"\n"
                     "field = \"density\"\ntransfer = { points = [[0.0, 1, 1, 1, 0.5], [2.0, 1, 0, 0, 0.5]] }\n");
        const test::CommandResult r = folder.hexray("render scene.toml -o out.exr --stats");
        ASSERT_EQ(r.status, 0) << bad << ": " << r.err;
        EXPECT_NE(r.out.find("\"nonfinite_samples\": 0,"), std::string::npos) << r.out;
        const Image image = read_image(folder.work() / "out.exr");
        EXPECT_TRUE(every_pixel_finite(image)) << bad;
        // The left cell (x in [0, 1]) is a hole; the right one is drawn.
        EXPECT_EQ(image.at(3, 4).w, 0.0f) << bad;
        EXPECT_GT(image.at(8, 4).w, 0.0f) << bad;
    }
}

}  // namespace
}  // namespace hexray
