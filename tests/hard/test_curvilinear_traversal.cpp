// Hard cases for the curvilinear traversal (R §3.3): every ray through a grid
// whose outer faces are planar must spend exactly the box's thickness in its
// cells — through interior vertices where 8 cells meet, along interior edges
// and in the planes of interior faces — whichever strategy finds the cells.
//
// Found bug (2026-12-16): a ray crossing a cell through an edge or vertex,
// over no length, leaves it through another triangle than it entered by;
// that exit's depth, computed from other corners, rounded 2 ulps short of
// the entry's, the walk took it for no exit at all and stopped there, and
// the rest of the ray was lost (up to 93% of a pixel's opacity).

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "grid/curvilinear_generators.h"
#include "primitives/curvilinear_volume.h"
#include "scanline/frame.h"
#include "support/curvilinear_scenes.h"

namespace hexray {
namespace {

using namespace test;

constexpr Interpolation kInterpolations[] = {Interpolation::nearest, Interpolation::trilinear,
                                             Interpolation::inverse_distance, Interpolation::isoparametric};
constexpr CellStrategy kStrategies[] = {CellStrategy::scanline, CellStrategy::walk};

// The lattice map of a unit box of n³ nodes, spacing 1/(n − 1): the
// identity, or a shear whose coefficients keep every node's coordinates
// exact binary fractions, so the grid's vertices, edges and faces are exactly
// where the lattice says.
glm::dvec3 lattice_map(const glm::dvec3& u, bool sheared) {
    return sheared ? glm::dvec3(u.x + 0.5 * u.y + 0.25 * u.z, u.y + 0.25 * u.z, u.z) : u;
}

std::shared_ptr<CurvilinearGrid> lattice_box(std::size_t n, bool sheared) {
    std::vector<glm::dvec3> points;
    const double h = 1.0 / static_cast<double>(n - 1);
    for (std::size_t k = 0; k < n; ++k)
        for (std::size_t j = 0; j < n; ++j)
            for (std::size_t i = 0; i < n; ++i)
                points.push_back(lattice_map(glm::dvec3(i, j, k) * h, sheared));
    auto grid = std::make_shared<CurvilinearGrid>(GridDims{n, n, n}, std::move(points));
    grid->add_field("value", std::vector<float>(grid->node_count(), 0.5f));
    return grid;
}

// The ray parameters where o + s·d lies in the box [lo, hi]³: [s0, s1], empty when s0 ≥ s1.
std::pair<double, double> slab(const glm::dvec3& o, const glm::dvec3& d, double lo, double hi) {
    double s0 = -std::numeric_limits<double>::infinity(), s1 = std::numeric_limits<double>::infinity();
    for (int a = 0; a < 3; ++a) {
        if (d[a] == 0.0) {
            if (o[a] < lo || o[a] > hi) return {0.0, 0.0};
            continue;
        }
        double u = (lo - o[a]) / d[a], v = (hi - o[a]) / d[a];
        if (u > v) std::swap(u, v);
        s0 = std::max(s0, u);
        s1 = std::min(s1, v);
    }
    return {s0, s1};
}

// The summed lengths of the list's spans; every entry must be closed.
double spans_length(const IntersectionList& list) {
    double sum = 0.0;
    int open = 0;
    for (const Intersection& e : list.entries()) {
        if (e.kind == IntersectionKind::volume_entry) {
            sum -= e.t;
            ++open;
        } else if (e.kind == IntersectionKind::volume_exit) {
            sum += e.t;
            --open;
        }
    }
    EXPECT_EQ(open, 0);
    return sum;
}

// Every element of the volume, as the candidates of a ray: what a footprint
// can only narrow.
std::vector<ElementId> every_element(CurvilinearVolume& volume) {
    CameraSettings far;
    far.eye = {0.5, 0.5, 50.0};
    far.look_at = {0.5, 0.5, 0.5};
    std::vector<ElementId> all(volume.prepare(Camera(far, 8, 8)).size());
    std::iota(all.begin(), all.end(), ElementId{0});
    return all;
}

// Directions with small integer components (in the lattice's own
// coordinates), so a ray through a vertex runs exactly along edges, through
// further vertices or in face planes.
const std::vector<glm::dvec3>& lattice_directions() {
    static const std::vector<glm::dvec3> d{{0, 0, 1}, {1, 1, 1},  {1, 2, 3},  {0, 1, 1},  {1, 1, 0},  {1, 0, 2},
                                           {2, 1, 0}, {-1, 1, 1}, {1, -2, 1}, {3, 1, -2}, {0, 0, 4},  {0, -1, 4},
                                           {0, 4, 0}, {1, 2, 4},  {4, 0, 1},  {-2, 0, 4}, {0, 2, -4}, {2, -4, 4}};
    return d;
}

// Whether a ray along `d` is moved into its triangle-test frame without
// rounding (ray_triangle.h: each component over the largest, an exact binary
// fraction), so that grid vertices, edges and faces stay exactly on it; then
// a ray in a face's plane sees the face exactly edge-on.
bool exact_in_ray_frame(const glm::dvec3& d) {
    const glm::dvec3 a = glm::abs(d);
    const int kz = a.x > a.y ? (a.x > a.z ? 0 : 2) : (a.y > a.z ? 1 : 2);
    for (int axis = 0; axis < 3; ++axis) {
        const double ratio = d[axis] / d[kz];
        if (ratio * d[kz] != d[axis] || std::ldexp(ratio, 20) != std::floor(std::ldexp(ratio, 20))) return false;
    }
    return true;
}

// Rays through every interior vertex of a 4³-cell lattice box, along every
// lattice direction, and moved from the vertex along one axis (along an
// edge) or two (in a face plane): the spans must add up to the box's
// thickness. The scanline strategy intersects each cell on its own, so a
// depth that rounds differently in two cells shows; it is held to the rays
// whose frame is exact. The walk chains its spans and is held to every ray.
TEST(CurvilinearTraversal, SpansThroughInteriorVerticesEdgesAndFacesAddUpToTheThickness) {
    const std::size_t n = 5;
    const double h = 0.25;
    const glm::dvec3 offsets[] = {{0, 0, 0}, {0.5, 0, 0}, {0, 0.5, 0}, {0, 0, 0.5}, {0.5, 0.25, 0}, {0, 0.25, 0.5}};
    for (bool sheared : {false, true}) {
        auto grid = lattice_box(n, sheared);
        for (CellStrategy strategy : kStrategies)
            for (Interpolation method : kInterpolations) {
                CurvilinearVolume volume(grid, settings(strategy, method), constant_style(0.5));
                const auto candidates = every_element(volume);
                int wrong = 0, rays = 0;
                for (const glm::dvec3& direction : lattice_directions())
                    for (double sense : {1.0, -1.0}) {
                        const glm::dvec3 d = sense * direction;
                        const glm::dvec3 world = lattice_map(d, sheared);  // unnormalised: t is the lattice's own
                        if (strategy == CellStrategy::scanline && !exact_in_ray_frame(world)) continue;
                        for (const glm::dvec3& offset : offsets)
                            for (std::size_t k = 1; k + 1 < n; ++k)
                                for (std::size_t j = 1; j + 1 < n; ++j)
                                    for (std::size_t i = 1; i + 1 < n; ++i) {
                                        const glm::dvec3 through = (glm::dvec3(i, j, k) + offset) * h;
                                        const auto [s0, s1] = slab(through, d, 0.0, 1.0);
                                        Ray ray;
                                        ray.direction = world;
                                        ray.origin = lattice_map(through - 4.0 * d, sheared);
                                        IntersectionList list;
                                        volume.intersect(ray, candidates, 0, list);
                                        ++rays;
                                        const double length = spans_length(list), thickness = s1 - s0;
                                        if (std::abs(length - thickness) > 1e-9 * thickness && ++wrong <= 3)
                                            ADD_FAILURE() << (sheared ? "sheared" : "unit") << " lattice, strategy "
                                                          << static_cast<int>(strategy) << ": through " << through.x
                                                          << "," << through.y << "," << through.z << " along " << d.x
                                                          << "," << d.y << "," << d.z << ": spans " << length
                                                          << ", thickness " << thickness;
                                    }
                    }
                EXPECT_EQ(wrong, 0) << "of " << rays << " rays, strategy " << static_cast<int>(strategy)
                                    << ", interpolation " << static_cast<int>(method) << (sheared ? ", sheared" : "");
            }
    }
}

TEST(CurvilinearTraversal, RaysAimedAtTheWarpedBoxsInteriorVerticesCrossItsWholeThickness) {
    // The generator's warped box keeps its six faces planar ([−1, 1]³) while
    // its interior vertices move; each ray is aimed at one of them.
    auto generated = make_curvilinear({"warped_box", GridDims{9, 9, 9}});
    auto grid = std::make_shared<CurvilinearGrid>(std::move(generated.grid));
    for (CellStrategy strategy : kStrategies) {
        CurvilinearVolume volume(grid, settings(strategy), constant_style(0.5));
        const auto candidates = every_element(volume);
        int wrong = 0, rays = 0;
        for (std::size_t k = 1; k + 1 < 9; ++k)
            for (std::size_t j = 1; j + 1 < 9; ++j)
                for (std::size_t i = 1; i + 1 < 9; ++i)
                    for (const glm::dvec3& direction : lattice_directions()) {
                        const glm::dvec3 vertex = grid->point(grid->node_index(i, j, k));
                        Ray ray;
                        ray.direction = glm::normalize(direction);
                        ray.origin = vertex - 10.0 * ray.direction;
                        const auto [s0, s1] = slab(ray.origin, ray.direction, -1.0, 1.0);
                        IntersectionList list;
                        volume.intersect(ray, candidates, 0, list);
                        ++rays;
                        if (std::abs(spans_length(list) - (s1 - s0)) > 1e-9 * (s1 - s0)) ++wrong;
                    }
        EXPECT_EQ(wrong, 0) << "of " << rays << " rays, strategy " << static_cast<int>(strategy);
    }
}

// What a pixel's alpha must be behind `thickness` of a field whose every
// value has opacity α per unit length (the README's transfer functions).
double slab_alpha(double alpha, double thickness) { return 1.0 - std::pow(1.0 - alpha, thickness); }

// The spans are exact to ~1e-15 here, but an Image keeps single-precision
// channels: alpha is held to two of their ulps (a lost cell costs 1e-2 or more).
constexpr double kAlphaTolerance = 1e-7;

TEST(CurvilinearTraversal, PixelsThroughInteriorVerticesGatherTheWholeThickness) {
    // The sheared lattice seen down −z: pixel centres every 1/16 land
    // exactly on every vertex's column (vertex (i, j, k) sits at x =
    // (4i + 2j + k)/16, y = (4j + k)/16), so the rays pass through interior
    // vertices, cross edges and run in face planes. The thickness of the
    // sheared box along z at (x, y) is computed in lattice coordinates.
    const double alpha = 0.3;
    const int size = 32;
    auto grid = lattice_box(5, true);
    for (CellStrategy strategy : kStrategies)
        for (Interpolation method : kInterpolations) {
            Scene s = orthographic_down_z(size, 2.0);
            s.camera.eye = {1.0 + 1.0 / 32, 0.5 + 1.0 / 32, 5.0};  // pixel centres on multiples of 1/16
            s.camera.look_at = s.camera.eye - glm::dvec3(0.0, 0.0, 5.0);
            s.objects.push_back(std::make_unique<CurvilinearVolume>(grid, settings(strategy, method), constant_style(alpha)));
            const Camera camera(s.camera, size, size);
            const Image image = render(s);
            int wrong = 0;
            for (int y = 0; y < size; ++y)
                for (int x = 0; x < size; ++x) {
                    const Ray ray = camera.ray_through(x + 0.5, y + 0.5);
                    // Lattice coordinates of the ray: invert the shear.
                    const glm::dvec3 o = ray.origin;
                    const glm::dvec3 lattice_origin(o.x - 0.5 * o.y + 0.125 * o.z - 0.25 * o.z, o.y - 0.25 * o.z, o.z);
                    const glm::dvec3 lattice_direction(0.125, 0.25, -1.0);
                    const auto [s0, s1] = slab(lattice_origin, lattice_direction, 0.0, 1.0);
                    const double thickness = std::max(0.0, s1 - s0);  // |direction| along z is 1 world unit per s
                    if (std::abs(image.at(x, y).w - slab_alpha(alpha, thickness)) > kAlphaTolerance && ++wrong <= 3)
                        ADD_FAILURE() << "pixel " << x << "," << y << ": alpha " << image.at(x, y).w << ", expected "
                                      << slab_alpha(alpha, thickness);
                }
            EXPECT_EQ(wrong, 0) << "strategy " << static_cast<int>(strategy) << ", interpolation "
                                << static_cast<int>(method);
        }
}

TEST(CurvilinearTraversal, APixelAimedAtAnyInteriorVertexOfTheWarpedBoxGathersItsWholeThickness) {
    // A one-pixel orthographic frame looking down −z from above each
    // interior vertex: the pixel's ray leaves the eye itself, so it passes
    // exactly through the vertex where 8 warped (non-convex) cells meet.
    const double alpha = 0.3;
    auto generated = make_curvilinear({"warped_box", GridDims{9, 9, 9}});
    auto grid = std::make_shared<CurvilinearGrid>(std::move(generated.grid));
    grid->add_field("constant", std::vector<float>(grid->node_count(), 0.5f));
    for (CellStrategy strategy : kStrategies)
        for (Interpolation method : kInterpolations) {
            CurvilinearVolumeSettings volume = settings(strategy, method);
            volume.field = "constant";
            int wrong = 0;
            for (std::size_t k = 1; k + 1 < 9; ++k)
                for (std::size_t j = 1; j + 1 < 9; ++j)
                    for (std::size_t i = 1; i + 1 < 9; ++i) {
                        const glm::dvec3 vertex = grid->point(grid->node_index(i, j, k));
                        Scene s = orthographic_down_z(1, 0.1);
                        s.camera.eye = {vertex.x, vertex.y, 5.0};
                        s.camera.look_at = {vertex.x, vertex.y, 0.0};
                        s.objects.push_back(std::make_unique<CurvilinearVolume>(grid, volume, constant_style(alpha)));
                        if (std::abs(render(s).at(0, 0).w - slab_alpha(alpha, 2.0)) > kAlphaTolerance) ++wrong;
                    }
            EXPECT_EQ(wrong, 0) << "of 343 vertices, strategy " << static_cast<int>(strategy) << ", interpolation "
                                << static_cast<int>(method);
        }
}

}  // namespace
}  // namespace hexray
