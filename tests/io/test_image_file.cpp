// write_image / read_image (src/io/image_file.h): PNG 8-bit and TIFF 16-bit
// (sRGB, unassociated alpha) and EXR float (linear, premultiplied), all RGBA,
// written through a temporary file beside the target.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/error.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "io/image_file.h"

#include "support/test_files.h"

namespace hexray {
namespace {

using test::fresh_test_dir;

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::StartsWith;


std::vector<std::string> names_in(const fs::path& dir) {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

// A 5 × 3 premultiplied frame (colour ≤ alpha) with values that test the
// conversions: zero, one, in-between values, partial and tiny alpha.
Image test_image() {
    Image image(5, 3);
    const glm::vec4 straight[15] = {
        {0.2f, 0.4f, 0.6f, 0.25f},  {0.0f, 0.0f, 0.0f, 0.0f},       {1.0f, 1.0f, 1.0f, 1.0f},
        {0.3f, 0.5f, 0.7f, 0.0f},   {0.123f, 0.456f, 0.789f, 0.5f}, {0.9f, 0.1f, 0.05f, 0.75f},
        {0.01f, 0.99f, 0.5f, 1.0f}, {0.6f, 0.3f, 0.2f, 0.1f},       {0.25f, 0.5f, 0.75f, 1.0f},
        {0.4f, 0.4f, 0.4f, 0.004f}, {0.7f, 0.2f, 0.9f, 0.6f},       {0.33f, 0.66f, 0.99f, 0.33f},
        {0.5f, 0.5f, 0.5f, 0.5f},   {0.05f, 0.15f, 0.25f, 0.9f},    {0.8f, 0.6f, 0.4f, 0.2f},
    };
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 5; ++x) {
            const glm::vec4 s = straight[y * 5 + x];
            image.at(x, y) = glm::vec4(glm::vec3(s) * s.w, s.w);
        }
    return image;
}

void expect_round_trip(const fs::path& path, float tolerance) {
    const Image written = test_image();
    write_image(path, written);
    const Image read = read_image(path);
    ASSERT_EQ(read.width(), written.width());
    ASSERT_EQ(read.height(), written.height());
    for (int y = 0; y < written.height(); ++y)
        for (int x = 0; x < written.width(); ++x)
            for (int c = 0; c < 4; ++c) {
                if (tolerance == 0.0f)
                    EXPECT_EQ(read.at(x, y)[c], written.at(x, y)[c])
                        << "pixel " << x << "," << y << " channel " << c;
                else
                    EXPECT_NEAR(read.at(x, y)[c], written.at(x, y)[c], tolerance)
                        << "pixel " << x << "," << y << " channel " << c;
            }
    EXPECT_EQ(names_in(path.parent_path()), std::vector<std::string>{path.filename().string()})
        << "nothing beside the target";
}

// Half a step of the format, in linear units: sRGB's steepest decoding slope
// is 2.4 / 1.055 (at 1), so half a step is at most 1.14 steps of linear.
constexpr float kPngTolerance = 1.2f / 255.0f;
constexpr float kTiffTolerance = 1.2f / 65535.0f;

TEST(ImageFile, PngRoundTripIsWithinHalfAnEightBitStep) {
    expect_round_trip(fresh_test_dir() / "image.png", kPngTolerance);
}

TEST(ImageFile, TiffRoundTripIsWithinHalfASixteenBitStep) {
    expect_round_trip(fresh_test_dir() / "image.tif", kTiffTolerance);
}

TEST(ImageFile, TiffLongExtensionWorksToo) { expect_round_trip(fresh_test_dir() / "image.tiff", kTiffTolerance); }

TEST(ImageFile, ExrRoundTripIsExact) { expect_round_trip(fresh_test_dir() / "image.exr", 0.0f); }

TEST(ImageFile, UppercaseExtensionIsAccepted) {
    EXPECT_TRUE(is_supported_image_extension("a/b.PNG"));
    EXPECT_TRUE(is_supported_image_extension("b.Exr"));
    expect_round_trip(fresh_test_dir() / "IMAGE.PNG", kPngTolerance);
}

TEST(ImageFile, SupportedExtensions) {
    EXPECT_TRUE(is_supported_image_extension("x.png"));
    EXPECT_TRUE(is_supported_image_extension("x.tif"));
    EXPECT_TRUE(is_supported_image_extension("x.tiff"));
    EXPECT_TRUE(is_supported_image_extension("x.exr"));
    EXPECT_FALSE(is_supported_image_extension("x.jpg"));
    EXPECT_FALSE(is_supported_image_extension("x.bmp"));
    EXPECT_FALSE(is_supported_image_extension("x"));
    EXPECT_FALSE(is_supported_image_extension("png"));
    EXPECT_FALSE(is_supported_image_extension("x.png.gz"));
}

// Linear 0.5 is sRGB 0.7354 (1.055 · 0.5^(1/2.4) − 0.055): 188 of 255 and
// 48192 of 65535; linear 0.0031308 is the sRGB curve's knee, 0.04045.
TEST(ImageFile, PngAndTiffStoreSrgbEncodedColour) {
    const fs::path dir = fresh_test_dir();
    Image image(3, 1);
    image.at(0, 0) = {0.5f, 0.0f, 1.0f, 1.0f};
    image.at(1, 0) = {0.0031308f, 0.21586f, 0.018f, 1.0f};
    image.at(2, 0) = {1.5f, -0.5f, 0.5f, 1.0f};  // out of range: clamped after encoding
    write_image(dir / "s.png", image);
    write_image(dir / "s.tif", image);
    const Image png = read_stored_image(dir / "s.png");
    EXPECT_EQ(png.at(0, 0), glm::vec4(188.0f / 255.0f, 0.0f, 1.0f, 1.0f));
    EXPECT_EQ(std::lround(png.at(1, 0).x * 255.0f), 10);   // 0.04045 · 255 = 10.3
    EXPECT_EQ(std::lround(png.at(1, 0).y * 255.0f), 128);  // sRGB 128/255 is linear 0.21586
    EXPECT_EQ(std::lround(png.at(1, 0).z * 255.0f), 36);   // 1.055 · 0.018^(1/2.4) − 0.055 = 0.1428
    EXPECT_EQ(png.at(2, 0), glm::vec4(1.0f, 0.0f, 188.0f / 255.0f, 1.0f));
    const Image tif = read_stored_image(dir / "s.tif");
    EXPECT_NEAR(tif.at(0, 0).x * 65535.0f, 48192.0f, 1.0f);
    EXPECT_NEAR(tif.at(1, 0).z * 65535.0f, 9360.0f, 1.0f);  // 0.142826 · 65535
}

TEST(ImageFile, ExrStoresTheFrameLinearAndPremultiplied) {
    const fs::path path = fresh_test_dir() / "f.exr";
    Image image(2, 1);
    image.at(0, 0) = {0.1f, 0.2f, 0.05f, 0.25f};
    image.at(1, 0) = {0.0f, 0.0f, 0.0f, 0.0f};  // a transparent background holds no colour
    write_image(path, image);
    const Image stored = read_stored_image(path);
    EXPECT_EQ(stored.at(0, 0), image.at(0, 0));
    EXPECT_EQ(stored.at(1, 0), image.at(1, 0));
}

// PNG and TIFF keep alpha unassociated: colour is divided by alpha, then
// encoded, so a viewer compositing the file shows the frame.
TEST(ImageFile, PngAndTiffStoreStraightColourBesideAlpha) {
    const fs::path dir = fresh_test_dir();
    for (const char* name : {"a.png", "a.tif"}) {
        Image image(2, 1);
        image.at(0, 0) = {0.25f, 0.0f, 0.125f, 0.5f};  // straight (0.5, 0, 0.25) at half opacity
        image.at(1, 0) = {0.0f, 0.0f, 0.0f, 0.0f};
        write_image(dir / name, image);
        const Image stored = read_stored_image(dir / name);
        const float scale = std::string(name) == "a.png" ? 255.0f : 65535.0f;
        EXPECT_NEAR(stored.at(0, 0).x * scale, 0.735357f * scale, 1.0f) << name;
        EXPECT_EQ(stored.at(0, 0).y, 0.0f) << name;
        EXPECT_NEAR(stored.at(0, 0).z * scale, 0.537099f * scale, 1.0f) << name;
        EXPECT_NEAR(stored.at(0, 0).w * scale, 0.5f * scale, 0.51f) << name;
        EXPECT_EQ(stored.at(1, 0), glm::vec4(0.0f)) << name;
    }
}

TEST(ImageFile, MetadataNamesTheColourSpace) {
    const fs::path dir = fresh_test_dir();
    for (const char* name : {"m.png", "m.tif", "m.exr"}) write_image(dir / name, test_image());
    EXPECT_EQ(image_color_space(dir / "m.png"), "sRGB");
    EXPECT_EQ(image_color_space(dir / "m.tif"), "sRGB");
    EXPECT_EQ(image_color_space(dir / "m.exr"), "Linear");
}

TEST(ImageFile, ExrKeepsValuesOutsideTheUnitRange) {
    const fs::path path = fresh_test_dir() / "hdr.exr";
    Image image(3, 1);
    image.at(0, 0) = {2.5f, -0.125f, 1000.0f, 1.0f};
    image.at(1, 0) = {1e-8f, 0.1f, 7.0f, 0.5f};
    image.at(2, 0) = {0.0f, 0.0f, 0.0f, 0.0f};
    write_image(path, image);
    const Image read = read_image(path);
    for (int x = 0; x < 3; ++x)
        for (int c = 0; c < 4; ++c) EXPECT_EQ(read.at(x, 0)[c], image.at(x, 0)[c]);
}

TEST(ImageFile, NonSquareImageKeepsItsShape) {
    const fs::path path = fresh_test_dir() / "wide.exr";
    Image image(7, 2);
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 7; ++x) image.at(x, y) = {x / 7.0f, y / 2.0f, 0.5f, 1.0f};
    write_image(path, image);
    const Image read = read_image(path);
    ASSERT_EQ(read.width(), 7);
    ASSERT_EQ(read.height(), 2);
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 7; ++x) EXPECT_EQ(read.at(x, y), image.at(x, y));
}

TEST(ImageFile, UnsupportedExtensionThrowsNamingTheFileAndWritesNothing) {
    const fs::path dir = fresh_test_dir();
    for (const char* name : {"image.bmp", "image.jpg", "image"}) {
        const fs::path path = dir / name;
        try {
            write_image(path, test_image());
            ADD_FAILURE() << name << " was accepted";
        } catch (const InputError& e) {
            EXPECT_THAT(e.what(), StartsWith(path.string() + ": ")) << name;
            EXPECT_THAT(e.what(), HasSubstr(".png")) << "lists what is supported";
        }
    }
    EXPECT_TRUE(names_in(dir).empty());
}

TEST(ImageFile, WriteIntoMissingFolderThrowsAndLeavesNothing) {
    const fs::path dir = fresh_test_dir();
    const fs::path path = dir / "missing" / "image.png";
    try {
        write_image(path, test_image());
        ADD_FAILURE() << "wrote into a missing folder";
    } catch (const InputError& e) {
        EXPECT_THAT(e.what(), StartsWith(path.string() + ": "));
        EXPECT_THAT(e.what(), HasSubstr("does not exist"));
    }
    EXPECT_FALSE(fs::exists(dir / "missing")) << "the folder is not created behind the user's back";
    EXPECT_TRUE(names_in(dir).empty());
}

TEST(ImageFile, OverwritesAnExistingFileAndLeavesNoTemporary) {
    const fs::path dir = fresh_test_dir();
    const fs::path path = dir / "again.exr";
    Image first(1, 1), second(1, 1);
    first.at(0, 0) = {0.1f, 0.2f, 0.3f, 0.4f};
    second.at(0, 0) = {0.9f, 0.8f, 0.7f, 0.6f};
    write_image(path, first);
    write_image(path, second);
    EXPECT_EQ(read_image(path).at(0, 0), second.at(0, 0));
    EXPECT_EQ(names_in(dir), std::vector<std::string>{"again.exr"});
}

// A target that is a folder cannot be replaced: the write fails after the
// temporary file was made, and the temporary must go too.
TEST(ImageFile, FailedReplaceRemovesTheTemporaryAndKeepsTheTarget) {
    const fs::path dir = fresh_test_dir();
    const fs::path path = dir / "taken.png";
    fs::create_directories(path / "inside");
    EXPECT_THROW(write_image(path, test_image()), InputError);
    EXPECT_EQ(names_in(dir), std::vector<std::string>{"taken.png"});
    EXPECT_TRUE(fs::is_directory(path / "inside"));
}

TEST(ImageFile, ReadingAMissingFileThrowsNamingIt) {
    const fs::path path = fresh_test_dir() / "none.png";
    try {
        read_image(path);
        ADD_FAILURE() << "read a missing file";
    } catch (const InputError& e) {
        EXPECT_THAT(e.what(), StartsWith(path.string() + ": "));
    }
}

TEST(ImageFile, ReadingGarbageThrowsNamingIt) {
    const fs::path path = fresh_test_dir() / "garbage.png";
    std::ofstream(path, std::ios::binary) << "\x89PNG but not really, only some bytes";
    try {
        read_image(path);
        ADD_FAILURE() << "read garbage";
    } catch (const InputError& e) {
        EXPECT_THAT(e.what(), StartsWith(path.string() + ": "));
    }
}

TEST(ImageFile, RgbImageReadsWithAlphaOne) {
    // A binary PPM has no alpha channel; OpenImageIO reads it as RGB.
    const fs::path path = fresh_test_dir() / "rgb.ppm";
    {
        std::ofstream out(path, std::ios::binary);
        out << "P6\n2 1\n255\n";
        const unsigned char bytes[6] = {255, 0, 51, 0, 255, 102};
        out.write(reinterpret_cast<const char*>(bytes), 6);
    }
    Image read;
    try {
        read = read_stored_image(path);
    } catch (const InputError& e) {
        GTEST_SKIP() << "OpenImageIO here reads no PPM: " << e.what();
    }
    ASSERT_EQ(read.width(), 2);
    ASSERT_EQ(read.height(), 1);
    EXPECT_FLOAT_EQ(read.at(0, 0).x, 1.0f);
    EXPECT_FLOAT_EQ(read.at(0, 0).z, 0.2f);
    EXPECT_FLOAT_EQ(read.at(1, 0).z, 0.4f);
    EXPECT_EQ(read.at(0, 0).w, 1.0f);
    EXPECT_EQ(read.at(1, 0).w, 1.0f);
}

}  // namespace
}  // namespace hexray
