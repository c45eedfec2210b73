#pragma once
// Volumes hexray makes itself: fields known in closed form, sampled on a
// rectilinear grid. Shipped scenes render from them without data files
// (`source = "generate:NAME"`), and tests and benchmarks measure interpolation
// and rendering error against the exact field (M's validation data: fabricated
// concentric spheres, cylinders and cones; plus classic test signals).
//
// Every field is defined in world coordinates, independent of the box it is
// sampled in, so analytic_value(name, p) is the truth at any point p. They are
// meant for the box [-1, 1]³, where each shows its features:
//
//   constant           1 everywhere (Beer–Lambert slabs).
//   linear             x + 2y + 3z (trilinear interpolation reproduces it exactly).
//   sphere_distance    |p|, the distance to the origin.
//   cylinder_distance  sqrt(x² + z²), the distance to the y axis.
//   cone               sqrt(x² + z²) + y/2: the level set v = c is a cone about
//                      the y axis with its apex at (0, 2c, 0), opening towards
//                      −y with radius growing by 1/2 per unit of y; c = 0.5 has
//                      its apex at the top of the box and radius 1 at the bottom.
//   concentric_shells  M's concentric spheres: u = 4|p|, v = u + sin(2πu)/(2π).
//                      v rises monotonically with the radius, equals k exactly
//                      on the sphere of radius k/4 (shells 1, 2, 3, 4 at radii
//                      0.25, 0.5, 0.75, 1), is steepest there (gradient 8) and
//                      flattens to a plateau halfway between shells, so a shell
//                      transfer function around the value k picks out one
//                      crisp sphere.
//   marschner_lobb     Marschner and Lobb's (1994) test signal with α = 0.25,
//                      f_M = 6, in [0, 1] on [-1, 1]³; hard to reconstruct.
//   gaussian_blobs     a sum of four Gaussian bumps of different heights and
//                      widths: a smooth field that makes a pleasant demo.

#include <glm/glm.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "grid/rectilinear_grid.h"

namespace hexray {

struct AnalyticVolumeRequest {
    std::string name;  // one of analytic_volume_names()
    GridDims dims{64, 64, 64};
    glm::dvec3 min{-1.0}, max{1.0};  // the box the nodes span: the first and last planes
    /// Variable plane spacing, denser near the centre of the box (half the even
    /// step there, twice it at the faces), to exercise rectilinear grids whose
    /// planes are uneven.
    bool stretched = false;
};

/// The field sampled at every node as the float field "value"; all nodes valid.
/// Throws std::invalid_argument for an unknown name (the message lists the
/// known ones), a dimension below 2, or a box that is not finite with
/// min < max on every axis.
RectilinearGrid make_analytic_volume(const AnalyticVolumeRequest& request);

/// The names make_analytic_volume and analytic_value accept.
std::vector<std::string> analytic_volume_names();

/// The exact field at p. Throws std::invalid_argument for an unknown name.
double analytic_value(std::string_view name, const glm::dvec3& p);

}  // namespace hexray
