#pragma once
// Shared by the volume file tests: sample grids whose values every value type
// holds exactly, temporary paths, and a check on InputError messages.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "support/test_files.h"
#include "core/error.h"
#include "grid/rectilinear_grid.h"
#include "io/volume/value_codec.h"

namespace hexray::testing {

inline constexpr ValueType kAllValueTypes[] = {
    ValueType::UInt8, ValueType::Int8,   ValueType::UInt16,  ValueType::Int16,
    ValueType::Int32, ValueType::UInt32, ValueType::Float32, ValueType::Float64,
};

/// Values that `type` stores exactly and that differ from node to node:
/// negatives for signed types, fractions for float types, the type's extremes.
inline std::vector<float> sample_values(ValueType type, std::size_t count) {
    std::vector<float> values(count);
    for (std::size_t i = 0; i < count; ++i) {
        const float base = float((i * 37) % 101);
        switch (type) {
            case ValueType::UInt8:
                values[i] = base + 150.0f * float(i % 2);
                break;
            case ValueType::Int8:
                values[i] = base - 100.0f;
                break;
            case ValueType::UInt16:
                values[i] = base * 600.0f;
                break;
            case ValueType::Int16:
                values[i] = base * 300.0f - 15000.0f;
                break;
            case ValueType::Int32:
            case ValueType::UInt32:
                values[i] = base * 65536.0f + float(i);
                break;
            default:
                values[i] = base * 0.25f - 7.5f;
                break;
        }
    }
    if (type == ValueType::UInt8 && count > 1) values[1] = 255.0f;
    if (type == ValueType::Int8 && count > 1) values[1] = -128.0f;
    return values;
}

/// A 4 x 3 x 5 grid (no two dimensions alike, so a swapped axis shows).
inline RectilinearGrid sample_uniform_grid(ValueType type) {
    auto grid = RectilinearGrid::uniform({4, 3, 5}, {-1.5, 2.0, 0.25}, {0.5, 1.25, 2.0});
    grid.add_field("density", sample_values(type, grid.node_count()));
    return grid;
}

inline RectilinearGrid sample_rectilinear_grid(ValueType type) {
    RectilinearGrid grid({0.0, 0.1, 0.35, 1.0}, {-2.0, 3.0, 3.5}, {1.0, 1.5, 4.0, 4.25, 10.0});
    grid.add_field("density", sample_values(type, grid.node_count()));
    return grid;
}

inline std::filesystem::path temp_path(const std::string& name) {
    return test::test_folder("hexray_volume") / name;
}

inline void write_text(const std::filesystem::path& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
}

/// The same bits: NaN where the other has NaN, exact values elsewhere.
inline void expect_same_values(const std::vector<float>& expected, const std::vector<float>& actual) {
    ASSERT_EQ(expected.size(), actual.size());
    for (std::size_t i = 0; i < expected.size(); ++i) {
        if (std::isnan(expected[i])) {
            EXPECT_TRUE(std::isnan(actual[i])) << "node " << i;
        } else {
            EXPECT_EQ(expected[i], actual[i]) << "node " << i;
        }
    }
}

inline void expect_same_grid(const RectilinearGrid& expected, const RectilinearGrid& actual) {
    ASSERT_EQ(expected.dims(), actual.dims());
    for (int axis = 0; axis < 3; ++axis) {
        const auto& e = expected.planes(axis);
        const auto& a = actual.planes(axis);
        ASSERT_EQ(e.size(), a.size());
        for (std::size_t i = 0; i < e.size(); ++i) {
            EXPECT_NEAR(e[i], a[i], 1e-12 * (1.0 + std::abs(e[i]))) << "axis " << axis << " plane " << i;
        }
    }
    ASSERT_EQ(expected.field_names(), actual.field_names());
    EXPECT_EQ(expected.validity(), actual.validity());
    for (const auto& f : expected.fields()) {
        const auto& other = actual.field(f.name).values;
        for (std::size_t i = 0; i < f.values.size(); ++i) {
            if (expected.is_valid(i)) {
                EXPECT_EQ(f.values[i], other[i]) << f.name << " node " << i;
            }
        }
    }
}

/// Runs `f`, which must throw InputError whose message holds every fragment.
template <typename F>
void expect_input_error(F&& f, const std::vector<std::string>& fragments) {
    try {
        f();
        ADD_FAILURE() << "no InputError was thrown";
    } catch (const InputError& e) {
        const std::string message = e.what();
        for (const auto& fragment : fragments) {
            EXPECT_NE(message.find(fragment), std::string::npos)
                << "message \"" << message << "\" lacks \"" << fragment << "\"";
        }
    }
}

}  // namespace hexray::testing
