#pragma once
// How a volume's stretch of ray is turned into colour and opacity: the one
// home of the `integration` scene key's values and its default.
//
//  - preintegrated: each segment between consecutive breakpoints (the ray's
//    shared sample positions and the volume's element faces) is composited
//    exactly from the values at its ends and its length, for a field linear
//    along it (composite/segment_integral.h); the default;
//  - sampled: one sample per shared position, standing for the stretch of
//    ray nearest to it (step-corrected opacity), kept for comparison.

#include <optional>
#include <string_view>

namespace hexray {

enum class Integration { preintegrated, sampled };

inline constexpr std::string_view kIntegrationKey = "integration";
inline constexpr Integration kDefaultIntegration = Integration::preintegrated;
/// The values the key takes, for messages: "\"preintegrated\" or \"sampled\"".
inline constexpr std::string_view kIntegrationChoices = "\"preintegrated\" or \"sampled\"";

inline std::optional<Integration> parse_integration(std::string_view name) {
    if (name == "preintegrated") return Integration::preintegrated;
    if (name == "sampled") return Integration::sampled;
    return std::nullopt;
}

}  // namespace hexray
