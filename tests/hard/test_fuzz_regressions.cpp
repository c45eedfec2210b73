// Inputs the fuzzers in tests/fuzz/ found that crashed, hung or exhausted
// memory in a reader, each kept as the smallest file that did it. Every one
// must now be an InputError naming the file and what was wrong.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "core/error.h"
#include "io/mesh_file.h"
#include "io/plot3d_file.h"
#include "io/scene_file.h"
#include "io/structured_grid_file.h"
#include "io/volume_file.h"
#include "support/test_files.h"

namespace hexray {
namespace {

struct FuzzCase {
    const char* name;      // what broke, for the test's name
    const char* file;      // the name the harness gave the input
    std::string bytes;     // the input, as the fuzzer left it (minimised)
    std::function<void(const std::filesystem::path&)> read;
    const char* message;   // a fragment of the InputError now raised
};

void read_volume_file(const std::filesystem::path& p) { read_volume(p); }

const std::vector<FuzzCase>& fuzz_cases() {
    static const std::vector<FuzzCase> cases = {
        // fuzz_nrrd_metaimage: an empty space direction "()" was indexed
        // before its length was checked (UBSan: reference to null in
        // space_geometry).
        {"nrrd_empty_space_direction", "input.nhdr",
         "NRRD0005\ntype: uchar\ndimension: 3\nsizes: 2 2 2\nspace origin: (0,0,0)\n"
         "space directions: () (0,1,0) (0,0,1)\nencoding: raw\n\n" + std::string(8, '\x01'),
         read_volume_file, "space direction 1 has 0 components (expected (x,y,z) vectors)"},
        {"nrrd_short_space_direction", "input.nhdr",
         "NRRD0005\ntype: uchar\ndimension: 3\nsizes: 2 2 2\n"
         "space directions: (1,0,0) (0) (0,0,1)\nencoding: raw\n\n" + std::string(8, '\x01'),
         read_volume_file, "space direction 2 has 1 components"},
        // fuzz_nrrd_metaimage: DimSize 8 333333333334 2 allocated 2.6 TB of
        // plane positions before the data was found missing (ASan:
        // allocation-size-too-big in uniform_planes); NRRD's sizes likewise.
        {"metaimage_huge_dimsize", "input.mhd",
         "ObjectType = Image\nNDims = 3\nDimSize = 8 333333333334 2\nElementType = MET_SHORT\n"
         "HeaderSize = -1\nElementDataFile = LOCAL\n\x01\x02",
         read_volume_file, "needs 10666666666688 bytes"},
        {"nrrd_huge_sizes", "input.nrrd",
         "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 444444444444 2\nencoding: raw\n\n\x01\x02",
         read_volume_file, "needs 1777777777776 bytes"},
        {"nrrd_huge_sizes_text", "input.nrrd",
         "NRRD0004\ntype: float\ndimension: 3\nsizes: 2 444444444444 2\nencoding: text\n\n1 2 3",
         read_volume_file, "1777777777776 text values"},
        {"nrrd_huge_sizes_gzip", "input.nrrd",
         "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 444444444444 2\nencoding: gzip\n\n\x1f\x8b",
         read_volume_file, "compressed bytes cannot hold"},
        // fuzz_mesh: a PLY header without end_header ('end_heider') made
        // assimp's PLY parser loop for ever at the end of the file.
        {"ply_header_without_end", "input.ply",
         "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
         "end_heider\n0 0 0\n1 0 0\n0 1 0\n",
         [](const std::filesystem::path& p) { read_mesh(p); }, ":7: 'end_heider' is not a PLY header keyword"},
        {"ply_header_cut_short", "input.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n",
         [](const std::filesystem::path& p) { read_mesh(p); }, "the PLY header has no end_header line"},
        // fuzz_mesh: a binary PLY whose header held 'prty float y' made
        // assimp's triangulation fail an assertion (abort).
        {"ply_unknown_header_line", "input.ply",
         "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nprty float y\n"
         "property float z\nelement face 1\nproperty list uchar uint vertex_indices\nend_header\n" +
             std::string(14, '\0') + "\x80\x3f" + std::string(14, '\0') + "\x80\x3f" + std::string(4, '\0') +
             "\x03" + std::string("\0\0\0\0\x01\0\0\0\x02\0\0\0", 12),
         [](const std::filesystem::path& p) { read_mesh(p); }, ":5: 'prty' is not a PLY header keyword"},
        // fuzz_mesh: 'property fl<bytes>operty float z', a property of no
        // PLY type, made the same assertion fail.
        {"ply_property_of_no_type", "input.ply",
         "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
         "property fl\x91\x9e\x8b\xdf\x86\xf5\x8f\x8eoperty float z\nelement face 1\n"
         "property list uchar uint vertex_indices\nend_header\n" + std::string(24, '\0') + "\x03" +
             std::string("\0\0\0\0\x01\0\0\0\x02\0\0\0", 12),
         [](const std::filesystem::path& p) { read_mesh(p); }, ":5: 'property fl"},
        {"ply_element_without_count", "input.ply",
         "ply\nformat ascii 1.0\nelement vertex\nproperty float x\nend_header\n",
         [](const std::filesystem::path& p) { read_mesh(p); }, ":3: 'element vertex' is not a PLY declaration"},
    };
    return cases;
}

class FuzzRegression : public ::testing::TestWithParam<std::size_t> {};

TEST_P(FuzzRegression, IsAnInputErrorNamingTheFile) {
    const FuzzCase& c = fuzz_cases()[GetParam()];
    const auto dir = hexray::test::fresh_test_dir();
    const auto path = dir / c.file;
    {
        std::ofstream out(path, std::ios::binary);
        out << c.bytes;
    }
    try {
        c.read(path);
        FAIL() << c.name << ": read without an error";
    } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find(path.string()), std::string::npos) << what;
        EXPECT_NE(what.find(c.message), std::string::npos) << what;
    }
    std::filesystem::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Inputs, FuzzRegression, ::testing::Range<std::size_t>(0, fuzz_cases().size()),
                         [](const auto& info) { return std::string(fuzz_cases()[info.param].name); });

}  // namespace
}  // namespace hexray

namespace hexray {
namespace {

// fuzz_mesh: a binary PLY body whose face list is garbage made assimp's
// triangulation fail an assertion and abort (assimp 5.2). read_mesh no longer
// asks assimp to triangulate: it splits polygons itself and skips faces whose
// indices name no vertex, so the file reads, or is refused, without a crash.
TEST(FuzzRegressionMesh, GarbageBinaryPlyFacesNeverAbort) {
    const auto dir = hexray::test::fresh_test_dir();
    const auto path = dir / "input.ply";
    const std::string body("\x00\x00\x00\x00\x74\x20\x79\x0a\x70\x65\x72\x74\x79\x20\x66\x6c\x6f\x61\x74\x00\x00\x00\x00\x00\x00\x00\x00\x00\x80\x3f\x00\x00\x00\x00\x03\x00\x00\x00\x00\x01\x00\x00\x00\x02\x00\x00\x00", 47);
    {
        std::ofstream out(path, std::ios::binary);
        out << "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar uint vertex_indices\nend_header\n" << body;
    }
    try {
        const MeshData mesh = read_mesh(path);
        for (const auto& t : mesh.triangles)
            for (auto v : t) EXPECT_LT(v, mesh.positions.size());
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
    }
    std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace hexray
