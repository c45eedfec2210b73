#include "primitives/volume_primitive.h"

namespace hexray {

VolumePrimitive::VolumePrimitive(VolumeStyle style, bool has_color_field, double gradient_step)
    : VolumeSource(std::move(style), has_color_field), gradient_step_(gradient_step) {}

}  // namespace hexray
