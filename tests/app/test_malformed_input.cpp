// Every kind of bad input a user can hand `hexray render`, `info` and
// `generate`, run through the real binary: each must exit 2 with exactly one
// line on stderr, `hexray: FILE[:LINE[:COL]]: what (expected what)` (binary
// files `FILE: byte OFFSET: ...`), print nothing on stdout and leave no file
// behind — neither an output nor a temporary one.

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include <algorithm>

#include "app/memory_budget.h"
#include "gmock/gmock.h"
#include "grid/curvilinear_generators.h"
#include "gtest/gtest.h"
#include "io/plot3d_writer.h"
#include "primitives/curvilinear_volume.h"
#include "support/run_hexray.h"

namespace hexray {
namespace {

constexpr int kInputError = 2;

std::string int32s(std::initializer_list<std::int32_t> values) {
    std::string bytes;
    for (std::int32_t v : values)
        for (int b = 0; b < 4; ++b) bytes += static_cast<char>((static_cast<std::uint32_t>(v) >> (8 * b)) & 0xff);
    return bytes;
}

std::string zeros(std::size_t n) { return std::string(n, '\0'); }

// A scene of one object, small enough to render in a blink.
std::string scene_with(const std::string& object) {
    return "[image]\nwidth = 8\nheight = 8\n\n[camera]\neye = [0.0, 0.0, 6.0]\n\n[[object]]\n" + object;
}

const char* const kGoodMesh = "type = \"mesh\"\nshape = \"box\"\n";

class MalformedInput : public ::testing::Test {
protected:
    // Runs `args`, expects `status`, exactly "hexray: MESSAGE\n" on stderr,
    // nothing on stdout, and no file in work/ that was not there before.
    void expect_refused(const std::string& args, const std::string& message, int status = kInputError) {
        const std::vector<std::string> before = folder.names();
        const test::CommandResult r = folder.hexray(args);
        EXPECT_EQ(r.status, status) << "hexray " << args;
        EXPECT_EQ(r.err, "hexray: " + message + "\n") << "hexray " << args;
        EXPECT_EQ(r.out, "") << "hexray " << args;
        EXPECT_EQ(folder.names(), before) << "hexray " << args << " left a file behind";
    }

    // A PLOT3D grid (and, for o_grid_cylinder, Q) file of a generator, written by the library.
    void write_generated(const std::string& generator, GridDims dims, const std::string& grid,
                         const std::string& solution = "", Plot3dWriteOptions options = {}) {
        const GeneratedCurvilinear made = make_curvilinear({generator, dims});
        write_plot3d_grid(folder.work() / grid, std::span(&made.grid, 1), options);
        if (!solution.empty()) write_plot3d_solution(folder.work() / solution, std::span(&*made.solution, 1), options);
    }

    std::string truncated(const std::string& name, std::size_t bytes) {
        return folder.write(name + ".cut", folder.read(name).substr(0, bytes));
    }

    test::CommandFolder folder;
};

// --- PLOT3D files, through `hexray info` ---

TEST_F(MalformedInput, EmptyGridFile) {
    folder.write("empty.xyz", "");
    expect_refused("info empty.xyz", "empty.xyz: the file is empty (expected a PLOT3D grid file)");
}

TEST_F(MalformedInput, MissingGridFile) {
    expect_refused("info missing.xyz", "missing.xyz: cannot read the file: No such file or directory (expected an existing, readable file)");
}

TEST_F(MalformedInput, MissingSolutionFile) {
    write_generated("warped_box", {2, 2, 2}, "box.xyz");
    expect_refused("info box.xyz missing.q", "missing.q: cannot read the file: No such file or directory (expected an existing, readable file)");
}

TEST_F(MalformedInput, TruncatedGrid) {
    write_generated("warped_box", {2, 2, 2}, "box.xyz");  // 20-byte header record, 104-byte data record
    expect_refused("info " + truncated("box.xyz", 60), "box.xyz.cut: byte 20: no PLOT3D grid layout fits this 60-byte file (the likeliest layout, littl"
                   "e-endian, record markers, single block, float32, no iblank, fails: the header's 2x2x2 block 0 o"
                   "f 1 needs 104 bytes here, more than the file holds (expected 124 bytes in all)) (expected a PLO"
                   "T3D grid file, or the layout options (byte order, record markers, precision, iblank, multi-bloc"
                   "k) that fit it)");
}

TEST_F(MalformedInput, TextWhereABinaryGridIsExpected) {
    folder.write("notes.xyz", "This is not a grid, just notes.\n");
    expect_refused("info notes.xyz", "notes.xyz: byte 12: no PLOT3D grid layout fits this 32-byte file (it begins with text, \"This is"
                   " not \", not a binary header) (the likeliest layout, little-endian, no record markers, single bl"
                   "ock, float32, no iblank, fails: the header's 1936287828x544434464x544501614 block 0 of 1 needs "
                   "more than 2^64 bytes here, more than the file holds (expected more than 2^64 bytes in all)) (ex"
                   "pected a PLOT3D grid file, or the layout options (byte order, record markers, precision, iblank"
                   ", multi-block) that fit it)");
}

TEST_F(MalformedInput, RandomBytes) {
    std::mt19937 random(20240607);  // the standard fixes mt19937's sequence, so the message is fixed too
    std::string bytes;
    for (int i = 0; i < 256; ++i) bytes += static_cast<char>(random() & 0xff);
    folder.write("noise.xyz", bytes);
    expect_refused("info noise.xyz", "noise.xyz: byte 0: no PLOT3D grid layout fits this 256-byte file (the likeliest layout, little-"
                   "endian, no record markers, single block, float32, no iblank, fails: block 0 has ni = -113913961"
                   "1 (expected ni >= 1)) (expected a PLOT3D grid file, or the layout options (byte order, record m"
                   "arkers, precision, iblank, multi-block) that fit it)");
}

TEST_F(MalformedInput, DimensionsWhoseProductOverflows) {
    folder.write("huge.xyz", int32s({2000000000, 2000000000, 2000000000}) + zeros(96));
    expect_refused("info huge.xyz", "huge.xyz: byte 12: no PLOT3D grid layout fits this 108-byte file (the likeliest layout, big-end"
                   "ian, no record markers, single block, float32, no iblank, fails: the header's 9713015x9713015x9"
                   "713015 block 0 of 1 needs more than 2^64 bytes here, more than the file holds (expected more th"
                   "an 2^64 bytes in all)) (expected a PLOT3D grid file, or the layout options (byte order, record "
                   "markers, precision, iblank, multi-block) that fit it)");
}

TEST_F(MalformedInput, DimensionsLargerThanTheFile) {
    folder.write("large.xyz", int32s({1000, 1000, 1000}) + zeros(96));
    expect_refused("info large.xyz", "large.xyz: byte 12: no PLOT3D grid layout fits this 108-byte file (the likeliest layout, little"
                   "-endian, no record markers, single block, float32, no iblank, fails: the header's 1000x1000x100"
                   "0 block 0 of 1 needs 12000000000 bytes here, more than the file holds (expected 12000000012 byt"
                   "es in all)) (expected a PLOT3D grid file, or the layout options (byte order, record markers, pr"
                   "ecision, iblank, multi-block) that fit it)");
}

TEST_F(MalformedInput, NegativeDimension) {
    folder.write("negative.xyz", int32s({2, -2, 2}) + zeros(96));
    expect_refused("info negative.xyz", "negative.xyz: byte 0: no PLOT3D grid layout fits this 108-byte file (the likeliest layout, litt"
                   "le-endian, no record markers, single block, float32, no iblank, fails: block 0 has nj = -2 (exp"
                   "ected nj >= 1)) (expected a PLOT3D grid file, or the layout options (byte order, record markers"
                   ", precision, iblank, multi-block) that fit it)");
}

TEST_F(MalformedInput, ZeroDimension) {
    folder.write("zero.xyz", int32s({0, 2, 2}) + zeros(96));
    expect_refused("info zero.xyz", "zero.xyz: byte 0: no PLOT3D grid layout fits this 108-byte file (the likeliest layout, little-e"
                   "ndian, no record markers, single block, float32, no iblank, fails: block 0 has ni = 0 (expected"
                   " ni >= 1)) (expected a PLOT3D grid file, or the layout options (byte order, record markers, pre"
                   "cision, iblank, multi-block) that fit it)");
}

TEST_F(MalformedInput, BlockCountLargerThanTheFile) {
    folder.write("blocks.xyz", int32s({1000000, 2, 2, 2}) + zeros(96));
    expect_refused("info --multi-block yes blocks.xyz", "blocks.xyz: byte 4: no PLOT3D grid layout fits this 112-byte file (the likeliest layout, little"
                   "-endian, no record markers, multi-block, float32, no iblank, fails: the header claims 1000000 b"
                   "locks, more than the file holds (expected 3 integers per block after the block count)) (expecte"
                   "d a PLOT3D grid file, or the layout options (byte order, record markers, precision, iblank, mul"
                   "ti-block) that fit it)");
}

TEST_F(MalformedInput, NegativeBlockCount) {
    folder.write("blocks.xyz", int32s({-3, 2, 2, 2}) + zeros(96));
    expect_refused("info --multi-block yes --record-markers no blocks.xyz", "blocks.xyz: byte 0: no PLOT3D grid layout fits this 112-byte file (the likeliest layout, little"
                   "-endian, no record markers, multi-block, float32, no iblank, fails: block count -3 (expected a "
                   "block count >= 1)) (expected a PLOT3D grid file, or the layout options (byte order, record mark"
                   "ers, precision, iblank, multi-block) that fit it)");
}

TEST_F(MalformedInput, SolutionWithAnotherBlockCountThanTheGrid) {
    write_generated("warped_box", {4, 2, 2}, "box.xyz");
    const GeneratedCurvilinear made = make_curvilinear({"o_grid_cylinder", GridDims{4, 2, 2}});
    const std::vector<FlowSolution> two{*made.solution, *made.solution};
    Plot3dWriteOptions multi;
    multi.multi_block = true;
    write_plot3d_solution(folder.work() / "two.q", two, multi);
    expect_refused("info box.xyz two.q --field density",
                   "two.q: the Q file has 2 blocks but the grid has 1 (expected as many blocks as the grid file)");
}

TEST_F(MalformedInput, SolutionWithOtherDimensionsThanTheGrid) {
    write_generated("warped_box", {2, 2, 2}, "box.xyz");
    write_generated("o_grid_cylinder", {4, 2, 2}, "ogrid.xyz", "ogrid.q");
    expect_refused("info box.xyz ogrid.q --field density",
                   "ogrid.q: block 0 of the Q file is 4x2x2 but the grid's block 0 is 2x2x2 "
                   "(expected the grid file's dimensions)");
}

TEST_F(MalformedInput, TruncatedSolution) {
    write_generated("o_grid_cylinder", {4, 2, 2}, "ogrid.xyz", "ogrid.q");
    expect_refused("info ogrid.xyz " + truncated("ogrid.q", 100) + " --field density", "ogrid.q.cut: byte 44: no PLOT3D Q layout fits this 100-byte file (the likeliest layout, little-"
                   "endian, record markers, single block, float32, fails: the header's 4x2x2 block 0 of 1 needs 328"
                   " bytes here, more than the file holds (expected 372 bytes in all)) (expected a PLOT3D Q file, o"
                   "r the layout options (byte order, record markers, precision, iblank, multi-block) that fit it)");
}

TEST_F(MalformedInput, TrailingGarbageThatIsNotZeroPadding) {
    write_generated("warped_box", {2, 2, 2}, "box.xyz");
    folder.write("garbage.xyz", folder.read("box.xyz") + "GARBAGE");
    expect_refused("info garbage.xyz", "garbage.xyz: byte 124: no PLOT3D grid layout fits this 131-byte file (the likeliest layout, lit"
                   "tle-endian, record markers, single block, float32, no iblank, fails: 7 bytes after the data, en"
                   "ding at byte 124, are not zero padding (expected the file to end with its last block, or zero b"
                   "ytes)) (expected a PLOT3D grid file, or the layout options (byte order, record markers, precisi"
                   "on, iblank, multi-block) that fit it)");
}

TEST_F(MalformedInput, TrailingZeroPaddingIsAccepted) {
    write_generated("warped_box", {2, 2, 2}, "box.xyz");
    folder.write("padded.xyz", folder.read("box.xyz") + zeros(8));
    const test::CommandResult r = folder.hexray("info --json padded.xyz");
    EXPECT_EQ(r.status, 0) << r.err;
}

TEST_F(MalformedInput, AsciiGridWithAMissingNumber) {
    folder.write("short.xyz", "2 2 2\n0 1 0 1 0 1 0 1\n0 0 1 1 0 0 1 1\n0 0 0 0 1 1 1\n");
    expect_refused("info short.xyz",
                   "short.xyz:4: no PLOT3D grid layout fits this file (the likeliest layout, ASCII, single block, n"
                   "o iblank, fails: the file ends after 26 numbers (expected 27 numbers, as the header says)) (exp"
                   "ected a PLOT3D grid file, or the layout options (byte order, record markers, precision, iblank,"
                   " multi-block) that fit it)");
}

TEST_F(MalformedInput, AsciiGridWithAWord) {
    folder.write("word.xyz", "2 2 2\n0 1 0 1 0 1 0 1\n0 0 1 1 0 0 1 1\n0 0 0 0 1 1 1 x\n");
    expect_refused("info word.xyz", "word.xyz:4: number 'x' is not a number (expected a decimal number)");
}

TEST_F(MalformedInput, GridOfNonFiniteCoordinatesOnly) {
    folder.write("nan.xyz", "2 2 2\n0 1 0 1 0 1 0 nan\n0 0 1 1 0 0 1 1\n0 0 0 0 1 1 1 1\n");
    expect_refused("info nan.xyz",
                   "nan.xyz: no usable cell: each of its 1 cells touches a blanked node or a non-finite coordinate "
                   "(expected at least one cell whose 8 corners are valid)");
}

// --- The command line ---

TEST_F(MalformedInput, BadLayoutOverride) {
    write_generated("warped_box", {2, 2, 2}, "box.xyz");
    expect_refused("info box.xyz --byte-order middle",
                   "--byte-order: 'middle' is not a byte order (expected little or big)");
}

TEST_F(MalformedInput, UnknownOption) {
    folder.write("scene.toml", scene_with(kGoodMesh));
    expect_refused("render scene.toml --bogus",
                   "The following argument was not expected: --bogus (see hexray render --help)");
}

TEST_F(MalformedInput, MissingArgument) {
    expect_refused("info", "grid is required (see hexray info --help)");
    expect_refused("", "A subcommand is required (see hexray --help)");
}

TEST_F(MalformedInput, OptionValueOutOfRange) {
    folder.write("scene.toml", scene_with(kGoodMesh));
    expect_refused("render scene.toml -o out.png --width 0",
                   "--width: Value 0 not in range 1 to 32768 (see hexray render --help)");
}

TEST_F(MalformedInput, BadMemorySize) {
    write_generated("warped_box", {2, 2, 2}, "box.xyz");
    for (const char* size : {"lots", "0", "-5M", "12Q", "0.5"})
        expect_refused("info box.xyz --max-memory " + std::string(size),
                       "--max-memory: '" + std::string(size) +
                           "' is not a memory size (expected a positive number of bytes, or with K, M, G or T: "
                           "512M, 2G)");
}

// The message check_memory_budget gives, from the same estimate.
std::string memory_message(const std::string& where, std::uint64_t estimate, std::uint64_t limit) {
    return where + ": the work needs an estimated " + std::to_string(estimate) + " bytes (" + memory_text(estimate) +
           ") of memory, more than the limit of " + std::to_string(limit) + " bytes (" + memory_text(limit) +
           ") (expected a smaller input, or a larger --max-memory)";
}

TEST_F(MalformedInput, InfoOverTheMemoryLimit) {
    write_generated("o_grid_cylinder", {9, 5, 3}, "ogrid.xyz", "ogrid.q");
    const auto estimate = estimate_info_memory(folder.work() / "ogrid.xyz", folder.work() / "ogrid.q", 1).bytes;
    ASSERT_GT(estimate, 4096u);
    expect_refused("info ogrid.xyz ogrid.q --field density --max-memory 4K", memory_message("ogrid.xyz", estimate, 4096));
}

TEST_F(MalformedInput, RenderOverTheMemoryLimitCountsGeneratedGrids) {
    folder.write("scene.toml", scene_with("type = \"curvilinear_volume\"\nsource = \"generate:warped_box\"\n"
                                          "dims = [40, 40, 40]\n"));
    const auto estimate = estimate_render_memory(parse_scene(folder.work() / "scene.toml"), 8, 8).bytes;
    ASSERT_GT(estimate, 40u * 40 * 40 * CurvilinearVolume::table_bytes_per_cell()) << "the per-cell tables count";
    expect_refused("render scene.toml -o out.png --max-memory 1M", memory_message("scene.toml", estimate, 1 << 20));
}

TEST_F(MalformedInput, RenderOverTheMemoryLimitCountsTheImage) {
    folder.write("scene.toml", scene_with(kGoodMesh));
    const std::uint64_t estimate =
        estimate_render_memory(parse_scene(folder.work() / "scene.toml"), 4000, 4000).bytes;
    ASSERT_GE(estimate, 4000u * 4000 * 16);
    expect_refused("render scene.toml -o out.png --width 4000 --height 4000 --max-memory 200M",
                   memory_message("scene.toml", estimate, 200 << 20));
}

// --- Scene files, through `hexray render` ---

TEST_F(MalformedInput, MissingScene) {
    expect_refused("render nowhere.toml -o out.png", "nowhere.toml: cannot open: no such file (expected a TOML scene file)");
}

TEST_F(MalformedInput, EmptySceneRendersTheBackground) {
    folder.write("empty.toml", "");
    const test::CommandResult r = folder.hexray("render empty.toml -o out.png --width 4 --height 4 -q");
    EXPECT_EQ(r.status, 0) << r.err;
}

TEST_F(MalformedInput, SceneSyntaxError) {
    folder.write("scene.toml", "[image]\nwidth = = 8\n");
    expect_refused("render scene.toml -o out.png", "scene.toml:2:9: TOML syntax error: Error while parsing value: could not determine value type");
}

TEST_F(MalformedInput, SceneOfRandomBytes) {
    std::mt19937 random(7);
    std::string bytes;
    for (int i = 0; i < 64; ++i) bytes += static_cast<char>(random() & 0xff);
    folder.write("noise.toml", bytes);
    expect_refused("render noise.toml -o out.png", "noise.toml:1:1: TOML syntax error: Encountered invalid utf-8 sequence");
}

TEST_F(MalformedInput, SceneTypoNamesTheKey) {
    folder.write("scene.toml", "[camera]\neye = [0.0, 0.0, 5.0]\nfvo = 30.0\n");
    expect_refused("render scene.toml -o out.png",
                   "scene.toml:3:1: unknown key 'fvo' in [camera] (expected one of: projection, eye, look_at, up, "
                   "fov, view_height, view, azimuth, elevation, zoom)");
}

TEST_F(MalformedInput, SceneTypoInAnObject) {
    folder.write("scene.toml", scene_with("type = \"mesh\"\nshape = \"box\"\ncolour = [1.0, 0.0, 0.0]\n"));
    expect_refused("render scene.toml -o out.png", "scene.toml:11:1: unknown key 'colour' in [[object]] #1 (expected one of: type, shape, size, col"
                   "or, transform)");
}

TEST_F(MalformedInput, SceneValueOfTheWrongType) {
    folder.write("scene.toml", "[image]\nwidth = \"wide\"\n");
    expect_refused("render scene.toml -o out.png",
                   "scene.toml:2:9: key 'width' in [image]: is a string (expected an integer)");
    folder.write("scene.toml", "[camera]\neye = [0.0, \"up\", 5.0]\n");
    expect_refused("render scene.toml -o out.png",
                   "scene.toml:2:13: key 'eye' in [camera]: is a string (expected a number)");
}

TEST_F(MalformedInput, SceneNamesAMissingFile) {
    folder.write("scene.toml", scene_with("type = \"mesh\"\nfile = \"nope.obj\"\n"));
    expect_refused("render scene.toml -o out.png",
                   "scene.toml:10:1: key 'file' in [[object]] #1: no such file './nope.obj' (expected an existing file)");
    folder.write("scene.toml", scene_with("type = \"curvilinear_volume\"\ngrid = \"nope.xyz\"\n"));
    expect_refused("render scene.toml -o out.png",
                   "scene.toml:10:1: key 'grid' in [[object]] #1: no such file './nope.xyz' (expected an existing file)");
}

TEST_F(MalformedInput, NonFiniteSceneNumbers) {
    folder.write("scene.toml", "[camera]\nfov = nan\n");
    expect_refused("render scene.toml -o out.png",
                   "scene.toml:2:7: key 'fov' in [camera]: is not finite (expected a finite number)");
    folder.write("scene.toml", "[camera]\neye = [inf, 0.0, 5.0]\n");
    expect_refused("render scene.toml -o out.png",
                   "scene.toml:2:8: key 'eye' in [camera]: is not finite (expected a finite number)");
    folder.write("scene.toml", scene_with("type = \"rectilinear_volume\"\nsource = \"generate:linear\"\n"
                                          "dims = [4, 4, 4]\ntransfer = { points = [[0.0, 1, 1, 1, 0.5], "
                                          "[-inf, 1, 1, 1, 1]] }\n"));
    expect_refused("render scene.toml -o out.png", "scene.toml:12:46: key 'points' in [[object]] #1.transfer: is not finite (expected a finite numb"
                   "er)");
}

TEST_F(MalformedInput, BadOverride) {
    // Reported at the option that gave the value, not at the line of the key it replaced.
    folder.write("scene.toml", "[image]\nwidth = 8\nheight = 8\n[camera]\nfov = 30.0\n");
    expect_refused("render scene.toml -o out.png --set camera.fov=nan",
                   "--set camera.fov: key 'fov' in [camera]: is not finite (expected a finite number)");
}

// --- Volume files named by a scene ---

std::string volume_scene(const std::string& file) {
    return scene_with("type = \"rectilinear_volume\"\nfile = \"" + file + "\"\n");
}

const char* const kVtkHead = "# vtk DataFile Version 3.0\nx\nASCII\nDATASET STRUCTURED_POINTS\n";

TEST_F(MalformedInput, VolumeWithNegativeDimensions) {
    folder.write("v.vtk", std::string(kVtkHead) +
                              "DIMENSIONS -2 2 2\nORIGIN 0 0 0\nSPACING 1 1 1\nPOINT_DATA 8\n"
                              "SCALARS v float 1\nLOOKUP_TABLE default\n0 1 2 3 4 5 6 7\n");
    folder.write("scene.toml", volume_scene("v.vtk"));
    expect_refused("render scene.toml -o out.png",
                   "./v.vtk:5: DIMENSIONS -2 is not a node count (expected a whole number >= 1)");
}

TEST_F(MalformedInput, VolumeWithHugeDimensions) {
    folder.write("v.vtk", std::string(kVtkHead) +
                              "DIMENSIONS 100000 100000 100000\nORIGIN 0 0 0\nSPACING 1 1 1\n"
                              "POINT_DATA 1000000000000000\nSCALARS v float 1\nLOOKUP_TABLE default\n0 1 2\n");
    folder.write("scene.toml", volume_scene("v.vtk"));
    expect_refused("render scene.toml -o out.png",
                   "./v.vtk:10: SCALARS (1000000000000000 ASCII values) needs 1000000000000000 bytes but only 4 "
                   "remain (expected a file as long as its header promises)");
}

TEST_F(MalformedInput, VolumeWithAMissingNumber) {
    folder.write("v.vtk", std::string(kVtkHead) +
                              "DIMENSIONS 2 2 2\nORIGIN 0 0 0\nSPACING 1 1 1\nPOINT_DATA 8\n"
                              "SCALARS v float 1\nLOOKUP_TABLE default\n0 1 2 3 4 5 6\n");
    folder.write("scene.toml", volume_scene("v.vtk"));
    expect_refused("render scene.toml -o out.png",
                   "./v.vtk:12: the file ends after 7 of 8 SCALARS values (expected more numbers)");
}

TEST_F(MalformedInput, TruncatedRawVolume) {
    folder.write("v.nrrd", "NRRD0004\ntype: float\ndimension: 3\nsizes: 2 2 2\nendian: little\nencoding: raw\n\n" +
                               zeros(31));
    folder.write("scene.toml", volume_scene("v.nrrd"));
    expect_refused("render scene.toml -o out.png",
                   "./v.nrrd: byte 77: the data (8 f32) needs 32 bytes but only 31 remain (expected a file as long "
                   "as its header promises)");
}

TEST_F(MalformedInput, CorruptCompressedVolume) {
    folder.write("v.nrrd", "NRRD0004\ntype: float\ndimension: 3\nsizes: 2 2 2\nendian: little\nencoding: gzip\n\n" +
                               std::string(32, 'z'));
    folder.write("scene.toml", volume_scene("v.nrrd"));
    expect_refused("render scene.toml -o out.png",
                   "./v.nrrd: byte 78: the compressed data is corrupt or does not hold 32 bytes (expected a zlib "
                   "or gzip stream of one value per node)");
}

TEST_F(MalformedInput, VolumeOfRandomBytes) {
    std::mt19937 random(11);
    std::string bytes;
    for (int i = 0; i < 128; ++i) bytes += static_cast<char>(random() & 0xff);
    folder.write("v.nrrd", bytes);
    folder.write("scene.toml", volume_scene("v.nrrd"));
    expect_refused("render scene.toml -o out.png", "./v.nrrd:1: not a NRRD file (expected 'NRRD0001' to 'NRRD0005' first)");
}

// ρ = 1, at rest, e = 2.5 at each of 8 nodes: an ASCII Q file's values.
std::string ascii_q_values() {
    return "1 1 1 1 1 1 1 1\n0 0 0 0 0 0 0 0\n0 0 0 0 0 0 0 0\n0 0 0 0 0 0 0 0\n2.5 2.5 2.5 2.5 2.5 2.5 2.5 2.5\n";
}

TEST_F(MalformedInput, CurvilinearGridWithNoUsableCell) {
    folder.write("nan.xyz", "2 2 2\n0 1 0 1 0 1 0 nan\n0 0 1 1 0 0 1 1\n0 0 0 0 1 1 1 1\n");
    folder.write("nan.q", "2 2 2\n0.3 0 100000 0\n" + ascii_q_values());
    folder.write("scene.toml", scene_with("type = \"curvilinear_volume\"\ngrid = \"nan.xyz\"\nsolution = \"nan.q\"\n"
                                          "field = \"density\"\n"));
    expect_refused("render scene.toml -o out.png", "scene.toml:10:1: key 'grid' in [[object]] #1: has no cell to draw: every cell touches a blanked"
                   " node, a non-finite coordinate or a non-finite value of 'density' (expected at least one cell w"
                   "hose 8 corners are valid)");
}

// --- Outputs that cannot be written ---

TEST_F(MalformedInput, OutputIntoAMissingFolder) {
    folder.write("scene.toml", scene_with(kGoodMesh));
    expect_refused("render scene.toml -o nowhere/out.png",
                   "nowhere/out.png: cannot write: 'nowhere' does not exist (expected an existing folder)");
}

TEST_F(MalformedInput, OutputUnderARegularFile) {
    // Tests run as root, whom no permission bit stops: a path through a file does.
    folder.write("scene.toml", scene_with(kGoodMesh));
    folder.write("file.txt", "not a folder\n");
    expect_refused("render scene.toml -o file.txt/out.png",
                   "file.txt/out.png: cannot write: 'file.txt' is not a folder (expected an existing folder)");
}

// The reason the system gives for a file that cannot be made in `folder`.
std::string creation_refused(const std::string& folder) {
    const std::string probe = folder + "/hexray_probe";
    const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0666);
    if (fd >= 0) {
        ::close(fd);
        ::unlink(probe.c_str());
        return "";
    }
    return std::strerror(errno);
}

TEST_F(MalformedInput, OutputIntoAFolderThatTakesNoFile) {
    const std::string reason = creation_refused("/proc");
    if (reason.empty()) GTEST_SKIP() << "/proc takes new files here";
    folder.write("scene.toml", scene_with(kGoodMesh));
    expect_refused("render scene.toml -o /proc/out.png",
                   "/proc/out.png: cannot create a file in '/proc': " + reason +
                       " (expected a folder that can be written to)");
    write_generated("warped_box", {2, 2, 2}, "box.xyz");
    expect_refused("generate warped_box -o /proc/box.xyz",
                   "/proc/box.xyz: cannot create a file in '/proc': " + reason +
                       " (expected a folder that can be written to)");
}

TEST_F(MalformedInput, UnsupportedImageFormat) {
    folder.write("scene.toml", scene_with(kGoodMesh));
    expect_refused("render scene.toml -o out.bmp",
                   "out.bmp: unsupported image format '.bmp' (expected .png, .tif, .tiff or .exr)");
}

TEST_F(MalformedInput, FailedRenderKeepsThePreviousImage) {
    folder.write("scene.toml", "[camera]\nfvo = 1.0\n");
    folder.write("out.png", "previous");
    expect_refused("render scene.toml -o out.png",
                   "scene.toml:2:1: unknown key 'fvo' in [camera] (expected one of: projection, eye, look_at, up, "
                   "fov, view_height, view, azimuth, elevation, zoom)");
    EXPECT_EQ(folder.read("out.png"), "previous");
}

// --- hexray generate ---

TEST_F(MalformedInput, GenerateUnknownName) {
    expect_refused("generate nothing -o out.xyz", "generate: unknown curvilinear generator \"nothing\" (expected one of spherical_shells, cylindrica"
                   "l_shells, truncated_cones, o_grid_cylinder, warped_box)");
}

TEST_F(MalformedInput, GenerateBadDims) {
    expect_refused("generate warped_box -o out.xyz --dims 0,2,2",
                   "--dims '0,2,2': expected three positive integers NI,NJ,NK");
    expect_refused("generate warped_box -o out.xyz --dims 2,2", "--dims '2,2': expected three positive integers NI,NJ,NK");
    expect_refused("generate spherical_shells -o out.xyz --dims 2,4,2", "generate: curvilinear generator \"spherical_shells\": dims 2 x 4 x 2 (expected at least 3 x 4 x 2"
                   "; i polar angle, j azimuth, k radius)");
}

TEST_F(MalformedInput, GenerateIntoAMissingFolder) {
    expect_refused("generate warped_box -o nowhere/box.xyz",
                   "nowhere/box.xyz: cannot write: 'nowhere' does not exist (expected an existing folder)");
}

TEST_F(MalformedInput, GenerateWithAnUnwritableSolutionLeavesNoGrid) {
    expect_refused("generate o_grid_cylinder -o ogrid.xyz --solution nowhere/ogrid.q",
                   "nowhere/ogrid.q: cannot write: 'nowhere' does not exist (expected an existing folder)");
}

TEST_F(MalformedInput, GenerateSolutionForAGeneratorWithoutOne) {
    expect_refused("generate warped_box -o box.xyz --solution box.q",
                   "generate: --solution: \"warped_box\" carries no flow solution (generators with one: "
                   "o_grid_cylinder)");
}

}  // namespace
}  // namespace hexray

namespace hexray {
namespace {

// --- Issue 12: say what is wrong, and where ---

TEST_F(MalformedInput, GridAndSolutionSwappedSaysSo) {
    write_generated("o_grid_cylinder", {9, 5, 3}, "ogrid.xyz", "ogrid.q");
    const test::CommandResult r = folder.hexray("info ogrid.q ogrid.xyz");
    EXPECT_EQ(r.status, kInputError);
    EXPECT_THAT(r.err, ::testing::StartsWith("hexray: ogrid.q: byte 20: no PLOT3D grid layout fits this"));
    EXPECT_THAT(r.err, ::testing::HasSubstr("it is laid out as a PLOT3D Q file: are the grid and the Q file swapped?"));
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line";
    folder.write("fin.p3d", "{\n  \"filenames\": [{\"xyz\": \"fin.xyz\", \"q\": \"fin.q\"}]\n}\n");
    EXPECT_THAT(folder.hexray("info fin.p3d").err, ::testing::HasSubstr("a .p3d file is JSON naming the grid and Q files"));
}

TEST_F(MalformedInput, InfoPrintsTheQHeaderAndFringeNodes) {
    write_generated("o_grid_cylinder", {9, 5, 3}, "ogrid.xyz", "ogrid.q");
    const test::CommandResult r = folder.hexray("info ogrid.xyz ogrid.q --field mach");
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_THAT(r.out, ::testing::HasSubstr("block 0 of 1\n"));
    EXPECT_THAT(r.out, ::testing::HasSubstr("solution          free-stream Mach 0.3, alpha 5 deg, Reynolds 100000, time 0\n"));
    EXPECT_THAT(r.out, ::testing::HasSubstr("fringe nodes      0"));
    const test::CommandResult json = folder.hexray("info --json ogrid.xyz ogrid.q");
    EXPECT_THAT(json.out, ::testing::HasSubstr("\"fringe_nodes\":0"));
    EXPECT_THAT(json.out, ::testing::HasSubstr("\"solution\":{\"mach\":0.3,\"alpha\":5.0,\"reynolds\":100000.0,\"time\":0.0}"));
}

// A Q file whose energy is zero: the internal energy is negative everywhere.
TEST_F(MalformedInput, AFieldUndefinedEverywhereIsAnErrorNamingWhy) {
    GeneratedCurvilinear made = make_curvilinear({"o_grid_cylinder", GridDims{9, 5, 3}});
    std::fill(made.solution->energy.begin(), made.solution->energy.end(), 0.0f);
    write_plot3d_grid(folder.work() / "g.xyz", std::span(&made.grid, 1), {});
    write_plot3d_solution(folder.work() / "g.q", std::span(&*made.solution, 1), {});
    folder.write("mach.toml", scene_with("type = \"curvilinear_volume\"\ngrid = \"g.xyz\"\nsolution = \"g.q\"\n"
                                         "field = \"mach\"\n"));
    expect_refused("render mach.toml -o out.png",
                   "mach.toml:12:1: key 'field' in [[object]] #1: field 'mach' is undefined at every node: the "
                   "internal energy e/ρ − ½|V|² is ≤ 0 at 135 of 135 nodes (expected a field the solution "
                   "defines, or a solution with positive internal energy)");
    // The pressure is defined but negative: drawn, with a warning.
    folder.write("p.toml", scene_with("type = \"curvilinear_volume\"\ngrid = \"g.xyz\"\nsolution = \"g.q\"\n"
                                      "field = \"pressure\"\n"));
    const test::CommandResult r = folder.hexray("render p.toml -o p.png");
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_THAT(r.err, ::testing::HasSubstr("hexray: warning: p.toml:12:1: 'pressure' is ≤ 0 at"));
    EXPECT_THAT(r.err, ::testing::HasSubstr("not physical"));
    EXPECT_EQ(folder.hexray("render p.toml -o p.png -q").err, "");
}

}  // namespace
}  // namespace hexray
