#pragma once
// The DataArray type names of VTK XML files, shared by its reader and writer.

#include <optional>
#include <string_view>

#include "io/volume/value_codec.h"

namespace hexray {

struct VtkXmlTypeName {
    std::string_view name;
    ValueType type;
};

inline constexpr VtkXmlTypeName kVtkXmlTypeNames[] = {
    {"UInt8", ValueType::UInt8},     {"Int8", ValueType::Int8},       {"UInt16", ValueType::UInt16},
    {"Int16", ValueType::Int16},     {"Int32", ValueType::Int32},     {"UInt32", ValueType::UInt32},
    {"Float32", ValueType::Float32}, {"Float64", ValueType::Float64},
};

inline std::optional<ValueType> vtk_xml_value_type(std::string_view name) {
    for (const auto& entry : kVtkXmlTypeNames) {
        if (entry.name == name) return entry.type;
    }
    return std::nullopt;
}

inline std::string_view vtk_xml_type_name(ValueType type) {
    for (const auto& entry : kVtkXmlTypeNames) {
        if (entry.type == type) return entry.name;
    }
    return "Float32";
}

}  // namespace hexray
