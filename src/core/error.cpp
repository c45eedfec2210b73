#include "core/error.h"

namespace hexray {

std::string SourceLocation::to_string() const {
    // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on ":" + string.
    std::string s = file.string();
    if (line) {
        s.append(":").append(std::to_string(*line));
        if (column) s.append(":").append(std::to_string(*column));
    } else if (byte_offset) {
        s.append(": byte ").append(std::to_string(*byte_offset));
    }
    return s;
}

namespace {
std::string format_message(const SourceLocation& where, const std::string& what,
                           const std::string& expected) {
    std::string s = where.to_string() + ": " + what;
    if (!expected.empty()) s += " (expected " + expected + ")";
    return s;
}
}  // namespace

InputError::InputError(const SourceLocation& where, const std::string& what,
                       const std::string& expected)
    : std::runtime_error(format_message(where, what, expected)), where_(where) {}

InputError::InputError(const std::string& message) : std::runtime_error(message) {}

}  // namespace hexray
