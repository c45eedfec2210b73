// Every writer's output read back, for every value type, both byte orders
// where the format has a choice, and every encoding the format offers.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "io/volume/text_header.h"
#include "io/volume/volume_test_support.h"
#include "io/volume_file.h"

namespace hexray {
namespace {

using testing::expect_same_grid;
using testing::kAllValueTypes;
using testing::sample_rectilinear_grid;
using testing::sample_uniform_grid;
using testing::temp_path;

struct WriteCase {
    std::string extension;
    VolumeEncoding encoding;
    std::vector<ByteOrder> orders;
    bool compress = false;
    VtkHeaderType header = VtkHeaderType::UInt64;
};

std::string describe(const WriteCase& c, ValueType type, ByteOrder order) {
    return c.extension + " encoding " + std::to_string(int(c.encoding)) + " " + value_type_name(type) +
           (order == ByteOrder::Big ? " big" : " little") + (c.compress ? " zlib" : "") +
           (c.header == VtkHeaderType::UInt32 ? " u32hdr" : "");
}

const std::vector<ByteOrder> kBothOrders = {ByteOrder::Little, ByteOrder::Big};

std::vector<WriteCase> uniform_cases() {
    return {
        {".vti", VolumeEncoding::Binary, kBothOrders},
        {".vti", VolumeEncoding::Binary, kBothOrders, false, VtkHeaderType::UInt32},
        {".vti", VolumeEncoding::Appended, kBothOrders},
        {".vti", VolumeEncoding::Appended, kBothOrders, false, VtkHeaderType::UInt32},
        {".vti", VolumeEncoding::Binary, kBothOrders, true},
        {".vti", VolumeEncoding::Appended, kBothOrders, true, VtkHeaderType::UInt32},
        {".vti", VolumeEncoding::Ascii, {ByteOrder::Little}},
        {".vtk", VolumeEncoding::Binary, {ByteOrder::Big}},
        {".vtk", VolumeEncoding::Ascii, {ByteOrder::Big}},
        {".nrrd", VolumeEncoding::Binary, kBothOrders},
        {".nrrd", VolumeEncoding::Gzip, kBothOrders},
        {".nrrd", VolumeEncoding::Ascii, {ByteOrder::Little}},
        {".nhdr", VolumeEncoding::Binary, kBothOrders},
        {".nhdr", VolumeEncoding::Gzip, kBothOrders},
    };
}

std::vector<WriteCase> rectilinear_cases() {
    return {
        {".vtr", VolumeEncoding::Binary, kBothOrders},
        {".vtr", VolumeEncoding::Appended, kBothOrders, false, VtkHeaderType::UInt32},
        {".vtr", VolumeEncoding::Appended, kBothOrders, true},
        {".vtr", VolumeEncoding::Ascii, {ByteOrder::Little}},
        {".vtk", VolumeEncoding::Binary, {ByteOrder::Big}},
        {".vtk", VolumeEncoding::Ascii, {ByteOrder::Big}},
    };
}

void round_trip_all(const std::vector<WriteCase>& cases, RectilinearGrid (*make)(ValueType)) {
    int n = 0;
    for (const auto& c : cases) {
        for (ValueType type : kAllValueTypes) {
            for (ByteOrder order : c.orders) {
                SCOPED_TRACE(describe(c, type, order));
                const RectilinearGrid grid = make(type);
                VolumeWriteOptions options;
                options.value_type = type;
                options.byte_order = order;
                options.encoding = c.encoding;
                options.compress = c.compress;
                options.header_type = c.header;
                const auto path = temp_path("round_trip_" + std::to_string(n++) + c.extension);
                write_volume(path, grid, options);
                expect_same_grid(grid, read_volume(path));
            }
        }
    }
}

TEST(VolumeRoundTrip, UniformGridThroughEveryWriterAndReader) {
    round_trip_all(uniform_cases(), sample_uniform_grid);
}

TEST(VolumeRoundTrip, VariablePlanesThroughVtrAndLegacyRectilinearGrid) {
    round_trip_all(rectilinear_cases(), sample_rectilinear_grid);
}

TEST(VolumeRoundTrip, EmptyNodesSurviveAsNaNAndTheValidMask) {
    for (const std::string ext : {".vti", ".vtr", ".vtk", ".nrrd", ".nhdr"}) {
        for (ValueType type : {ValueType::Float32, ValueType::Float64, ValueType::Int16}) {
            if ((ext == ".nrrd" || ext == ".nhdr") && type == ValueType::Int16) continue;
            SCOPED_TRACE(ext + " " + value_type_name(type));
            auto grid = sample_uniform_grid(type);
            grid.set_valid(3, false);
            grid.set_valid(17, false);
            VolumeWriteOptions options;
            options.value_type = type;
            const auto path = temp_path("empty_nodes" + ext);
            write_volume(path, grid, options);
            const auto back = read_volume(path);
            expect_same_grid(grid, back);
            EXPECT_EQ(back.fields().size(), 1u);  // the mask is not a field
            if (type != ValueType::Int16) {
                EXPECT_TRUE(std::isnan(back.field("density").values[3]));
            }
        }
    }
}

TEST(VolumeRoundTrip, RawAppendedVtiIsTheSameWhetherTheGridsArraysAreWrittenInPlaceOrCopied) {
    // NaN at the empty nodes already: the field and mask go out from the
    // grid's own memory. A number there: copied and set to NaN. Same bytes.
    auto in_place = sample_uniform_grid(ValueType::Float32);
    in_place.set_valid(3, false);
    in_place.set_valid(17, false);
    auto copied = in_place;
    in_place.field("density").values[3] = std::numeric_limits<float>::quiet_NaN();
    in_place.field("density").values[17] = std::numeric_limits<float>::quiet_NaN();
    copied.field("density").values[3] = 5.0f;
    VolumeWriteOptions options;
    options.encoding = VolumeEncoding::Appended;
    options.always_write_mask = true;
    const auto a = temp_path("raw_in_place.vti"), b = temp_path("raw_copied.vti");
    write_volume(a, in_place, options);
    write_volume(b, copied, options);
    EXPECT_EQ(read_file_bytes(a), read_file_bytes(b));
    const auto back = read_volume(a);
    expect_same_grid(in_place, back);
    EXPECT_TRUE(std::isnan(back.field("density").values[3]));
    EXPECT_FALSE(back.is_valid(17));
    EXPECT_TRUE(back.is_valid(4));
}

TEST(VolumeRoundTrip, SeveralFieldsKeepTheirNamesAndOrder) {
    for (const std::string ext : {".vti", ".vtr", ".vtk"}) {
        auto grid = sample_uniform_grid(ValueType::Float32);
        auto second = testing::sample_values(ValueType::Int16, grid.node_count());
        grid.add_field("mach number", second);
        const auto path = temp_path("two_fields" + ext);
        write_volume(path, grid);
        const auto back = read_volume(path);
        EXPECT_EQ(back.field_names(), (std::vector<std::string>{"density", "mach number"})) << ext;
        EXPECT_EQ(back.field("mach number").values, second) << ext;
    }
}

TEST(VolumeRoundTrip, OneFieldChosenForNrrd) {
    auto grid = sample_uniform_grid(ValueType::Float32);
    grid.add_field("pressure", testing::sample_values(ValueType::UInt8, grid.node_count()));
    VolumeWriteOptions options;
    options.fields = {"pressure"};
    const auto path = temp_path("chosen.nrrd");
    write_volume(path, grid, options);
    const auto back = read_volume(path);
    EXPECT_EQ(back.field_names(), std::vector<std::string>{"pressure"});
    EXPECT_EQ(back.field("pressure").values, grid.field("pressure").values);
}

TEST(VolumeRoundTrip, AllFormatsAgreeOnTheSameGrid) {
    const auto grid = sample_uniform_grid(ValueType::Float32);
    for (const std::string ext : {".vti", ".vtr", ".vtk", ".nrrd", ".nhdr"}) {
        const auto path = temp_path("agree" + ext);
        write_volume(path, grid);
        const auto back = read_volume(path);
        SCOPED_TRACE(ext);
        expect_same_grid(grid, back);
        EXPECT_EQ(back.dims(), (GridDims{4, 3, 5}));
        EXPECT_EQ(back.node_position(3, 2, 4), glm::dvec3(0.0, 4.5, 8.25));
    }
}

}  // namespace
}  // namespace hexray
