#pragma once
// Built-in shapes, centred on the origin in object space; a transform places them.

#include "core/mesh_data.h"

namespace hexray {

/// An axis-aligned box of the given edge lengths, flat-shaded (24 vertices).
MeshData make_box(const glm::dvec3& size);
/// A UV sphere: `segments` around the y axis, segments/2 rings from pole to pole.
MeshData make_sphere(double radius, int segments);
/// A square of side lengths size.x (along x) and size.y (along z) in the
/// plane y = 0, facing +y.
MeshData make_plane(const glm::dvec2& size);
/// A capped cylinder along y from -height/2 to +height/2.
MeshData make_cylinder(double radius, double height, int segments);

}  // namespace hexray
