// read_mesh (src/io/mesh_file.h): OBJ and PLY through assimp, polygons split
// into triangles, normals kept when every part of the file has them, and
// InputErrors that name the file.

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/error.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "io/mesh_file.h"

#include "support/input_errors.h"
#include "support/test_files.h"

namespace hexray {
namespace {

using test::fresh_test_dir;
using test::write_file;

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::StartsWith;



using Corners = std::array<glm::dvec3, 3>;

// The triangles as corner positions, each rotated so its smallest corner
// (lexicographically) comes first: the winding is kept, the start is not.
std::vector<Corners> triangles_of(const MeshData& mesh) {
    auto less = [](const glm::dvec3& a, const glm::dvec3& b) {
        return std::tie(a.x, a.y, a.z) < std::tie(b.x, b.y, b.z);
    };
    std::vector<Corners> result;
    for (const auto& t : mesh.triangles) {
        Corners c{mesh.positions.at(t[0]), mesh.positions.at(t[1]), mesh.positions.at(t[2])};
        const auto first = std::min_element(c.begin(), c.end(), less) - c.begin();
        std::rotate(c.begin(), c.begin() + first, c.end());
        result.push_back(c);
    }
    std::sort(result.begin(), result.end(), [&](const Corners& a, const Corners& b) {
        return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end(), less);
    });
    return result;
}

glm::dvec3 face_normal(const Corners& c) { return glm::cross(c[1] - c[0], c[2] - c[0]); }
double area(const Corners& c) { return 0.5 * glm::length(face_normal(c)); }

void expect_valid_indices(const MeshData& mesh) {
    for (const auto& t : mesh.triangles)
        for (std::uint32_t v : t) EXPECT_LT(v, mesh.positions.size());
    EXPECT_TRUE(mesh.normals.empty() || mesh.normals.size() == mesh.positions.size());
}

std::string mesh_error(const fs::path& path) {
    return test::input_error_of([&] { read_mesh(path); }, "read_mesh(" + path.string() + ")");
}

TEST(MeshFile, ObjTriangleWithoutNormalsHasExactPositionsAndNoNormals) {
    const fs::path dir = fresh_test_dir();
    const fs::path file = write_file(dir / "tri.obj",
                                     "# one triangle\n"
                                     "v 0.5 0.25 -1.0\n"
                                     "v 2.0 0.25 -1.0\n"
                                     "v 0.5 3.0 -1.0\n"
                                     "f 1 2 3\n");
    const MeshData mesh = read_mesh(file);
    ASSERT_EQ(mesh.positions.size(), 3u);
    ASSERT_EQ(mesh.triangles.size(), 1u);
    EXPECT_TRUE(mesh.normals.empty()) << "no vn lines: the normals are for TriangleMesh to derive";
    expect_valid_indices(mesh);
    const auto tris = triangles_of(mesh);
    EXPECT_EQ(tris[0][0], glm::dvec3(0.5, 0.25, -1.0));
    EXPECT_EQ(tris[0][1], glm::dvec3(2.0, 0.25, -1.0));
    EXPECT_EQ(tris[0][2], glm::dvec3(0.5, 3.0, -1.0));
}

TEST(MeshFile, ObjQuadIsSplitIntoTwoTrianglesCoveringItWithTheSameWinding) {
    const fs::path dir = fresh_test_dir();
    const fs::path file = write_file(dir / "quad.obj",
                                     "v 0 0 0\n"
                                     "v 2 0 0\n"
                                     "v 2 1 0\n"
                                     "v 0 1 0\n"
                                     "f 1 2 3 4\n");
    const MeshData mesh = read_mesh(file);
    ASSERT_EQ(mesh.triangles.size(), 2u);
    EXPECT_EQ(mesh.positions.size(), 4u) << "the corners are shared, not duplicated";
    expect_valid_indices(mesh);
    double total = 0.0;
    for (const Corners& c : triangles_of(mesh)) {
        total += area(c);
        const glm::dvec3 n = face_normal(c);
        EXPECT_GT(n.z, 0.0) << "counter-clockwise seen from +z, as written";
        EXPECT_EQ(n.x, 0.0);
        EXPECT_EQ(n.y, 0.0);
    }
    EXPECT_DOUBLE_EQ(total, 2.0);
    // All four corners are used.
    std::vector<bool> used(mesh.positions.size(), false);
    for (const auto& t : mesh.triangles)
        for (auto v : t) used[v] = true;
    EXPECT_EQ(std::count(used.begin(), used.end(), true), 4);
}

TEST(MeshFile, ObjPentagonBecomesThreeTriangles) {
    const fs::path dir = fresh_test_dir();
    const fs::path file = write_file(dir / "pentagon.obj",
                                     "v 0 0 0\nv 2 0 0\nv 3 1 0\nv 1 2 0\nv -1 1 0\n"
                                     "f 1 2 3 4 5\n");
    const MeshData mesh = read_mesh(file);
    ASSERT_EQ(mesh.triangles.size(), 3u);
    double total = 0.0;
    for (const Corners& c : triangles_of(mesh)) total += area(c);
    // Shoelace formula for (0,0) (2,0) (3,1) (1,2) (-1,1).
    EXPECT_DOUBLE_EQ(total, 0.5 * (0 + 2 + 5 + 3 + 0));
}

TEST(MeshFile, ObjNormalsAreKeptPerVertex) {
    const fs::path dir = fresh_test_dir();
    // A triangle whose vertex normals deliberately differ from its face normal.
    const fs::path file = write_file(dir / "normals.obj",
                                     "v 0 0 0\nv 1 0 0\nv 0 1 0\n"
                                     "vn 1 0 0\nvn 0 1 0\nvn 0 0 1\n"
                                     "f 1//1 2//2 3//3\n");
    const MeshData mesh = read_mesh(file);
    ASSERT_EQ(mesh.triangles.size(), 1u);
    ASSERT_EQ(mesh.positions.size(), 3u);
    ASSERT_EQ(mesh.normals.size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) {
        const glm::dvec3 p = mesh.positions[i];
        const glm::dvec3 n = mesh.normals[i];
        if (p == glm::dvec3(0, 0, 0))
            EXPECT_EQ(n, glm::dvec3(1, 0, 0));
        else if (p == glm::dvec3(1, 0, 0))
            EXPECT_EQ(n, glm::dvec3(0, 1, 0));
        else if (p == glm::dvec3(0, 1, 0))
            EXPECT_EQ(n, glm::dvec3(0, 0, 1));
        else
            ADD_FAILURE() << "unexpected position " << p.x << " " << p.y << " " << p.z;
    }
}

TEST(MeshFile, ObjQuadWithNormalsAndTexturesKeepsNormals) {
    const fs::path dir = fresh_test_dir();
    const fs::path file = write_file(dir / "quad_vtn.obj",
                                     "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                                     "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
                                     "vn 0 0 1\n"
                                     "f 1/1/1 2/2/1 3/3/1 4/4/1\n");
    const MeshData mesh = read_mesh(file);
    ASSERT_EQ(mesh.triangles.size(), 2u);
    ASSERT_EQ(mesh.normals.size(), mesh.positions.size());
    for (const auto& n : mesh.normals) EXPECT_EQ(n, glm::dvec3(0, 0, 1));
}

TEST(MeshFile, ObjNegativeIndicesCountFromTheEnd) {
    const fs::path dir = fresh_test_dir();
    const fs::path file = write_file(dir / "relative.obj",
                                     "v 9 9 9\n"
                                     "v 0 0 0\nv 1 0 0\nv 0 1 0\n"
                                     "f -3 -2 -1\n");
    const MeshData mesh = read_mesh(file);
    ASSERT_EQ(mesh.triangles.size(), 1u);
    const auto tris = triangles_of(mesh);
    EXPECT_EQ(tris[0][0], glm::dvec3(0, 0, 0));
    EXPECT_EQ(tris[0][1], glm::dvec3(1, 0, 0));
    EXPECT_EQ(tris[0][2], glm::dvec3(0, 1, 0));
}

TEST(MeshFile, ObjWithSeveralObjectsKeepsEveryTriangleWithItsOwnCorners) {
    const fs::path dir = fresh_test_dir();
    const fs::path file = write_file(dir / "two.obj",
                                     "o first\n"
                                     "v 0 0 0\nv 1 0 0\nv 0 1 0\n"
                                     "f 1 2 3\n"
                                     "o second\n"
                                     "v 5 0 0\nv 6 0 0\nv 5 0 1\n"
                                     "f 4 5 6\n");
    const MeshData mesh = read_mesh(file);
    ASSERT_EQ(mesh.triangles.size(), 2u);
    expect_valid_indices(mesh);
    const auto tris = triangles_of(mesh);
    EXPECT_EQ(tris[0][0], glm::dvec3(0, 0, 0));
    EXPECT_EQ(tris[0][1], glm::dvec3(1, 0, 0));
    EXPECT_EQ(tris[0][2], glm::dvec3(0, 1, 0));
    EXPECT_EQ(tris[1][0], glm::dvec3(5, 0, 0));
    EXPECT_EQ(tris[1][1], glm::dvec3(6, 0, 0));
    EXPECT_EQ(tris[1][2], glm::dvec3(5, 0, 1));
}

TEST(MeshFile, NormalsAreDroppedWhenOnlyPartOfTheFileHasThem) {
    const fs::path dir = fresh_test_dir();
    const fs::path file = write_file(dir / "mixed.obj",
                                     "o with\n"
                                     "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\n"
                                     "f 1//1 2//1 3//1\n"
                                     "o without\n"
                                     "v 5 0 0\nv 6 0 0\nv 5 1 0\n"
                                     "f 4 5 6\n");
    const MeshData mesh = read_mesh(file);
    ASSERT_EQ(mesh.triangles.size(), 2u);
    EXPECT_TRUE(mesh.normals.empty()) << "all derived, or none";
}

TEST(MeshFile, AsciiPlyWithTriangleAndQuad) {
    const fs::path dir = fresh_test_dir();
    const fs::path file = write_file(dir / "ascii.ply",
                                     "ply\n"
                                     "format ascii 1.0\n"
                                     "comment a triangle and a quad\n"
                                     "element vertex 7\n"
                                     "property float x\n"
                                     "property float y\n"
                                     "property float z\n"
                                     "element face 2\n"
                                     "property list uchar int vertex_indices\n"
                                     "end_header\n"
                                     "0 0 0\n"
                                     "1 0 0\n"
                                     "0 1 0\n"
                                     "0 0 2\n"
                                     "1.5 0 2\n"
                                     "1.5 0.25 2\n"
                                     "0 1 2\n"
                                     "3 0 1 2\n"
                                     "4 3 4 5 6\n");
    const MeshData mesh = read_mesh(file);
    EXPECT_EQ(mesh.triangles.size(), 3u);
    EXPECT_TRUE(mesh.normals.empty());
    expect_valid_indices(mesh);
    double total = 0.0;
    bool found_first = false;
    for (const Corners& c : triangles_of(mesh)) {
        total += area(c);
        if (c[0] == glm::dvec3(0, 0, 0) && c[1] == glm::dvec3(1, 0, 0) && c[2] == glm::dvec3(0, 1, 0))
            found_first = true;
    }
    EXPECT_TRUE(found_first) << "triangle 0 1 2 with its winding";
    // Triangle 0.5; the convex quad (0,0) (1.5,0) (1.5,0.25) (0,1) at z = 2 by
    // the shoelace formula: (0 + 0.375 + 1.5 + 0) / 2 = 0.9375.
    EXPECT_DOUBLE_EQ(total, 0.5 + 0.9375);
    EXPECT_EQ(mesh.positions.size(), 7u);
}

TEST(MeshFile, AsciiPlyWithNormals) {
    const fs::path dir = fresh_test_dir();
    const fs::path file = write_file(dir / "normals.ply",
                                     "ply\nformat ascii 1.0\n"
                                     "element vertex 3\n"
                                     "property float x\nproperty float y\nproperty float z\n"
                                     "property float nx\nproperty float ny\nproperty float nz\n"
                                     "element face 1\nproperty list uchar int vertex_indices\n"
                                     "end_header\n"
                                     "0 0 0 0 0 1\n"
                                     "1 0 0 0 0 1\n"
                                     "0 1 0 0 0 1\n"
                                     "3 0 1 2\n");
    const MeshData mesh = read_mesh(file);
    ASSERT_EQ(mesh.triangles.size(), 1u);
    ASSERT_EQ(mesh.normals.size(), mesh.positions.size());
    for (const auto& n : mesh.normals) EXPECT_EQ(n, glm::dvec3(0, 0, 1));
}

template <typename T>
void append_le(std::string& bytes, T value) {
    // The test machines are little-endian (x86-64, aarch64): copy as is.
    char raw[sizeof(T)];
    std::memcpy(raw, &value, sizeof(T));
    bytes.append(raw, sizeof(T));
}

TEST(MeshFile, BinaryLittleEndianPlyTetrahedron) {
    const fs::path dir = fresh_test_dir();
    std::string bytes =
        "ply\n"
        "format binary_little_endian 1.0\n"
        "element vertex 4\n"
        "property float x\nproperty float y\nproperty float z\n"
        "element face 4\n"
        "property list uchar int vertex_indices\n"
        "end_header\n";
    const float vertices[4][3] = {{0.f, 0.f, 0.f}, {1.f, 0.f, 0.f}, {0.f, 1.f, 0.f}, {0.f, 0.f, 1.25f}};
    for (const auto& v : vertices)
        for (float c : v) append_le(bytes, c);
    const std::int32_t faces[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
    for (const auto& f : faces) {
        append_le(bytes, std::uint8_t{3});
        for (std::int32_t i : f) append_le(bytes, i);
    }
    const fs::path file = write_file(dir / "tetra.ply", bytes);
    const MeshData mesh = read_mesh(file);
    EXPECT_EQ(mesh.positions.size(), 4u);
    ASSERT_EQ(mesh.triangles.size(), 4u);
    expect_valid_indices(mesh);
    // Each face as written, positions exact, winding outward.
    const glm::dvec3 centroid(0.25, 0.25, 0.3125);
    for (const auto& t : mesh.triangles) {
        const Corners c{mesh.positions[t[0]], mesh.positions[t[1]], mesh.positions[t[2]]};
        EXPECT_GT(glm::dot(face_normal(c), c[0] - centroid), 0.0) << "outward winding kept";
    }
    std::vector<glm::dvec3> sorted = mesh.positions;
    std::sort(sorted.begin(), sorted.end(), [](const glm::dvec3& a, const glm::dvec3& b) {
        return std::tie(a.x, a.y, a.z) < std::tie(b.x, b.y, b.z);
    });
    EXPECT_EQ(sorted[0], glm::dvec3(0, 0, 0));
    EXPECT_EQ(sorted[1], glm::dvec3(0, 0, 1.25));
    EXPECT_EQ(sorted[2], glm::dvec3(0, 1, 0));
    EXPECT_EQ(sorted[3], glm::dvec3(1, 0, 0));
}

TEST(MeshFile, MissingFileIsAnInputErrorNamingIt) {
    const fs::path dir = fresh_test_dir();
    const fs::path file = dir / "nowhere.obj";
    const std::string message = mesh_error(file);
    EXPECT_THAT(message, StartsWith(file.string() + ": "));
    EXPECT_THAT(message, HasSubstr("no such file"));
}

TEST(MeshFile, GarbageObjIsAnInputErrorNamingIt) {
    const fs::path dir = fresh_test_dir();
    const fs::path file =
        write_file(dir / "garbage.obj", std::string("\x7f\x01\x02 not a mesh at all \xff\xfe\n", 25));
    EXPECT_THAT(mesh_error(file), StartsWith(file.string() + ": "));
}

TEST(MeshFile, GarbagePlyIsAnInputErrorNamingIt) {
    const fs::path dir = fresh_test_dir();
    const fs::path file =
        write_file(dir / "garbage.ply", "ply\nformat ascii 1.0\nelement vertex 3\nend_header\n1 2\n");
    EXPECT_THAT(mesh_error(file), StartsWith(file.string() + ": "));
}

TEST(MeshFile, TruncatedBinaryPlyIsAnInputError) {
    const fs::path dir = fresh_test_dir();
    std::string bytes =
        "ply\nformat binary_little_endian 1.0\n"
        "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
        "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
    append_le(bytes, 1.0f);  // 1 of the 9 floats, and no face
    const fs::path file = write_file(dir / "truncated.ply", bytes);
    EXPECT_THAT(mesh_error(file), StartsWith(file.string() + ": "));
}

TEST(MeshFile, FileWithoutTrianglesIsAnInputError) {
    const fs::path dir = fresh_test_dir();
    const fs::path file = write_file(dir / "lines.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\nl 2 3\n");
    const std::string message = mesh_error(file);
    EXPECT_THAT(message, StartsWith(file.string() + ": "));
    EXPECT_THAT(message, HasSubstr("no triangles"));
}

TEST(MeshFile, EmptyFileIsAnInputError) {
    const fs::path dir = fresh_test_dir();
    const fs::path file = write_file(dir / "empty.obj", "");
    EXPECT_THAT(mesh_error(file), StartsWith(file.string() + ": "));
}

TEST(MeshFile, FolderInsteadOfFileIsAnInputError) {
    const fs::path dir = fresh_test_dir();
    fs::create_directories(dir / "folder.obj");
    EXPECT_THAT(mesh_error(dir / "folder.obj"), StartsWith((dir / "folder.obj").string() + ": "));
}

// ../shared/data/meshes/cow.obj: 2903 `v`, 3267 `vn`, 3263 faces (734
// triangles, 2519 quads, 8 pentagons, 2 hexagons) = 5804 triangles, in 173
// `g` groups. Counted with a script from the file itself. assimp makes one
// mesh per group and shares a vertex within a group where position and normal
// agree: the groups hold 4847 distinct (v, vn) pairs between them.
TEST(MeshFile, CowLoadsWithItsKnownCounts) {
    const fs::path cow = fs::path(HEXRAY_SHARED_DATA) / "meshes" / "cow.obj";
    if (!fs::exists(cow)) GTEST_SKIP() << cow << " is absent (../shared/data not provided)";
    const MeshData mesh = read_mesh(cow);
    EXPECT_EQ(mesh.triangles.size(), 5804u);
    expect_valid_indices(mesh);
    ASSERT_EQ(mesh.normals.size(), mesh.positions.size()) << "every face of the cow has vn normals";
    EXPECT_EQ(mesh.positions.size(), std::size_t{4847});
    // Every one of the file's 2903 positions is used by some face; the mesh
    // holds no other position.
    std::vector<glm::dvec3> unique = mesh.positions;
    auto less = [](const glm::dvec3& a, const glm::dvec3& b) {
        return std::tie(a.x, a.y, a.z) < std::tie(b.x, b.y, b.z);
    };
    std::sort(unique.begin(), unique.end(), less);
    unique.erase(std::unique(unique.begin(), unique.end()), unique.end());
    EXPECT_EQ(unique.size(), 2903u);
    for (const auto& n : mesh.normals) EXPECT_NEAR(glm::length(n), 1.0, 1e-3);
}

}  // namespace
}  // namespace hexray
