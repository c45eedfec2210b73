#include "resample/splat_grid.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <stdexcept>
#include <type_traits>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

namespace hexray {
namespace {

/// Plane indices [begin, end).
struct Span {
    std::size_t begin = 0, end = 0;
};

// One axis of the output: which planes lie in [lo, hi]. Evenly spaced axes
// (the constant spacing) guess by arithmetic and correct the guess against
// the planes themselves, so the answer is exactly a binary search's.
class PlaneAxis {
public:
    explicit PlaneAxis(const std::vector<double>& planes) : planes_(planes) {
        const std::size_t n = planes.size();
        if (n < 2) return;
        const double step = (planes.back() - planes.front()) / static_cast<double>(n - 1);
        uniform_ = step > 0.0;
        for (std::size_t p = 0; p < n && uniform_; ++p)
            uniform_ = std::abs(planes[p] - (planes.front() + static_cast<double>(p) * step)) <= 1e-6 * step;
        inverse_step_ = uniform_ ? 1.0 / step : 0.0;
        planes_count_ = static_cast<double>(n);
    }

    Span within(double lo, double hi) const {
        const std::size_t n = planes_.size();
        if (!uniform_) {
            const auto b = std::lower_bound(planes_.begin(), planes_.end(), lo);
            const auto e = std::upper_bound(b, planes_.end(), hi);
            return {static_cast<std::size_t>(b - planes_.begin()), static_cast<std::size_t>(e - planes_.begin())};
        }
        std::size_t b = guess(lo);
        while (b > 0 && planes_[b - 1] >= lo) --b;
        while (b < n && planes_[b] < lo) ++b;
        std::size_t e = std::max(b, guess(hi));
        while (e > b && planes_[e - 1] > hi) --e;
        while (e < n && planes_[e] <= hi) ++e;
        return {b, e};
    }

    /// The cell holding c, as the plane below it: planes[c0] ≤ c < planes[c0 + 1];
    /// the last cell for c on the last plane; nullopt outside. An axis of one
    /// plane has the one "cell" 0, for c on that plane only.
    std::optional<std::size_t> cell(double c) const {
        const std::size_t n = planes_.size();
        if (!(c >= planes_.front() && c <= planes_.back())) return std::nullopt;
        if (n == 1) return 0;
        std::size_t c0 = 0;
        if (uniform_) {
            // The plane at or below c by arithmetic, then corrected against
            // the planes: upper_bound's answer, without its ~log2(n) steps.
            c0 = std::min(guess(c), n - 1);
            while (c0 > 0 && planes_[c0] > c) --c0;
            while (c0 + 1 < n && planes_[c0 + 1] <= c) ++c0;
        } else {
            const auto above = std::upper_bound(planes_.begin(), planes_.end(), c);
            c0 = static_cast<std::size_t>(above - planes_.begin()) - 1;
        }
        return std::min(c0, n - 2);
    }

    std::size_t size() const { return planes_.size(); }
    double operator[](std::size_t p) const { return planes_[p]; }

private:
    // ⌊(c − first)/step⌋ + 1 clamped to [0, n]: ⌈·⌉ but where the quotient
    // is a whole number, and only a guess that within()'s loops correct.
    // Through a signed integer: with x86-64's baseline SSE2, std::ceil and a
    // double → size_t conversion are each a branchy sequence of ~10
    // instructions, and the guesses were a quarter of a splat's.
    std::size_t guess(double c) const {
        const double g = (c - planes_.front()) * inverse_step_;
        if (!(g > 0.0)) return 0;
        if (g >= planes_count_) return planes_.size();
        return static_cast<std::size_t>(static_cast<std::int64_t>(g)) + 1;  // g in (0, n): truncation is the floor
    }

    const std::vector<double>& planes_;
    bool uniform_ = false;
    double inverse_step_ = 0.0;
    double planes_count_ = 0.0;  // n, converted once: size_t → double is another branchy sequence
};

struct Axes {
    PlaneAxis x, y, z;
};

// Widening a footprint's bounds by this much keeps every node the exact
// test d² ≤ r² admits, whatever the square roots of the bounds round to.
constexpr double kWiden = 1.0 + 1e-9;

double point_radius(const SplatPoints& points, const SplatSettings& s, std::size_t p) {
    return points.radii.empty() ? s.radius : points.radii[p];
}

// Finite position, value and radius, r ≥ 0. x − x is 0 for a finite x and
// NaN otherwise, so one comparison tests all five (std::isfinite is a
// compare and a branch each, and this runs for every point).
bool usable(const SplatPoints& points, std::size_t p, double r) {
    const glm::dvec3& q = points.positions[p];
    const double v = points.values[p];
    const double zero_if_finite = ((q.x - q.x) + (q.y - q.y)) + ((q.z - q.z) + (v - v)) + (r - r);
    return zero_if_finite == 0.0 && r >= 0.0;
}

// The z-planes point p touches: within r for the A-buffer, its cell's two
// for the Z-buffer. Empty for a point that reaches no node.
Span z_footprint(const SplatPoints& points, const SplatSettings& s, const Axes& axes, std::size_t p) {
    const double r = point_radius(points, s, p);
    if (!usable(points, p, r)) return {};
    const glm::dvec3& q = points.positions[p];
    if (s.filter != SplatFilter::zbuffer) return axes.z.within(q.z - r * kWiden, q.z + r * kWiden);
    const auto ci = axes.x.cell(q.x), cj = axes.y.cell(q.y), ck = axes.z.cell(q.z);
    if (!ci || !cj || !ck) return {};
    return {*ck, std::min(*ck + 2, axes.z.size())};
}

// A point as the planes' loops read it. The points are stored in the order
// of the first plane they touch, so the points of one plane lie together in
// memory and its loop streams through them; in input order (a random cloud:
// one cache miss a point) the misses took most of the splat loop's time.
struct PackedPoint {
    glm::dvec3 q;
    float value = 0.0F;

    glm::dvec3 position() const { return q; }
};

// The same in half the memory, where every position is a float exactly (a
// float PLY cloud, a float PLOT3D grid): converted back to double on each
// read, the same numbers, so the same arithmetic and bits. A million
// points' 16 MB fewer fresh pages, and half the bytes each plane streams.
struct FloatPackedPoint {
    float x = 0.0F, y = 0.0F, z = 0.0F;
    float value = 0.0F;

    glm::dvec3 position() const { return {x, y, z}; }
};

bool is_a_float(double c) { return static_cast<double>(static_cast<float>(c)) == c; }

// Plane k's points are packed[members[first[k] .. first[k + 1])], listed in
// input order (the order of the sums and of the Z-buffer's ties). With
// --adaptive-radius each packed point's radius is in radii, in the same
// order; otherwise every point's is `radius`.
template <class Point>
struct FiledPoints {
    std::vector<Point> packed;
    std::vector<double> radii;
    double radius = 0.0;
    std::vector<std::size_t> first;
    std::vector<std::uint32_t> members;

    double radius_of(std::uint32_t at) const { return radii.empty() ? radius : radii[at]; }
};

// The filing runs in fixed chunks of input order, two passes each: count
// every chunk's points per plane, then (where the prefix sums over planes
// and chunks put them) copy and list them. The chunks do not depend on the
// thread count, so neither does anything filed: the same arrays as one
// serial pass. At most 256 chunks, so the counts stay small beside the
// points.
struct FilingChunks {
    std::size_t points = 0, size = 0, count = 0;
    explicit FilingChunks(std::size_t n)
        : points(n), size(std::max<std::size_t>(std::size_t{1} << 15, (n + 255) / 256)), count((n + size - 1) / size) {}

    template <class PerChunk>
    void for_each(PerChunk&& per_chunk) const {
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, count, 1), [&](const tbb::blocked_range<std::size_t>& range) {
            for (std::size_t c = range.begin(); c < range.end(); ++c)
                per_chunk(c, c * size, std::min(points, (c + 1) * size));
        });
    }
};

/// A Span of z-planes kept per input point, in half the memory.
struct Footprint {
    std::uint32_t begin = 0, end = 0;
};

// The filing's first pass: per chunk and plane, the points whose first
// plane it is (`starts`) and the points touching it (`listed`), turned into
// where the chunk's first such point goes in packed and in members.
struct PlaneCounts {
    FilingChunks chunks;
    // Each point's z-planes, kept from the first pass for the second
    // (working them out again cost more, a sixth of a cloud's instructions,
    // than their 8 bytes a point of memory).
    std::vector<Footprint> footprints;
    std::vector<std::size_t> starts, listed;
    std::vector<std::size_t> first;  // FiledPoints::first
    std::size_t packed = 0;          // points that reach a plane
    bool float_positions = true;     // every such point's position a float exactly
};

PlaneCounts count_by_plane(const SplatPoints& points, const SplatSettings& s, const Axes& axes) {
    const std::size_t nz = axes.z.size();
    PlaneCounts counts{FilingChunks(points.size()), std::vector<Footprint>(points.size()), {}, {}, {}, 0, true};
    const std::size_t chunks = counts.chunks.count;
    counts.starts.assign(chunks * nz, 0);
    counts.listed.assign(chunks * nz, 0);
    std::vector<std::uint8_t> floats(chunks, 1);
    counts.chunks.for_each([&](std::size_t c, std::size_t begin, std::size_t end) {
        std::size_t* const start = counts.starts.data() + c * nz;
        std::size_t* const list = counts.listed.data() + c * nz;
        bool all_floats = true;
        for (std::size_t p = begin; p < end; ++p) {
            const Span span = z_footprint(points, s, axes, p);
            counts.footprints[p] = {static_cast<std::uint32_t>(span.begin), static_cast<std::uint32_t>(span.end)};
            if (span.begin == span.end) continue;
            const glm::dvec3& q = points.positions[p];
            all_floats = all_floats && is_a_float(q.x) && is_a_float(q.y) && is_a_float(q.z);
            ++start[span.begin];
            for (std::size_t k = span.begin; k < span.end; ++k) ++list[k];
        }
        floats[c] = all_floats ? 1 : 0;
    });
    counts.float_positions = std::all_of(floats.begin(), floats.end(), [](std::uint8_t f) { return f != 0; });
    counts.first.assign(nz + 1, 0);
    for (std::size_t k = 0; k < nz; ++k) {  // plane by plane, and within a plane chunk by chunk: input order
        counts.first[k + 1] = counts.first[k];
        for (std::size_t c = 0; c < chunks; ++c) {
            const std::size_t here = counts.starts[c * nz + k], touching = counts.listed[c * nz + k];
            counts.starts[c * nz + k] = counts.packed;
            counts.listed[c * nz + k] = counts.first[k + 1];
            counts.packed += here;
            counts.first[k + 1] += touching;
        }
    }
    return counts;
}

// The second pass: each point copied (as a Point) where the counts put it,
// and listed under every plane it touches.
template <class Point>
FiledPoints<Point> file_by_plane(const SplatPoints& points, const SplatSettings& s, const Axes& axes,
                                 PlaneCounts counts) {
    const std::size_t nz = axes.z.size();
    FiledPoints<Point> filed;
    filed.radius = s.radius;
    filed.first = std::move(counts.first);
    filed.packed.resize(counts.packed);
    if (!points.radii.empty()) filed.radii.resize(counts.packed);
    filed.members.resize(filed.first.back());
    counts.chunks.for_each([&](std::size_t c, std::size_t begin, std::size_t end) {
        std::size_t* const slot = counts.starts.data() + c * nz;
        std::size_t* const next = counts.listed.data() + c * nz;
        for (std::size_t p = begin; p < end; ++p) {
            const Footprint span = counts.footprints[p];
            if (span.begin == span.end) continue;
            const std::size_t at = slot[span.begin]++;
            const glm::dvec3& q = points.positions[p];
            if constexpr (std::is_same_v<Point, FloatPackedPoint>)
                filed.packed[at] = Point{static_cast<float>(q.x), static_cast<float>(q.y), static_cast<float>(q.z),
                                         points.values[p]};
            else
                filed.packed[at] = Point{q, points.values[p]};
            if (!points.radii.empty()) filed.radii[at] = points.radii[p];
            for (std::size_t k = span.begin; k < span.end; ++k) filed.members[next[k]++] = static_cast<std::uint32_t>(at);
        }
    });
    return filed;
}

// Per node of one output plane (x fastest): the A-buffer's Σ w·v and Σ w,
// or the Z-buffer's value and distance² of the point that assigned it. One
// plane's worth per thread, reused from plane to plane, so the sums never
// take a whole grid of doubles. Between planes every node holds its empty
// value; a plane's points touch only rows [rows.begin, rows.end), and only
// those are read and emptied again (a sparse splat: a few rows of a plane).
// The finished plane goes out in `values` and `valid` (NaN and 0 where
// empty, kept so between planes like the sums). A node's two sums lie
// side by side: the points of a plane come in input order, each at a
// random place, and one cache line a node, not two, is what they miss.
struct NodeSums {
    double sum = 0.0;     // Σ w·v, or the Z-buffer's value
    double weight = 0.0;  // Σ w, or the Z-buffer's distance²
};

struct Accumulator {
    std::vector<NodeSums> nodes;
    std::vector<float> values;
    std::vector<std::uint8_t> valid;
    Span rows{std::numeric_limits<std::size_t>::max(), 0};

    static double empty_weight(bool zbuffer) { return zbuffer ? std::numeric_limits<double>::infinity() : 0.0; }
    void prepare(std::size_t nodes, bool zbuffer) {
        if (this->nodes.size() == nodes) return;
        this->nodes.assign(nodes, NodeSums{0.0, empty_weight(zbuffer)});
        values.assign(nodes, std::numeric_limits<float>::quiet_NaN());
        valid.assign(nodes, 0);
    }
    void touch(Span r) {
        if (r.begin >= r.end) return;
        rows.begin = std::min(rows.begin, r.begin);
        rows.end = std::max(rows.end, r.end);
    }
};

// Calls visit(node, d2) for every node of plane k within r of point p
// (`node` counted within the plane); returns the rows it looked at.
template <class Visit>
Span for_nodes_within(const Axes& axes, std::size_t k, const glm::dvec3& q, double r, Visit&& visit) {
    const double r2 = r * r;
    const double dz = axes.z[k] - q.z;
    const double dz2 = dz * dz;
    if (dz2 > r2) return {};
    const double ry = std::sqrt(r2 - dz2) * kWiden;
    const Span js = axes.y.within(q.y - ry, q.y + ry);
    // One x-range for every row, the whole radius's: a footprint is a few
    // nodes wide, so testing d² at each costs less than a square root and a
    // search per row. The nodes visited, and their order, are the same.
    const Span is = axes.x.within(q.x - r * kWiden, q.x + r * kWiden);
    const std::size_t nx = axes.x.size();
    for (std::size_t j = js.begin; j < js.end; ++j) {
        const double dy = axes.y[j] - q.y;
        const double dyz2 = dy * dy + dz2;
        if (dyz2 > r2) continue;
        const std::size_t row = j * nx;
        for (std::size_t i = is.begin; i < is.end; ++i) {
            const double dx = axes.x[i] - q.x;
            const double d2 = dx * dx + dyz2;
            if (d2 <= r2) visit(row + i, d2);
        }
    }
    return js;
}

template <class Point>
void splat_plane_abuffer(const FiledPoints<Point>& points, const SplatSettings& s, const Axes& axes, std::size_t k,
                         std::span<const std::uint32_t> members, Accumulator& acc) {
    NodeSums* const sums = acc.nodes.data();
    if (s.filter == SplatFilter::gaussian) {
        // One radius for every point (no --adaptive-radius): its 2σ² once,
        // not a division a point.
        const double shared = gaussian_two_sigma_squared(points.radius, s.sigmas);
        for (const std::uint32_t p : members) {
            const Point& point = points.packed[p];
            const double v = point.value, r = points.radius_of(p);
            const double two_sigma2 = points.radii.empty() ? shared : gaussian_two_sigma_squared(r, s.sigmas);
            acc.touch(for_nodes_within(axes, k, point.position(), r, [&](std::size_t node, double d2) {
                const double w = gaussian_weight(d2, two_sigma2);
                sums[node].sum += w * v;
                sums[node].weight += w;
            }));
        }
        return;
    }
    for (const std::uint32_t p : members) {
        const Point& point = points.packed[p];
        const double v = point.value, r = points.radius_of(p);
        acc.touch(for_nodes_within(axes, k, point.position(), r, [&](std::size_t node, double d2) {
            const double w = density_weight(d2, r);
            sums[node].sum += w * v;
            sums[node].weight += w;
        }));
    }
}

template <class Point>
void splat_plane_zbuffer(const FiledPoints<Point>& points, const Axes& axes, std::size_t k,
                         std::span<const std::uint32_t> members, Accumulator& acc) {
    for (const std::uint32_t p : members) {
        const glm::dvec3 q = points.packed[p].position();
        const double r2 = points.radius_of(p) * points.radius_of(p);
        const std::size_t ci = *axes.x.cell(q.x), cj = *axes.y.cell(q.y);
        const double dz = axes.z[k] - q.z;
        acc.touch({cj, std::min(cj + 2, axes.y.size())});
        for (std::size_t j = cj; j < std::min(cj + 2, axes.y.size()); ++j)
            for (std::size_t i = ci; i < std::min(ci + 2, axes.x.size()); ++i) {
                const double dx = axes.x[i] - q.x, dy = axes.y[j] - q.y;
                const double d2 = dx * dx + (dy * dy + dz * dz);
                const std::size_t node = i + axes.x.size() * j;
                if (d2 <= r2 && d2 < acc.nodes[node].weight) {
                    acc.nodes[node].weight = d2;
                    acc.nodes[node].sum = points.packed[p].value;
                }
            }
    }
}

// The plane's nodes from its sums into acc.values and acc.valid: Σ w·v / Σ w
// rounded to float once, the Z-buffer's value, or (as they start) NaN and
// validity 0 where nothing reached the node; the sums emptied for the next
// plane. With `weights` (the plane's), every node's weight is written.
// Returns the nodes filled.
std::size_t finish_plane(Accumulator& acc, SplatFilter filter, std::size_t nx, double* weights) {
    const bool zbuffer = filter == SplatFilter::zbuffer;
    const double empty = Accumulator::empty_weight(zbuffer);
    if (weights) acc.touch({0, acc.nodes.size() / nx});
    std::size_t filled = 0;
    for (std::size_t n = acc.rows.begin * nx; n < acc.rows.end * nx; ++n) {
        const double w = acc.nodes[n].weight, sum = acc.nodes[n].sum;
        acc.nodes[n] = NodeSums{0.0, empty};
        if (weights) weights[n] = zbuffer ? std::sqrt(w) : w;
        const bool reached = zbuffer ? w != std::numeric_limits<double>::infinity() : w > 0.0;
        if (!reached) continue;
        acc.values[n] = static_cast<float>(zbuffer ? sum : sum / w);
        acc.valid[n] = 1;
        ++filled;
    }
    return filled;
}

// After the plane went out: its rows empty again for the next.
void clear_plane(Accumulator& acc, std::size_t nx) {
    if (acc.rows.begin < acc.rows.end) {
        std::fill(acc.values.begin() + std::ptrdiff_t(acc.rows.begin * nx),
                  acc.values.begin() + std::ptrdiff_t(acc.rows.end * nx), std::numeric_limits<float>::quiet_NaN());
        std::fill(acc.valid.begin() + std::ptrdiff_t(acc.rows.begin * nx),
                  acc.valid.begin() + std::ptrdiff_t(acc.rows.end * nx), std::uint8_t{0});
    }
    acc.rows = Span{std::numeric_limits<std::size_t>::max(), 0};
}

void check_splat_input(const SplatPoints& points, const std::array<std::vector<double>, 3>& planes) {
    if (points.values.size() != points.size() || (!points.radii.empty() && points.radii.size() != points.size()))
        throw std::invalid_argument("splat_points: positions, values and radii differ in number");
    if (points.size() >= std::numeric_limits<std::uint32_t>::max() ||
        planes[2].size() >= std::numeric_limits<std::uint32_t>::max())
        throw std::invalid_argument("splat_points: more than 2^32 points or z-planes");
}

// The filed points' planes, each splatted by one task and handed to `sink`;
// with `weights` (a double per node of the grid), every node's weight is kept.
template <class Point>
std::size_t splat_filed(const FiledPoints<Point>& filed, const Axes& axes, const SplatSettings& settings,
                        const SplatPlaneSink& sink, const SplatProgress& progress, std::vector<double>* weights) {
    const std::size_t nx = axes.x.size(), plane_nodes = nx * axes.y.size();
    const bool zbuffer = settings.filter == SplatFilter::zbuffer;
    tbb::enumerable_thread_specific<Accumulator> accumulators;
    std::atomic<std::size_t> planes_done{0}, filled{0};
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, axes.z.size(), 1),
                      [&](const tbb::blocked_range<std::size_t>& range) {
                          Accumulator& acc = accumulators.local();
                          for (std::size_t k = range.begin(); k < range.end(); ++k) {
                              const std::span<const std::uint32_t> members(filed.members.data() + filed.first[k],
                                                                           filed.first[k + 1] - filed.first[k]);
                              acc.prepare(plane_nodes, zbuffer);
                              if (zbuffer)
                                  splat_plane_zbuffer(filed, axes, k, members, acc);
                              else
                                  splat_plane_abuffer(filed, settings, axes, k, members, acc);
                              filled += finish_plane(acc, settings.filter, nx,
                                                     weights ? weights->data() + k * plane_nodes : nullptr);
                              const bool any = acc.rows.begin < acc.rows.end;
                              sink(SplatPlane{k, acc.values, acc.valid, any ? acc.rows.begin : 0, any ? acc.rows.end : 0});
                              clear_plane(acc, nx);
                              if (progress) progress(++planes_done, axes.z.size());
                          }
                      });
    return filled;
}

// The points filed by plane (as floats where every position is one) and
// splatted plane by plane.
std::size_t splat_planes(const SplatPoints& points, const std::array<std::vector<double>, 3>& planes,
                         const SplatSettings& settings, const SplatPlaneSink& sink, const SplatProgress& progress,
                         std::vector<double>* weights) {
    check_splat_input(points, planes);
    const Axes axes{PlaneAxis(planes[0]), PlaneAxis(planes[1]), PlaneAxis(planes[2])};
    PlaneCounts counts = count_by_plane(points, settings, axes);
    if (counts.float_positions)
        return splat_filed(file_by_plane<FloatPackedPoint>(points, settings, axes, std::move(counts)), axes, settings,
                           sink, progress, weights);
    return splat_filed(file_by_plane<PackedPoint>(points, settings, axes, std::move(counts)), axes, settings, sink,
                       progress, weights);
}

}  // namespace

std::size_t splat_points_to(const SplatPoints& points, const std::array<std::vector<double>, 3>& planes,
                            const SplatSettings& settings, const SplatPlaneSink& sink, const SplatProgress& progress) {
    return splat_planes(points, planes, settings, sink, progress, nullptr);
}

SplatResult splat_points(const SplatPoints& points, std::array<std::vector<double>, 3> planes,
                         const SplatSettings& settings, const std::string& field_name, const SplatProgress& progress) {
    check_splat_input(points, planes);
    const std::size_t nx = planes[0].size(), plane_nodes = nx * planes[1].size();
    const std::size_t nodes = plane_nodes * planes[2].size();
    std::vector<float> values(nodes, std::numeric_limits<float>::quiet_NaN());
    std::vector<std::uint8_t> valid(nodes, 0);
    std::vector<double> weights(settings.keep_weights ? nodes : 0);
    // Each plane's touched rows into the grid, which starts empty.
    splat_planes(
        points, planes, settings,
        [&](const SplatPlane& plane) {
            const std::size_t from = plane.rows_begin * nx, to = plane.rows_end * nx, first = plane.k * plane_nodes;
            std::copy(plane.values.begin() + std::ptrdiff_t(from), plane.values.begin() + std::ptrdiff_t(to),
                      values.begin() + std::ptrdiff_t(first + from));
            std::copy(plane.valid.begin() + std::ptrdiff_t(from), plane.valid.begin() + std::ptrdiff_t(to),
                      valid.begin() + std::ptrdiff_t(first + from));
        },
        progress, settings.keep_weights ? &weights : nullptr);
    RectilinearGrid grid(std::move(planes[0]), std::move(planes[1]), std::move(planes[2]));
    grid.add_field(field_name, std::move(values));
    grid.set_validity(std::move(valid));
    return SplatResult{std::move(grid), std::move(weights)};
}

}  // namespace hexray
