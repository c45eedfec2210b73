#pragma once
// Shared by the PLOT3D tests: a writer for every layout the reader knows
// (so a test can build a file, read it back and compare exactly), sample
// blocks whose values float32 holds exactly, and paths to the shared data.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "support/test_files.h"
#include "io/plot3d_file.h"
#include "io/volume/text_header.h"
#include "io/volume/volume_test_support.h"  // expect_input_error

namespace hexray::testing {

/// Numbers and records in one PLOT3D layout; markers are filled in when a
/// record ends, as a Fortran unformatted write would.
class Plot3dWriter {
public:
    explicit Plot3dWriter(const Plot3dFormat& format) : format_(format) {}

    void begin_record() {
        if (format_.ascii || !format_.record_markers) return;
        record_start_ = out_.size();
        append_int32(0);
    }
    void end_record() {
        if (format_.ascii) {
            out_ += "\n";
            return;
        }
        if (!format_.record_markers) return;
        const auto length = std::int32_t(out_.size() - record_start_ - 4);
        const std::string marker = int32_bytes(length);
        out_.replace(record_start_, 4, marker);
        out_ += marker;
    }
    void ints(const std::vector<std::int32_t>& values) {
        for (std::int32_t v : values) format_.ascii ? void(out_ += std::to_string(v) + " ") : append_int32(v);
    }
    void reals(const std::vector<double>& values) {
        for (double v : values) format_.ascii ? void(out_ += format_real(v) + " ") : append_real(v);
    }
    const std::string& bytes() const { return out_; }

private:
    std::string int32_bytes(std::int32_t value) const { return ordered(&value, 4); }
    void append_int32(std::int32_t value) { out_ += int32_bytes(value); }
    void append_real(double value) {
        if (format_.precision == Plot3dPrecision::float64) {
            out_ += ordered(&value, 8);
        } else {
            const float single = float(value);
            out_ += ordered(&single, 4);
        }
    }
    std::string ordered(const void* value, std::size_t size) const {
        std::string bytes(size, '\0');
        std::memcpy(bytes.data(), value, size);
        if (format_.byte_order != native_byte_order()) std::reverse(bytes.begin(), bytes.end());
        return bytes;
    }

    Plot3dFormat format_;
    std::string out_;
    std::size_t record_start_ = 0;
};

struct SampleBlock {
    GridDims dims;
    std::vector<double> x, y, z;
    std::vector<std::int32_t> iblank;
    std::vector<std::vector<double>> q;  // rho, rho u, rho v, rho w, e
    std::vector<double> conditions;      // mach, alpha, reynolds, time
    std::size_t nodes() const { return dims.nx * dims.ny * dims.nz; }
};

/// Quarter-unit values (exact in float32) that differ per node and block,
/// iblank cycling 1, 0, -1, 2.
inline SampleBlock sample_block(GridDims dims, int block) {
    SampleBlock b{dims, {}, {}, {}, {}, {}, {0.5 + block, 2.0, 1e5, 0.25 * block}};
    const std::size_t n = b.nodes();
    const int iblank_cycle[] = {1, 0, -1, 2};
    for (std::size_t i = 0; i < n; ++i) {
        b.x.push_back(0.25 * double(i) + block);
        b.y.push_back(-0.5 * double(i % 7));
        b.z.push_back(100.0 + 0.75 * double(i % 5) - block);
        b.iblank.push_back(iblank_cycle[(i + std::size_t(block)) % 4]);
    }
    b.q.resize(5);
    for (std::size_t v = 0; v < 5; ++v)
        for (std::size_t i = 0; i < n; ++i)
            b.q[v].push_back(double(v) + 0.125 * double((i * 3 + v) % 11) - block);
    return b;
}

inline std::vector<SampleBlock> sample_blocks(std::size_t count) {
    std::vector<SampleBlock> blocks;
    const GridDims dims[] = {{3, 2, 4}, {2, 3, 2}, {4, 1, 3}};
    for (std::size_t b = 0; b < count; ++b) blocks.push_back(sample_block(dims[b % 3], int(b)));
    return blocks;
}

inline void write_header(Plot3dWriter& w, const std::vector<SampleBlock>& blocks, const Plot3dFormat& f,
                         int extra_per_block = -1) {
    if (f.multi_block) {
        w.begin_record();
        w.ints({std::int32_t(blocks.size())});
        w.end_record();
    }
    w.begin_record();
    for (const auto& b : blocks) {
        w.ints({std::int32_t(b.dims.nx), std::int32_t(b.dims.ny), std::int32_t(b.dims.nz)});
        if (extra_per_block >= 0) w.ints({extra_per_block});
    }
    w.end_record();
}

inline std::string grid_file_bytes(const std::vector<SampleBlock>& blocks, const Plot3dFormat& f) {
    Plot3dWriter w(f);
    write_header(w, blocks, f);
    for (const auto& b : blocks) {
        w.begin_record();
        w.reals(b.x);
        w.reals(b.y);
        w.reals(b.z);
        if (f.iblank) w.ints(b.iblank);
        w.end_record();
    }
    return w.bytes();
}

inline std::string q_file_bytes(const std::vector<SampleBlock>& blocks, const Plot3dFormat& f) {
    Plot3dWriter w(f);
    write_header(w, blocks, f);
    for (const auto& b : blocks) {
        w.begin_record();
        w.reals(b.conditions);
        w.end_record();
        w.begin_record();
        for (const auto& v : b.q) w.reals(v);
        w.end_record();
    }
    return w.bytes();
}

/// Function file: the first `variables` Q arrays of each block.
inline std::string function_file_bytes(const std::vector<SampleBlock>& blocks, const Plot3dFormat& f,
                                       int variables) {
    Plot3dWriter w(f);
    write_header(w, blocks, f, variables);
    for (const auto& b : blocks) {
        w.begin_record();
        for (int v = 0; v < variables; ++v) w.reals(b.q[std::size_t(v)]);
        w.end_record();
    }
    return w.bytes();
}

inline std::filesystem::path plot3d_temp_path(const std::string& name) {
    return test::test_folder("hexray_plot3d") / name;
}

inline std::filesystem::path write_temp(const std::string& name, const std::string& bytes) {
    const auto path = plot3d_temp_path(name);
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
}

/// Every binary layout (byte order x markers x precision x multi-block), with
/// or without iblank, then the ASCII ones.
inline std::vector<Plot3dFormat> all_layouts(bool with_iblank_variants) {
    std::vector<Plot3dFormat> layouts;
    for (ByteOrder order : {ByteOrder::Little, ByteOrder::Big})
        for (bool markers : {false, true})
            for (Plot3dPrecision precision : {Plot3dPrecision::float32, Plot3dPrecision::float64})
                for (bool multi : {false, true})
                    for (bool iblank : {false, true}) {
                        if (iblank && !with_iblank_variants) continue;
                        layouts.push_back({order, markers, precision, iblank, false, 1, multi});
                    }
    for (bool multi : {false, true})
        for (bool iblank : {false, true}) {
            if (iblank && !with_iblank_variants) continue;
            layouts.push_back({ByteOrder::Little, false, Plot3dPrecision::float64, iblank, true, 1, multi});
        }
    return layouts;
}

inline std::string layout_name(const Plot3dFormat& f) {
    if (f.ascii)
        return std::string("ascii") + (f.multi_block ? "_multi" : "_single") + (f.iblank ? "_iblank" : "");
    return std::string(f.byte_order == ByteOrder::Big ? "big" : "little") +
           (f.record_markers ? "_markers" : "_stream") +
           (f.precision == Plot3dPrecision::float64 ? "_f64" : "_f32") +
           (f.multi_block ? "_multi" : "_single") + (f.iblank ? "_iblank" : "");
}

/// The format the reader should report for a file written as `f`.
inline void expect_format(const Plot3dFormat& f, std::size_t blocks, const Plot3dFormat& got) {
    EXPECT_EQ(got.ascii, f.ascii);
    EXPECT_EQ(got.multi_block, f.multi_block);
    EXPECT_EQ(got.iblank, f.iblank);
    EXPECT_EQ(got.blocks, blocks);
    if (!f.ascii) {
        EXPECT_EQ(got.byte_order, f.byte_order);
        EXPECT_EQ(got.record_markers, f.record_markers);
        EXPECT_EQ(got.precision, f.precision);
    }
}

inline std::filesystem::path shared_data(const std::string& relative) {
    return std::filesystem::path(HEXRAY_SHARED_DATA) / relative;
}

}  // namespace hexray::testing

#define HEXRAY_REQUIRE_SHARED(path) \
    if (!std::filesystem::exists(path)) GTEST_SKIP() << (path).string() << " absent"
