// VTK structured grids as curvilinear grids: legacy STRUCTURED_GRID (ASCII and
// BINARY) and XML .vts (ascii, inline base64, raw appended, base64 appended
// and zlib-compressed), written here or taken from the shared data, with
// values computed from the files' bytes in Python.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>

#include "io/plot3d/plot3d_test_support.h"
#include "io/structured_grid_file.h"
#include "io/volume/encodings.h"
#include "io/volume/vtk_legacy.h"
#include "io/volume/vtk_xml.h"

namespace hexray {
namespace {

using testing::expect_input_error;
using testing::write_temp;

// A 2 x 3 x 2 warped box: node n at (n, n^2 / 4, -n / 2), field = n / 8.
constexpr GridDims kDims{2, 3, 2};
constexpr std::size_t kNodes = 12;

glm::dvec3 sample_point(std::size_t n) { return {double(n), double(n * n) / 4.0, -double(n) / 2.0}; }
float sample_value(std::size_t n) { return float(n) / 8.0f; }

std::string big_endian_floats(const std::vector<float>& values) {
    std::string out;
    for (float v : values) {
        char bytes[4];
        std::memcpy(bytes, &v, 4);
        if (native_byte_order() == ByteOrder::Little) std::reverse(bytes, bytes + 4);
        out.append(bytes, 4);
    }
    return out;
}

std::vector<float> sample_xyz() {
    std::vector<float> xyz;
    for (std::size_t n = 0; n < kNodes; ++n) {
        const glm::dvec3 p = sample_point(n);
        xyz.insert(xyz.end(), {float(p.x), float(p.y), float(p.z)});
    }
    return xyz;
}

std::vector<float> sample_field() {
    std::vector<float> values;
    for (std::size_t n = 0; n < kNodes; ++n) values.push_back(sample_value(n));
    return values;
}

std::string numbers_text(const std::vector<float>& values) {
    std::string text;
    for (float v : values) text += format_real(v) + " ";
    return text + "\n";
}

std::string legacy_file(bool binary) {
    auto block = [&](const std::vector<float>& v) {
        return binary ? big_endian_floats(v) + "\n" : numbers_text(v);
    };
    return std::string("# vtk DataFile Version 3.0\nsample\n") + (binary ? "BINARY\n" : "ASCII\n") +
           "DATASET STRUCTURED_GRID\nDIMENSIONS 2 3 2\nPOINTS 12 float\n" + block(sample_xyz()) +
           "POINT_DATA 12\nSCALARS density float 1\nLOOKUP_TABLE default\n" + block(sample_field()) +
           "VECTORS velocity float\n" + block(sample_xyz());
}

std::vector<std::byte> little_endian_bytes(const std::vector<float>& values, bool with_header) {
    std::vector<std::byte> out;
    if (with_header) append_unsigned(out, values.size() * 4, 4, ByteOrder::Little);
    const auto data = encode_values(values, ValueType::Float32, ByteOrder::Little, SourceLocation("test"));
    out.insert(out.end(), data.begin(), data.end());
    return out;
}

// `format` is ascii, binary (inline base64) or appended (raw).
std::string vts_file(const std::string& format) {
    std::string appended;
    auto data_array = [&](const std::string& attributes, const std::vector<float>& values) {
        std::string head = "<DataArray type=\"Float32\" " + attributes + " format=\"" + format + "\"";
        if (format == "ascii") return head + ">" + numbers_text(values) + "</DataArray>\n";
        const auto bytes = little_endian_bytes(values, true);
        if (format == "binary") return head + ">" + base64_encode(bytes) + "</DataArray>\n";
        head += " offset=\"" + std::to_string(appended.size()) + "\"/>\n";
        appended.append(reinterpret_cast<const char*>(bytes.data()), bytes.size());
        return head;
    };
    std::string xml =
        "<?xml version=\"1.0\"?>\n<VTKFile type=\"StructuredGrid\" version=\"0.1\" "
        "byte_order=\"LittleEndian\">\n"
        "<StructuredGrid WholeExtent=\"0 1 0 2 0 1\"><Piece Extent=\"0 1 0 2 0 1\">\n<PointData>\n";
    xml += data_array("Name=\"density\"", sample_field());
    xml += data_array("Name=\"velocity\" NumberOfComponents=\"3\"", sample_xyz());
    xml += "</PointData>\n<Points>\n" + data_array("NumberOfComponents=\"3\"", sample_xyz()) + "</Points>\n";
    xml += "</Piece></StructuredGrid>\n";
    if (format == "appended") xml += "<AppendedData encoding=\"raw\">_" + appended + "</AppendedData>\n";
    return xml + "</VTKFile>\n";
}

void expect_sample_grid(const std::vector<CurvilinearGrid>& blocks) {
    ASSERT_EQ(blocks.size(), 1u);
    const CurvilinearGrid& g = blocks[0];
    ASSERT_EQ(g.dims(), kDims);
    for (std::size_t n = 0; n < kNodes; ++n) EXPECT_EQ(g.point(n), sample_point(n)) << "node " << n;
    // The vector array `velocity` (the points again) becomes its magnitude and components.
    ASSERT_EQ(g.fields().size(), 5u);
    EXPECT_EQ(g.field("density").values, sample_field());
    for (std::size_t n = 0; n < kNodes; ++n) {
        const glm::dvec3 p = glm::dvec3(glm::vec3(sample_point(n)));  // stored as float32
        EXPECT_EQ(g.field("velocity_x").values[n], float(p.x));
        EXPECT_EQ(g.field("velocity_y").values[n], float(p.y));
        EXPECT_EQ(g.field("velocity_z").values[n], float(p.z));
        EXPECT_FLOAT_EQ(g.field("velocity_magnitude").values[n], float(glm::length(p)));
    }
}

TEST(StructuredGridFile, LegacyAsciiAndBinary) {
    expect_sample_grid(read_structured_grid(write_temp("sg_ascii.vtk", legacy_file(false))));
    expect_sample_grid(read_structured_grid(write_temp("sg_binary.vtk", legacy_file(true))));
}

TEST(StructuredGridFile, XmlAsciiBase64AndAppended) {
    for (const std::string format : {"ascii", "binary", "appended"}) {
        SCOPED_TRACE(format);
        expect_sample_grid(read_structured_grid(write_temp("sg_" + format + ".vts", vts_file(format))));
    }
}

TEST(StructuredGridFile, SampleStructGridLegacyAscii) {
    const auto path = testing::shared_data("vtk_structured/SampleStructGrid.vtk");
    HEXRAY_REQUIRE_SHARED(path);
    const auto blocks = read_structured_grid(path);
    ASSERT_EQ(blocks.size(), 1u);
    const CurvilinearGrid& g = blocks[0];
    EXPECT_EQ(g.dims(), (GridDims{20, 30, 40}));
    EXPECT_EQ(g.point(0), glm::dvec3(3.90799e-16, 9.85395e-06, 0.00041631));
    EXPECT_EQ(g.point(1234), glm::dvec3(0.0599887, 0.0262812, 0.3549));
    EXPECT_EQ(g.point(23999), glm::dvec3(0.983481, 0.726099, 0.481848));
    const auto& scalars = g.field("scalars").values;  // the point data, not the CELL_DATA before it
    ASSERT_EQ(scalars.size(), 24000u);
    EXPECT_EQ(scalars[1], 0.025f);
    EXPECT_EQ(scalars[1234], 0.354436f);
    EXPECT_EQ(scalars[23999], 1.30456f);
}

TEST(StructuredGridFile, MultiCombustorBlockXmlCompressedBase64Appended) {
    const auto path = testing::shared_data("vtk_structured/multicomb_0.vts");
    HEXRAY_REQUIRE_SHARED(path);
    const auto blocks = read_structured_grid(path);
    ASSERT_EQ(blocks.size(), 1u);
    const CurvilinearGrid& g = blocks[0];
    EXPECT_EQ(g.dims(), (GridDims{6, 12, 9}));
    EXPECT_EQ(g.point(0), glm::dvec3(2.6670000553131104, -3.7747600078582764, 23.83292007446289));
    EXPECT_EQ(g.point(100), glm::dvec3(5.615109920501709, -0.991247296333313, 25.613319396972656));
    EXPECT_EQ(g.point(647), glm::dvec3(3.0905778408050537, 5.144453048706055, 32.480831146240234));
    ASSERT_EQ(g.fields().size(), 6u) << "Density, Momentum's magnitude and components, StagnationEnergy";
    EXPECT_TRUE(g.has_field("Momentum_magnitude"));
    EXPECT_TRUE(g.has_field("Momentum_z"));
    const auto& density = g.field("Density").values;
    EXPECT_EQ(density[0], 0.49898266792297363f);
    EXPECT_EQ(density[100], 0.2941470146179199f);
    EXPECT_EQ(*std::min_element(density.begin(), density.end()), 0.20300933718681335f);
    EXPECT_EQ(*std::max_element(density.begin(), density.end()), 0.710419237613678f);
    EXPECT_EQ(g.field("StagnationEnergy").values[100], 0.0f);
}

TEST(StructuredGridFile, Errors) {
    std::string bad_count = legacy_file(false);
    bad_count.replace(bad_count.find("POINTS 12"), 9, "POINTS 11");
    const auto mismatch = write_temp("sg_bad_count.vtk", bad_count);
    expect_input_error([&] { read_structured_grid(mismatch); },
                       {"sg_bad_count.vtk:6", "POINTS 11 does not match DIMENSIONS", "12 points"});
    const auto rectilinear = write_temp("sg_rectilinear.vtk",
                                        "# vtk DataFile Version 3.0\nr\nASCII\nDATASET STRUCTURED_POINTS\n"
                                        "DIMENSIONS 2 1 1\nPOINT_DATA 2\nSCALARS s float\n1 2\n");
    expect_input_error([&] { read_structured_grid(rectilinear); },
                       {"sg_rectilinear.vtk", "not a structured grid"});
    const auto curvilinear = write_temp("sg_as_volume.vtk", legacy_file(false));
    expect_input_error([&] { read_vtk_legacy(curvilinear); }, {"STRUCTURED_GRID is a curvilinear grid"});
    const auto vts = write_temp("sg_as_volume.vts", vts_file("ascii"));
    expect_input_error([&] { read_vtk_xml(vts); }, {"StructuredGrid is a curvilinear grid"});
    std::string truncated = legacy_file(true);
    truncated.resize(truncated.find("POINTS 12 float\n") + 40);
    expect_input_error([&] { read_structured_grid(write_temp("sg_truncated.vtk", truncated)); },
                       {"sg_truncated.vtk: byte", "POINTS (36 f32 values) needs 144 bytes"});
    expect_input_error([] { read_structured_grid(testing::plot3d_temp_path("absent.vts")); },
                       {"absent.vts", "cannot read the file"});
}

}  // namespace
}  // namespace hexray
