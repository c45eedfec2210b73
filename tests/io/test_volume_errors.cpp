// Malformed volume files: every problem is an InputError that names the file,
// the line (text) or byte (binary), and what was expected.

#include <gtest/gtest.h>

#include "io/volume/volume_test_support.h"
#include "io/volume_file.h"

namespace hexray {
namespace {

using testing::expect_input_error;
using testing::temp_path;
using testing::write_text;

const std::string kLegacyHead = "# vtk DataFile Version 3.0\ntitle\nASCII\n";

void expect_legacy_error(const std::string& text, const std::vector<std::string>& fragments) {
    const auto path = temp_path("bad_legacy.vtk");
    write_text(path, text);
    auto all = fragments;
    all.push_back("bad_legacy.vtk");
    expect_input_error([&] { read_volume(path); }, all);
}

TEST(VtkLegacyErrors, HeaderProblemsNameTheLine) {
    expect_legacy_error("# not vtk\n", {"bad_legacy.vtk:1", "# vtk DataFile Version"});
    expect_legacy_error("# vtk DataFile Version 3.0\nt\nTEXT\n", {":3", "ASCII or BINARY"});
    expect_legacy_error(kLegacyHead + "DATASET POLYDATA\n", {":4", "STRUCTURED_POINTS"});
    expect_legacy_error(kLegacyHead + "DATASET STRUCTURED_POINTS\nDIMENSIONS 2 -3 1\n",
                        {":5", "-3", "a whole number >= 1"});
    expect_legacy_error(kLegacyHead + "DATASET STRUCTURED_POINTS\nDIMENSIONS 2 x 1\n",
                        {":5", "'x'", "an integer"});
    expect_legacy_error(kLegacyHead +
                            "DATASET STRUCTURED_POINTS\nDIMENSIONS 2 2 2\n"
                            "SPACING 1 0 1\n",
                        {":6", "positive"});
    expect_legacy_error(kLegacyHead +
                            "DATASET STRUCTURED_POINTS\nDIMENSIONS 2 2 2\n"
                            "POINT_DATA 7\n",
                        {":6", "POINT_DATA 7", "8 points"});
    expect_legacy_error(kLegacyHead +
                            "DATASET STRUCTURED_POINTS\nDIMENSIONS 2 1 1\n"
                            "POINT_DATA 2\nSCALARS s long_double\n",
                        {":7", "long_double"});
    expect_legacy_error(kLegacyHead +
                            "DATASET STRUCTURED_POINTS\nDIMENSIONS 2 1 1\n"
                            "POINT_DATA 2\nSCALARS s float\nLOOKUP_TABLE default\n1\n",
                        {"1 of 2", "more numbers"});
    expect_legacy_error(kLegacyHead +
                            "DATASET STRUCTURED_POINTS\nDIMENSIONS 2 1 1\n"
                            "POINT_DATA 2\nSCALARS s float\n1 oops\n",
                        {":8", "'oops'", "a decimal number"});
    expect_legacy_error(kLegacyHead +
                            "DATASET RECTILINEAR_GRID\nDIMENSIONS 2 1 1\n"
                            "X_COORDINATES 2 float\n1 0\nY_COORDINATES 1 float\n0\n"
                            "Z_COORDINATES 1 float\n0\nPOINT_DATA 2\nSCALARS s float\n1 2\n",
                        {"x coordinates", "strictly increase"});
}

TEST(VtkLegacyErrors, AbsurdBinarySizesAreRefusedBeforeAllocating) {
    // 2^19 cubed nodes: the header promises far more than the file holds.
    expect_legacy_error(
        "# vtk DataFile Version 3.0\nt\nBINARY\nDATASET STRUCTURED_POINTS\n"
        "DIMENSIONS 524288 524288 524288\nPOINT_DATA 144115188075855872\n"
        "SCALARS s float\nLOOKUP_TABLE default\n\x01\x02",
        {"byte 161", "needs", "bytes but only 2 remain"});
    expect_legacy_error(kLegacyHead +
                            "DATASET STRUCTURED_POINTS\n"
                            "DIMENSIONS 4294967296 4294967296 4294967296\n",
                        {":5", "absurd"});
}

void expect_xml_error(const std::string& text, const std::vector<std::string>& fragments) {
    const auto path = temp_path("bad_xml.vti");
    write_text(path, text);
    auto all = fragments;
    all.push_back("bad_xml.vti");
    expect_input_error([&] { read_volume(path); }, all);
}

const std::string kVtiHead =
    "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\" version=\"1.0\" "
    "byte_order=\"LittleEndian\" header_type=\"UInt32\">\n";

TEST(VtkXmlErrors, StructureProblemsNameTheLineAndTheExpectation) {
    expect_xml_error("<VTKFile><ImageData>\n</VTKFile>", {"not well-formed XML"});
    expect_xml_error("<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\"/>",
                     {"bad_xml.vti:2", "PolyData", "ImageData or RectilinearGrid"});
    expect_xml_error(kVtiHead + "<ImageData WholeExtent=\"0 1 0 1\">\n</ImageData></VTKFile>",
                     {":3", "WholeExtent has 4 numbers", "6 integers"});
    expect_xml_error(kVtiHead + "<ImageData WholeExtent=\"0 1 0 1 3 1\">\n</ImageData></VTKFile>",
                     {":3", "-1", "a whole number >= 1"});
    expect_xml_error(kVtiHead + "<ImageData WholeExtent=\"0 1 0 0 0 0\">\n</ImageData></VTKFile>",
                     {":3", "0 pieces", "exactly one Piece"});
    const std::string piece =
        "<ImageData WholeExtent=\"0 1 0 0 0 0\">\n<Piece Extent=\"0 1 0 0 0 0\">\n"
        "<PointData>\n";
    expect_xml_error(kVtiHead + piece +
                         "<DataArray type=\"Int64\" Name=\"a\" format=\"ascii\">1 2"
                         "</DataArray>\n</PointData></Piece></ImageData></VTKFile>",
                     {":6", "Int64", "Float32"});
    expect_xml_error(kVtiHead + piece +
                         "<DataArray type=\"Float32\" Name=\"a\" format=\"ascii\">1"
                         "</DataArray>\n</PointData></Piece></ImageData></VTKFile>",
                     {":6", "1 values", "2"});
    // Base64 of a UInt32 header claiming 12 bytes, for 2 floats (8 bytes).
    expect_xml_error(kVtiHead + piece +
                         "<DataArray type=\"Float32\" Name=\"a\" format=\"binary\">"
                         "DAAAAA==AAAAAAAAAAA=</DataArray>\n</PointData></Piece>"
                         "</ImageData></VTKFile>",
                     {":6", "12 bytes", "8 bytes"});
    expect_xml_error(kVtiHead + piece +
                         "<DataArray type=\"Float32\" Name=\"a\" format=\"binary\">"
                         "@@@@</DataArray>\n</PointData></Piece></ImageData></VTKFile>",
                     {":6", "base64"});
}

TEST(VtkXmlErrors, AppendedOffsetsAndBlockSizesAreChecked) {
    const std::string head = kVtiHead +
                             "<ImageData WholeExtent=\"0 1 0 0 0 0\">\n<Piece Extent=\"0 1 0 0 0 0\">\n"
                             "<PointData>\n";
    expect_xml_error(head +
                         "<DataArray type=\"Float32\" Name=\"a\" format=\"appended\" offset=\"99\"/>\n"
                         "</PointData></Piece></ImageData>\n<AppendedData encoding=\"raw\">_"
                         "\x08\0\0\0abcdefgh</AppendedData></VTKFile>",
                     {":6", "offset 99", "outside"});
    std::string appended = head +
                           "<DataArray type=\"Float32\" Name=\"a\" format=\"appended\" offset=\"0\"/>\n"
                           "</PointData></Piece></ImageData>\n<AppendedData encoding=\"raw\">_";
    const std::size_t data_at = appended.size();
    appended += std::string("\x08\0\0\0abcd", 8);
    expect_xml_error(appended, {"byte " + std::to_string(data_at), "needs 8 bytes", "4 remain"});
}

void expect_nrrd_error(const std::string& text, const std::vector<std::string>& fragments) {
    const auto path = temp_path("bad.nrrd");
    write_text(path, text);
    auto all = fragments;
    all.push_back("bad.nrrd");
    expect_input_error([&] { read_volume(path); }, all);
}

TEST(NrrdErrors, HeaderProblemsNameTheLine) {
    expect_nrrd_error("NRRD0009\n", {"bad.nrrd:1", "NRRD0001"});
    expect_nrrd_error("NRRD0004\ntype: quad\ndimension: 3\nsizes: 1 1 1\nencoding: raw\n\n",
                      {":2", "'quad'", "float"});
    expect_nrrd_error("NRRD0004\ntype: float\ndimension: 4\nsizes: 1 1 1 1\n\n",
                      {":3", "dimension 4", "1, 2 or 3"});
    expect_nrrd_error("NRRD0004\ntype: float\ndimension: 3\nsizes: 2 2\n\n",
                      {":4", "2 numbers", "3, one per axis"});
    expect_nrrd_error("NRRD0004\ntype: float\ndimension: 3\nsizes: 2 2 2\nencoding: raw\n\n",
                      {"no 'endian'", "little or big"});
    expect_nrrd_error("NRRD0004\ntype: uint8\ndimension: 3\nsizes: 2 2 2\nencoding: bzip2\n\n",
                      {":5", "bzip2", "raw, gzip or text"});
    expect_nrrd_error(
        "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 2 2 2\nencoding: raw\n"
        "space directions: (0,1,0) (1,0,0) (0,0,1)\n\n",
        {":6", "rotated", "diagonal"});
    expect_nrrd_error("NRRD0004\ntype: uint8\ndimension: 3\nsizes: 2 2 2\nencoding: raw\n\nabc",
                      {"byte 62", "needs 8 bytes", "3 remain"});
    expect_nrrd_error("NRRD0004\ntype: uint8\ndimension: 3\nsizes: 2 2 2\nencoding: gzip\n\nabc",
                      {"byte 63", "compressed data is corrupt"});
    expect_nrrd_error(
        "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 2 2 2\nencoding: raw\n"
        "data file: missing.raw\n",
        {":6", "missing.raw", "does not exist"});
    expect_nrrd_error("NRRD0004\ntype uint8\n", {":2", "field: value"});
}

TEST(VolumeFileErrors, UnknownExtensionsAndMissingFiles) {
    const auto path = temp_path("volume.xyz");
    write_text(path, "x");
    expect_input_error([&] { read_volume(path); }, {"volume.xyz", "'.xyz'", ".vti"});
    expect_input_error([&] { read_volume(temp_path("absent.vti")); }, {"absent.vti", "no such file"});
    const auto grid = testing::sample_uniform_grid(ValueType::Float32);
    expect_input_error([&] { write_volume(temp_path("out.mhd"), grid); }, {"out.mhd", ".nrrd"});
}

TEST(VolumeFileErrors, WritersRefuseWhatTheFormatCannotHoldAndLeaveNoFile) {
    const auto rectilinear = testing::sample_rectilinear_grid(ValueType::Float32);
    const auto vti = temp_path("refused.vti");
    std::filesystem::remove(vti);
    expect_input_error([&] { write_volume(vti, rectilinear); }, {"refused.vti", "evenly spaced"});
    EXPECT_FALSE(std::filesystem::exists(vti));
    auto grid = testing::sample_uniform_grid(ValueType::Float32);
    VolumeWriteOptions bytes;
    bytes.value_type = ValueType::UInt8;
    const auto vtk = temp_path("refused.vtk");
    std::filesystem::remove(vtk);
    expect_input_error([&] { write_volume(vtk, grid, bytes); }, {"refused.vtk", "does not fit", "u8"});
    EXPECT_FALSE(std::filesystem::exists(vtk));
    VolumeWriteOptions little;
    little.byte_order = ByteOrder::Little;
    expect_input_error([&] { write_volume(vtk, grid, little); }, {"big-endian"});
    grid.set_valid(0, false);
    VolumeWriteOptions shorts;
    shorts.value_type = ValueType::Int16;
    expect_input_error(
        [&] {
            write_volume(temp_path("refused.nrrd"), testing::sample_uniform_grid(ValueType::Int16), [] {
                VolumeWriteOptions o;
                o.fields = {"nope"};
                return o;
            }());
        },
        {"refused.nrrd", "'nope'", "'density'"});
    auto with_empty = testing::sample_uniform_grid(ValueType::Int16);
    with_empty.set_valid(0, false);
    expect_input_error([&] { write_volume(temp_path("refused.nrrd"), with_empty, shorts); },
                       {"empty nodes", "float value type"});
}

}  // namespace
}  // namespace hexray
