#include "composite/volume_source.h"

#include <atomic>

namespace hexray {

VolumeSource::VolumeSource(VolumeStyle style, bool has_color_field)
    : style_(std::move(style)), has_color_field_(has_color_field) {
    static std::atomic<std::uint64_t> made{0};
    group_ = ++made;  // a group of its own until told otherwise
}

}  // namespace hexray
