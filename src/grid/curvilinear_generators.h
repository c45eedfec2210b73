#pragma once
// Curvilinear grids hexray makes itself, with fields known in closed form:
// M's fabricated validation data (§5.4, eqs. 5–13), a CFD-like O-grid and a
// warped box. `hexray generate` writes them as PLOT3D files, scenes use them
// as `source = "generate:NAME"` so they render on a fresh clone, and tests
// and benchmarks measure interpolation error against
// curvilinear_analytic_value, which is the truth at any point in space (it
// does not depend on the dims the grid was made with).
//
// Every grid is right-handed in (i, j, k): every corner tetrahedron of every
// cell has positive orientation, except the cells spherical_shells collapses
// on purpose at its poles. Angular seams repeat their first node bit for bit,
// so the two sides of a seam share exactly the same face.
//
//   spherical_shells   M's eqs. 5–9: x = r cos θ sin φ, y = r sin θ sin φ,
//                      z = r cos φ with θ the azimuth in [0, 2π] and φ the
//                      polar angle in [0, π] (M's names; physics swaps them).
//                      i runs along φ (pole to pole), j along θ, k along r =
//                      1, 2, …, nk ("increased by units of one starting at
//                      one"). The nodes at φ = 0 and φ = π lie exactly on the
//                      z axis, so cells with i = 0 or i = ni − 2 are collapsed
//                      (an edge of length zero): the hard case at the poles.
//                      value = r, constant on each shell; the field is |p|.
//   cylindrical_shells M's eqs. 10–13: x = r cos θ, y = r sin θ, z = z. i runs
//                      along θ, j along z in [−nk, nk], k along r = 1, …, nk.
//                      value = r; the field is sqrt(x² + y²).
//   truncated_cones    as cylindrical_shells, but the radius of shell s falls
//                      linearly with z: r = s − z/2, z in [−nk, 3/2] (shell 1
//                      keeps radius 1/4 at the top). value = s; the field is
//                      sqrt(x² + y²) + z/2.
//   o_grid_cylinder    an O-grid around a cylinder of radius 1/2 on the z
//                      axis out to radius 5, spanning z in [−1, 1]. i runs
//                      clockwise round the cylinder (seen from +z), j outwards
//                      from the wall with geometric clustering (the wall
//                      spacing is the smallest, as in a viscous CFD grid), k
//                      along the span. It carries inviscid potential flow at
//                      free-stream Mach 0.3 and angle of attack 5° with
//                      density and pressure from the isentropic relations
//                      (γ = 1.4, R = 1; ρ∞ = 1 and a∞ = 1), also as a PLOT3D
//                      FlowSolution. value = the local Mach number; the field
//                      is NaN inside the cylinder, where there is no flow.
//   warped_box         [−1, 1]³ with every node displaced by smooth sines that
//                      vanish normal to each outer face, so the six faces stay
//                      exactly planar while nodes slide within them.
//                      value = x + 2y + 3z, which trilinear and isoparametric
//                      interpolation must reproduce.

#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "grid/curvilinear_grid.h"
#include "grid/flow_solution.h"

namespace hexray {

struct CurvilinearRequest {
    std::string name;              // one of curvilinear_generator_names()
    std::optional<GridDims> dims;  // nullopt: the generator's default_dims
};

struct GeneratedCurvilinear {
    CurvilinearGrid grid;                  // carries the float field "value"
    std::optional<FlowSolution> solution;  // o_grid_cylinder only
};

/// What a generator makes, for listings, messages and callers that size a view.
struct CurvilinearGeneratorInfo {
    std::string_view name;
    std::string_view axes;  // what i, j and k run along
    GridDims default_dims;
    GridDims min_dims;  // fewer nodes would collapse or invert cells
    bool has_solution;
};

/// The o_grid_cylinder's fixed geometry and free stream (see above).
struct OGridCylinderSpec {
    static constexpr double wall_radius = 0.5;
    static constexpr double outer_radius = 5.0;
    static constexpr double half_span = 1.0;
    /// Radial nodes follow r = a + (b − a)(e^{βt} − 1)/(e^β − 1), t = j/(nj − 1).
    static constexpr double clustering = 4.0;
    static constexpr double mach = 0.3;
    static constexpr double alpha_degrees = 5.0;
    static constexpr double reynolds = 1.0e5;
    static constexpr double time = 0.0;
    static constexpr double gamma = 1.4;
};

/// The warped box's displacement amplitude, small enough that the map from
/// the uniform lattice stays one-to-one (its Jacobian is diagonally dominant).
inline constexpr double kWarpedBoxAmplitude = 0.1;

/// At most this many nodes per generated grid (about 1.6 GB of positions).
inline constexpr std::size_t kMaxGeneratedNodes = std::size_t{1} << 26;

const std::vector<CurvilinearGeneratorInfo>& curvilinear_generators();
std::vector<std::string> curvilinear_generator_names();
/// Throws std::invalid_argument for an unknown name (listing the known ones).
const CurvilinearGeneratorInfo& curvilinear_generator(std::string_view name);

/// Throws std::invalid_argument for an unknown name (the message lists the
/// known ones), dims below the generator's min_dims, or more than
/// kMaxGeneratedNodes nodes.
GeneratedCurvilinear make_curvilinear(const CurvilinearRequest& request);

/// The exact field at p. Throws std::invalid_argument for an unknown name.
double curvilinear_analytic_value(std::string_view name, const glm::dvec3& p);

}  // namespace hexray
