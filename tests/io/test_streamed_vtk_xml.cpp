// io/streamed_vtk_xml and vtk_xml_raw_layout: a .vti or .vtr written while
// its arrays are made is write_vtk_xml's file, byte for byte.

#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <thread>

#include "io/atomic_file.h"
#include "io/streamed_vtk_xml.h"
#include "io/volume/text_header.h"
#include "io/volume/volume_arrays.h"
#include "io/volume/volume_test_support.h"
#include "io/volume/vtk_xml.h"
#include "io/volume_file.h"

namespace hexray {
namespace {

using testing::temp_path;

// A grid with a float field (NaN where invalid) and a validity mask with holes.
RectilinearGrid masked_grid(std::vector<double> x, std::vector<double> y, std::vector<double> z) {
    RectilinearGrid grid(std::move(x), std::move(y), std::move(z));
    std::vector<float> values(grid.node_count());
    std::vector<std::uint8_t> valid(grid.node_count());
    for (std::size_t n = 0; n < values.size(); ++n) {
        valid[n] = n % 3 != 1 ? 1 : 0;
        values[n] = valid[n] ? 0.25F * static_cast<float>(n) - 3.0F : std::numeric_limits<float>::quiet_NaN();
    }
    grid.add_field("density", std::move(values));
    grid.set_validity(std::move(valid));
    return grid;
}

VolumeWriteOptions raw_appended(VtkHeaderType header) {
    VolumeWriteOptions o;
    o.encoding = VolumeEncoding::Appended;
    o.always_write_mask = true;
    o.header_type = header;
    return o;
}

std::array<VtkXmlArraySpec, 2> specs_of(const RectilinearGrid& g) {
    return {{{"density", ValueType::Float32, g.node_count() * sizeof(float)},
             {std::string(kValidityArrayName), ValueType::UInt8, g.node_count()}}};
}

// The streamed file, its arrays written from two threads in pieces of
// `piece` bytes, back to front, the mask's zero bytes left unwritten.
std::string streamed(const RectilinearGrid& g, VtkXmlKind kind, const VolumeWriteOptions& o, std::size_t piece) {
    const auto path = temp_path("streamed.out");
    const auto arrays = specs_of(g);
    const VtkXmlRawLayout layout = vtk_xml_raw_layout(path, RectilinearGrid(g.planes(0), g.planes(1), g.planes(2)), kind,
                                                      arrays, o);
    write_file_atomically(path, [&](const std::filesystem::path& tmp) {
        StreamedVtkXmlFile file(tmp, path, layout);
        const auto values = std::as_bytes(std::span(g.field("density").values));
        const auto valid = std::as_bytes(std::span(g.validity()));
        std::thread other([&] {
            for (std::size_t at = values.size(); at > 0;) {
                const std::size_t from = at > piece ? at - piece : 0;
                file.write(0, from, values.subspan(from, at - from));
                at = from;
            }
        });
        for (std::size_t n = 0; n < valid.size(); ++n)
            if (g.validity()[n] != 0) file.write(1, n, valid.subspan(n, 1));
        other.join();
        file.close();
    });
    return read_file_bytes(path);
}

std::string written(const RectilinearGrid& g, const char* extension, const VolumeWriteOptions& o) {
    const auto path = temp_path(std::string("whole") + extension);
    write_volume(path, g, o);
    return read_file_bytes(path);
}

TEST(StreamedVtkXml, ImageDataIsWriteVtkXmlsFileByteForByte) {
    const RectilinearGrid g = masked_grid({0.0, 0.5, 1.0, 1.5}, {-1.0, 1.0, 3.0}, {2.0, 2.25, 2.5, 2.75, 3.0});
    for (VtkHeaderType header : {VtkHeaderType::UInt64, VtkHeaderType::UInt32}) {
        const VolumeWriteOptions o = raw_appended(header);
        const std::string whole = written(g, ".vti", o);
        EXPECT_EQ(streamed(g, VtkXmlKind::ImageData, o, 7), whole);
        EXPECT_EQ(streamed(g, VtkXmlKind::ImageData, o, 1 << 20), whole);
    }
}

TEST(StreamedVtkXml, RectilinearGridKeepsItsCoordinatesAfterTheArrays) {
    const RectilinearGrid g = masked_grid({0.0, 0.1, 0.35, 1.0}, {-2.0, 3.0, 3.5}, {1.0, 1.5, 4.0, 4.25, 10.0});
    const VolumeWriteOptions o = raw_appended(VtkHeaderType::UInt64);
    EXPECT_EQ(streamed(g, VtkXmlKind::RectilinearGrid, o, 5), written(g, ".vtr", o));
    const VtkXmlRawLayout layout = vtk_xml_raw_layout("g.vtr", g, VtkXmlKind::RectilinearGrid, specs_of(g), o);
    ASSERT_EQ(layout.array_offsets.size(), 2U);
    EXPECT_EQ(layout.array_sizes, (std::vector<std::uint64_t>{g.node_count() * 4, g.node_count()}));
    EXPECT_EQ(layout.array_offsets[1], layout.array_offsets[0] + g.node_count() * 4 + 8);  // a size header between
    EXPECT_LT(layout.array_offsets[1] + g.node_count(), layout.size);  // the coordinates follow
}

TEST(StreamedVtkXml, LayoutNeedsRawAppendedNativeData) {
    const RectilinearGrid g = masked_grid({0.0, 1.0}, {0.0, 1.0}, {0.0, 1.0});
    VolumeWriteOptions o = raw_appended(VtkHeaderType::UInt64);
    o.compress = true;
    EXPECT_THROW(vtk_xml_raw_layout("g.vti", g, VtkXmlKind::ImageData, specs_of(g), o), std::invalid_argument);
    o = raw_appended(VtkHeaderType::UInt64);
    o.byte_order = native_byte_order() == ByteOrder::Little ? ByteOrder::Big : ByteOrder::Little;
    EXPECT_THROW(vtk_xml_raw_layout("g.vti", g, VtkXmlKind::ImageData, specs_of(g), o), std::invalid_argument);
    o.encoding = VolumeEncoding::Binary;
    o.byte_order.reset();
    EXPECT_THROW(vtk_xml_raw_layout("g.vti", g, VtkXmlKind::ImageData, specs_of(g), o), std::invalid_argument);
}

TEST(StreamedVtkXml, ImageDataOfUnevenPlanesIsAnInputErrorAtTheTarget) {
    const RectilinearGrid g = masked_grid({0.0, 0.1, 0.35, 1.0}, {-2.0, 3.0, 3.5}, {1.0, 1.5, 4.0, 4.25, 10.0});
    testing::expect_input_error(
        [&] { vtk_xml_raw_layout("out.vti", g, VtkXmlKind::ImageData, specs_of(g), raw_appended(VtkHeaderType::UInt64)); },
        {"out.vti", "evenly spaced"});
}

TEST(StreamedVtkXml, WritesPastAnArraysEndAreRefused) {
    const RectilinearGrid g = masked_grid({0.0, 1.0}, {0.0, 1.0}, {0.0, 1.0});
    const auto path = temp_path("refused.vti");
    const VtkXmlRawLayout layout =
        vtk_xml_raw_layout(path, g, VtkXmlKind::ImageData, specs_of(g), raw_appended(VtkHeaderType::UInt64));
    write_file_atomically(path, [&](const std::filesystem::path& tmp) {
        StreamedVtkXmlFile file(tmp, path, layout);
        const std::array<std::byte, 4> four{};
        EXPECT_NO_THROW(file.write(1, 4, four));  // bytes 4..7 of 8
        EXPECT_THROW(file.write(1, 5, four), std::out_of_range);
        EXPECT_THROW(file.write(2, 0, four), std::out_of_range);
        file.close();
    });
}

}  // namespace
}  // namespace hexray
