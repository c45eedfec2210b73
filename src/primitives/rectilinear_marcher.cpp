#include "primitives/rectilinear_marcher.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <utility>

#include <tbb/parallel_for.h>

#include "composite/isosurface.h"
#include "composite/segment_integral.h"
#include "composite/shading.h"
#include "grid/empty_block_radii.h"
#include "grid/node_gradients.h"

namespace hexray {
namespace {

constexpr std::size_t kMaxIsosurfaces = 8;  // more: the integrator's general path
// Samples are jumped over only this far (in steps) inside a block's far
// face, so float rounding of the positions can never jump a sample that lies
// in the next block; one that lands in between is looked at again.
constexpr float kExitMargin = 1e-3f;

// The trilinear interpolant of the cell whose lowest corner is p[0], its
// neighbours sx, sy and sz entries away along x, y and z.
template <typename T, typename V>
[[gnu::always_inline]] inline T trilinear8(const V* p, std::size_t sx, std::size_t sy, std::size_t sz, T fx, T fy, T fz) {
    const T c00 = p[0] + fx * (p[sx] - p[0]);
    const T c10 = p[sy] + fx * (p[sy + sx] - p[sy]);
    const T c01 = p[sz] + fx * (p[sz + sx] - p[sz]);
    const T c11 = p[sy + sz] + fx * (p[sy + sz + sx] - p[sy + sz]);
    const T c0 = c00 + fy * (c10 - c00);
    const T c1 = c01 + fy * (c11 - c01);
    return c0 + fz * (c1 - c0);
}

// Four floats in one SIMD register (GCC's and Clang's vector extension): a
// lit node's value and gradient, interpolated together. Lane by lane the
// same operations in the same order as trilinear8<float>, so the value lane
// is that value to the bit.
using Float4 = float __attribute__((vector_size(16)));

[[gnu::always_inline]] inline Float4 load4(const float* p) {
    Float4 v;
    std::memcpy(&v, p, sizeof v);
    return v;
}

using Int4 = int __attribute__((vector_size(16)));

// a > b ? a : b and a < b ? a : b lane by lane (maxps, minps).
[[gnu::always_inline]] inline Float4 max4(Float4 a, Float4 b) {
#if defined(__SSE__)
    return __builtin_ia32_maxps(a, b);
#else
    return Float4{a[0] > b[0] ? a[0] : b[0], a[1] > b[1] ? a[1] : b[1], a[2] > b[2] ? a[2] : b[2], a[3] > b[3] ? a[3] : b[3]};
#endif
}
[[gnu::always_inline]] inline Float4 min4(Float4 a, Float4 b) {
#if defined(__SSE__)
    return __builtin_ia32_minps(a, b);
#else
    return Float4{a[0] < b[0] ? a[0] : b[0], a[1] < b[1] ? a[1] : b[1], a[2] < b[2] ? a[2] : b[2], a[3] < b[3] ? a[3] : b[3]};
#endif
}

// mask ? yes : no lane by lane, mask lanes all ones or all zeros (a comparison's).
[[gnu::always_inline]] inline Float4 select4(Int4 mask, Float4 yes, Float4 no) {
    return reinterpret_cast<Float4>((mask & reinterpret_cast<Int4>(yes)) | (~mask & reinterpret_cast<Int4>(no)));
}

// trilinear8 of four channels at once; sx, sy and sz in floats.
[[gnu::always_inline]] inline Float4 trilinear4(const float* p, std::size_t sx, std::size_t sy, std::size_t sz,
                                                float fx, float fy, float fz) {
    const Float4 p000 = load4(p), p100 = load4(p + sx), p010 = load4(p + sy), p110 = load4(p + sy + sx);
    const Float4 p001 = load4(p + sz), p101 = load4(p + sz + sx), p011 = load4(p + sy + sz),
                 p111 = load4(p + sy + sz + sx);
    const Float4 c00 = p000 + fx * (p100 - p000);
    const Float4 c10 = p010 + fx * (p110 - p010);
    const Float4 c01 = p001 + fx * (p101 - p001);
    const Float4 c11 = p011 + fx * (p111 - p011);
    const Float4 c0 = c00 + fy * (c10 - c00);
    const Float4 c1 = c01 + fy * (c11 - c01);
    return c0 + fz * (c1 - c0);
}

}  // namespace

// Front-to-back "over" into local sums, put behind the pixel at the end; the
// pixel is opaque once the two together reach its threshold.
struct RectilinearMarcher::Accumulator {
    // The pixel is opaque, 1 − (1 − its alpha)(1 − alpha) at its threshold,
    // once alpha reaches this.
    float stop;
    Float4 sum{0.0f, 0.0f, 0.0f, 0.0f};  // colour (premultiplied) and alpha

    Accumulator(double pixel_alpha, double threshold)
        : stop(pixel_alpha < 1.0 ? static_cast<float>(1.0 - (1.0 - threshold) / (1.0 - pixel_alpha)) : 0.0f) {}
    // Colour and opacity in one register: the same products as lane by lane.
    void add(const Float4& premultiplied_and_alpha) { sum += (1.0f - sum[3]) * premultiplied_and_alpha; }
    void add(const glm::vec3& premultiplied, float a) { add(Float4{premultiplied.x, premultiplied.y, premultiplied.z, a}); }
    bool opaque() const { return sum[3] >= stop; }
    glm::dvec3 color() const { return {sum[0], sum[1], sum[2]}; }
    float alpha() const { return sum[3]; }
};

// A sample's cell, its lowest corner (i, j, k, 0) and the fractions
// (fx, fy, fz, 0) within it, as the SIMD registers locate() leaves them.
struct RectilinearMarcher::Cell {
    Int4 at;
    Float4 f;
    int i() const { return at[0]; }
    int j() const { return at[1]; }
    int k() const { return at[2]; }
};

bool RectilinearMarcher::supports(const RectilinearGrid& grid) {
    const GridDims d = grid.dims();
    return grid.is_uniform() && grid.all_valid() && d.nx >= 2 && d.ny >= 2 && d.nz >= 2;
}

RectilinearMarcher::RectilinearMarcher(const RectilinearGrid& grid, const NamedField& field,
                                       const Transform& placement, const VolumeStyle& style,
                                       bool skip_empty_space)
    : grid_(&grid),
      values_(field.values.data()),
      style_(&style),
      placement_(placement),
      unlit_(*RayPhong::for_ray(glm::dvec3(0.0, 0.0, -1.0), {}, style.material, style.gradient_threshold, false)) {
    if (skip_empty_space) blocks_.emplace(grid, field, kCellsPerBlock);
    const GridDims d = grid.dims();
    n_[0] = static_cast<int>(d.nx), n_[1] = static_cast<int>(d.ny), n_[2] = static_cast<int>(d.nz);
    stride_y_ = d.nx;
    stride_z_ = d.nx * d.ny;
    origin_ = grid.bounds_min();
    inverse_spacing_ = 1.0 / grid.uniform_spacing();
    for (int a = 0; a < 3; ++a) {
        top4_[a] = static_cast<float>(n_[a] - 1);
        cap4_[a] = top4_[a] - 0.5f;
    }
    float largest = 0.0f;
    for (const float v : field.values) {
        largest = std::max(largest, std::abs(v));
        value_range_.lo = std::min(value_range_.lo, static_cast<double>(v));
        value_range_.hi = std::max(value_range_.hi, static_cast<double>(v));
    }
    // Float trilinear interpolation errs by a few ulps of the largest value.
    level_tolerance_ = 1e-5 * (static_cast<double>(largest) + 1e-30);
    if (blocks_) index_blocks(*blocks_);
    if (style.shading || !style.isosurfaces.empty()) build_lit_nodes(field);
}

// Each node's value beside its central-difference gradient taken to world
// units (A^-T · diag(1 / spacing), linear, so interpolating the moved node
// gradients is moving the interpolated one).
void RectilinearMarcher::build_lit_nodes(const NamedField& field) {
    const glm::dmat3 to_world = glm::transpose(glm::dmat3(placement_.inverse_matrix())) *
                                glm::dmat3(glm::dvec3(inverse_spacing_.x, 0.0, 0.0),
                                           glm::dvec3(0.0, inverse_spacing_.y, 0.0),
                                           glm::dvec3(0.0, 0.0, inverse_spacing_.z));
    const std::vector<float> index_gradients = node_gradients(*grid_, field);
    const std::size_t nodes = field.values.size();
    lit_nodes_.resize(4 * nodes);
    tbb::parallel_for(std::size_t{0}, nodes, [&](std::size_t node) {
        const glm::dvec3 g(index_gradients[3 * node], index_gradients[3 * node + 1], index_gradients[3 * node + 2]);
        const glm::vec3 world(to_world * g);
        float* out = lit_nodes_.data() + 4 * node;
        out[0] = field.values[node];
        out[1] = world.x, out[2] = world.y, out[3] = world.z;
    });
}

// Per axis and cell, the block's share of its index (summed over the axes,
// the block's index), so a sample finds its block without dividing.
void RectilinearMarcher::index_blocks(const ValueRangeBlocks& blocks) {
    const auto along = blocks.blocks_along();
    const std::size_t weight[3] = {1, along[0], along[0] * along[1]};
    for (int a = 0; a < 3; ++a) {
        const auto cells = static_cast<std::size_t>(n_[a] - 1);
        block_part_[a].resize(cells);
        for (std::size_t c = 0; c < cells; ++c)
            block_part_[a][c] = static_cast<std::uint32_t>(c / kCellsPerBlock * weight[a]);
    }
}

bool RectilinearMarcher::near_level(double v) const {
    for (const Isosurface& iso : style_->isosurfaces)
        if (std::abs(v - iso.value) <= level_tolerance_) return true;
    return false;
}

bool RectilinearMarcher::crosses_any(double a, double b) const {
    for (const Isosurface& iso : style_->isosurfaces)
        if (crosses_level(a, b, iso.value)) return true;
    return false;
}

glm::dvec3 RectilinearMarcher::index_at(const Ray& ray, double t) const {
    return (placement_.inverse_point(ray.at(t)) - origin_) * inverse_spacing_;
}

IndexRay RectilinearMarcher::index_ray(const Ray& ray, double t_first, double dt) const {
    const glm::dvec3 u = (placement_.inverse_point(ray.at(t_first)) - origin_) * inverse_spacing_;
    const glm::dvec3 du = placement_.inverse_vector(ray.direction) * inverse_spacing_ * dt;
    return {glm::vec3(u), glm::vec3(du)};
}

// Three axes in one register: u clamped onto [0, n − 1] as std::clamp
// has it (the same value, −0 included), the cell index the integer part
// capped at n − 2 (capping the clamped position at n − 1.5 first), the
// fraction the rest, each operation the scalar one lane by lane.
RectilinearMarcher::Cell RectilinearMarcher::locate(const glm::vec3& u) const {
    return locate(Lanes{u.x, u.y, u.z, 0.0f});
}

RectilinearMarcher::Cell RectilinearMarcher::locate(const Lanes& u) const {
    const Float4 x = min4(max4(Float4{}, u), top4_);
    const Int4 cell = __builtin_convertvector(min4(x, cap4_), Int4);
    return {cell, x - __builtin_convertvector(cell, Float4)};
}

std::size_t RectilinearMarcher::node_of(const Cell& c) const {
    return static_cast<std::size_t>(c.i()) + stride_y_ * static_cast<std::size_t>(c.j()) +
           stride_z_ * static_cast<std::size_t>(c.k());
}

// The node gradients interpolated at the cell's point, in world units.
glm::vec3 RectilinearMarcher::cell_gradient(const Cell& c) const {
    const Float4 s = trilinear4(lit_nodes_.data() + 4 * node_of(c), 4, 4 * stride_y_, 4 * stride_z_, c.f[0], c.f[1],
                                c.f[2]);
    return {s[1], s[2], s[3]};
}

double RectilinearMarcher::value(const glm::dvec3& u) const {
    int cell[3];
    double f[3];
    for (int a = 0; a < 3; ++a) {
        const double x = std::clamp(u[a], 0.0, static_cast<double>(n_[a] - 1));
        cell[a] = std::min(static_cast<int>(x), n_[a] - 2);
        f[a] = x - cell[a];
    }
    const float* p = values_ + (static_cast<std::size_t>(cell[0]) + stride_y_ * static_cast<std::size_t>(cell[1]) +
                                stride_z_ * static_cast<std::size_t>(cell[2]));
    return trilinear8<double>(p, 1, stride_y_, stride_z_, f[0], f[1], f[2]);
}

glm::dvec3 RectilinearMarcher::world_gradient(const glm::dvec3& u) const {
    if (lit_nodes_.empty()) return glm::dvec3(0.0);
    const Cell c = locate(glm::vec3(u));
    const float* p = lit_nodes_.data() + 4 * node_of(c);
    glm::dvec3 g;
    for (int a = 0; a < 3; ++a)
        g[a] = trilinear8<double>(p + 1 + a, 4, 4 * stride_y_, 4 * stride_z_, c.f[0], c.f[1], c.f[2]);
    return g;
}

std::unique_ptr<const RectilinearMarcher::StepTables> RectilinearMarcher::build_tables(double step) const {
    auto t = std::make_unique<StepTables>(StepTransferTable(style_->transfer, step));
    if (!blocks_) return t;
    t->invisible.assign(blocks_->block_count(), 0);
    for (std::size_t b = 0; b < t->invisible.size(); ++b) {
        const ValueRange& r = blocks_->range(b);
        bool hidden = t->table.transparent(r.min, r.max);
        for (const Isosurface& iso : style_->isosurfaces)
            hidden = hidden && (r.max < iso.value || r.min >= iso.value);  // entirely on one side
        t->invisible[b] = hidden;
    }
    t->invisible = empty_block_radii(t->invisible, blocks_->blocks_along());
    return t;
}

namespace {

// The table's rows on every thread: the frame's first pre-integrated ray
// builds it, and the rays waiting for it join in.
void parallel_rows(std::size_t rows, const std::function<void(std::size_t)>& build_row) {
    tbb::parallel_for(std::size_t{0}, rows, [&](std::size_t r) { build_row(r); });
}

}  // namespace

const PreintegrationTable& RectilinearMarcher::preintegration_table(double step) const {
    const StepTables& t = tables_for(step);
    tbb::collaborative_call_once(t.preintegration_once,
                   [&] { t.preintegration = std::make_unique<const PreintegrationTable>(style_->transfer, step, value_range_, parallel_rows); });
    return *t.preintegration;
}

// A frame asks for one step; the table for it is built once, by the first
// ray that needs it, and kept for the volume's life.
const RectilinearMarcher::StepTables& RectilinearMarcher::tables_for(double step) const {
    const StepTables* latest = latest_.load(std::memory_order_acquire);
    if (latest && latest->table.step() == step) return *latest;
    const std::lock_guard<std::mutex> lock(tables_mutex_);
    const auto known = std::find_if(tables_.begin(), tables_.end(), [&](const auto& t) { return t->table.step() == step; });
    const StepTables* found = nullptr;
    if (known != tables_.end()) {
        found = known->get();
    } else {
        tables_.push_back(build_tables(step));
        found = tables_.back().get();
    }
    latest_.store(found, std::memory_order_release);
    return *found;
}

// The first sample after j that may lie outside the cube of hidden blocks
// within `radius` − 1 of the block holding `cell`, u being sample j's
// position. The three axes at once, each lane the scalar rule: the block's
// face ahead along the axis, min((block + radius)·per, n − 1) where du > 0
// and max((block − radius + 1)·per, 0) where du < 0, whole numbers in float
// (exact); the steps to it (face − u) / du, as a product with 1 / du; the
// least over the axes that move (du = 0 or a product of NaN: none).
int RectilinearMarcher::block_exit(const Lanes& u, const Lanes& du, const Lanes& inverse_du, const IntLanes& cell,
                                   int j, int radius) const {
    constexpr int kShift = std::countr_zero(kCellsPerBlock);
    const Float4 block = __builtin_convertvector(cell >> kShift, Float4);  // cells are never negative
    const float per = static_cast<float>(kCellsPerBlock), r = static_cast<float>(radius);
    const Float4 ahead = min4((block + r) * per, top4_), behind = max4((block - r + 1.0f) * per, Float4{});
    const Int4 forward = du > 0.0f, moving = forward | (du < 0.0f);
    const Float4 steps = (select4(forward, ahead, behind) - u) * inverse_du;
    const Float4 counted = select4(moving & (steps == steps), steps, Float4{} + std::numeric_limits<float>::infinity());
    const float exit = std::min(std::min(counted[0], counted[1]), counted[2]) - kExitMargin;
    // Beyond int's range either way (a step along an axis of ~0 length):
    // the next sample (a face behind by rounding gives a huge negative).
    if (!(exit < 1e9f) || !(exit > -1e9f)) return j + 1;
    // ceil(exit) without a call (baseline x86-64 has no roundss).
    const int truncated = static_cast<int>(exit);
    return std::max(j + 1, j + truncated + (static_cast<float>(truncated) < exit ? 1 : 0));
}

std::optional<RayPhong> RectilinearMarcher::lit_phong(const Ray& ray, std::span<const Light> lights) const {
    if (!style_->shading) return std::nullopt;
    return RayPhong::for_ray(ray.direction, lights, style_->material, style_->gradient_threshold, true);
}

// Unlit, every ray shares one (an unlit RayPhong depends on no ray or light).
const RayPhong* RectilinearMarcher::lighting(const std::optional<RayPhong>& lit) const {
    if (!style_->shading) return &unlit_;
    return lit ? &*lit : nullptr;
}

// The isosurfaces crossed between the previous sample and this one (t, v),
// each refined on the field and lit by the interpolated gradient there, put
// into the sums nearest first.
void RectilinearMarcher::add_crossings(const Ray& ray, const SampledStretch& stretch, std::span<const Light> lights,
                                       const PreviousSample& previous, double t, double v, Accumulator& acc,
                                       std::vector<double>* crossings) const {
    std::array<std::pair<double, const Isosurface*>, kMaxIsosurfaces> found{};
    std::size_t count = 0;
    const auto along_ray = [&](double s) { return value(index_at(ray, s)); };
    for (const Isosurface& iso : style_->isosurfaces) {
        if (!crosses_level(previous.value, v, iso.value)) continue;
        const double tc =
            refine_crossing(along_ray, previous.t, previous.value, t, v, iso.value, stretch.crossing_tolerance);
        std::size_t at = count++;  // insertion, nearest first
        for (; at > 0 && found[at - 1].first > tc; --at) found[at] = found[at - 1];
        found[at] = {tc, &iso};
    }
    for (std::size_t c = 0; c < count; ++c) add_surface(ray, lights, found[c].first, *found[c].second, acc, crossings);
}

// Isosurface `iso` crossed at t, lit by the interpolated gradient there.
void RectilinearMarcher::add_surface(const Ray& ray, std::span<const Light> lights, double t, const Isosurface& iso,
                                     Accumulator& acc, std::vector<double>* crossings) const {
    const glm::dvec3 g = world_gradient(index_at(ray, t));
    const double magnitude = glm::length(g);
    const glm::dvec3 color = magnitude > 0.0 ? shade_phong(iso.color, ray.at(t), g / magnitude,
                                                          -glm::normalize(ray.direction), lights, style_->material)
                                             : iso.color;
    acc.add(glm::vec3(color * iso.opacity), static_cast<float>(iso.opacity));
    if (crossings) crossings->push_back(t);
}

// Lit samples with opacity, waiting to be shaded four at once
// (RayPhong::shade4), in ray order: each one's albedo, opacity and world
// gradient, and the march's state just after it.
struct RectilinearMarcher::ShadeQueue {
    RayPhong::Lanes r{}, g{}, b{}, alpha{}, gx{}, gy{}, gz{};
    int j[4];
    double value[4];
    std::uint64_t interpolated[4], skipped[4];
    int size = 0;
};

// One ray's stretch as the sampled march sees it, set up once.
struct RectilinearMarcher::SampledRay {
    const Ray& ray;
    const SampledStretch& stretch;
    std::span<const Light> lights;
    const RayPhong& light;
    const StepTables& tables;
    IndexRay index;
    glm::dvec3 u0, du;  // the same in double, for values taken again near a level
    glm::vec3 inverse_du;
    double t_first;
    int n;
    bool middle;  // no position inside: one sample at the middle stands for all of it
    bool skipping;
    std::vector<double>* crossings;
    std::uint64_t interpolated = 0, skipped = 0;
};

// The samples of one stretch, front to back, into `acc`; true once opaque.
// Lit: the value and gradient from the (value, gradient) nodes in one go.
// Surfaces: isosurface crossings between consecutive samples, and `mine`
// kept up to date for them (else set once at the end). One function,
// though long, so the whole loop's state stays in registers.
template <bool Lit, bool Surfaces>
bool RectilinearMarcher::march_sampled(SampledRay& r, PreviousSample& mine_out, Accumulator& acc_out) const {
    // Locals, so the loop stores nothing to memory and what it reads stays
    // in registers (a store through a reference could alias any member).
    Accumulator acc = acc_out;
    PreviousSample mine = mine_out;
    const IndexRay index = r.index;
    // index.at(j) in one register: the same products and sums lane by lane.
    const Float4 u0{index.u0.x, index.u0.y, index.u0.z, 0.0f}, du{index.du.x, index.du.y, index.du.z, 0.0f};
    const Float4 inverse_du{r.inverse_du.x, r.inverse_du.y, r.inverse_du.z, 0.0f};
    const int n = r.n;
    const double dt = r.stretch.dt, t_first = r.t_first;
    const float* const nodes = Lit ? lit_nodes_.data() : values_;
    const std::size_t sx = Lit ? 4 : 1, sy = sx * stride_y_, sz = sx * stride_z_;
    const std::uint32_t *const part_x = block_part_[0].data(), *const part_y = block_part_[1].data(),
                        *const part_z = block_part_[2].data();
    const std::uint8_t* const invisible = r.skipping ? r.tables.invisible.data() : nullptr;
    const StepTransferTable& table = r.tables.table;
    std::uint64_t interpolated = 0, skipped = 0;
    int last = -1;  // the last sample taken or jumped to, and its value
    double last_value = 0.0;
    bool opaque = false;
    ShadeQueue queue;
    // Shades the queued samples and puts them into the sums; true once
    // opaque, with the march's state rewound to the sample that made it so
    // (the samples taken after it, unshaded, are as if never taken).
    const auto flush = [&]() -> bool {
        if (queue.size == 0) return false;
        for (int i = queue.size; i < 4; ++i) queue.gx[i] = queue.gy[i] = queue.gz[i] = 0.0f;  // unlit lanes
        r.light.shade4(queue.r, queue.g, queue.b, queue.gx, queue.gy, queue.gz);
        const int size = std::exchange(queue.size, 0);
        for (int i = 0; i < size; ++i) {
            acc.add(Float4{queue.r[i], queue.g[i], queue.b[i], 1.0f} * queue.alpha[i]);
            if (!acc.opaque()) continue;
            last = queue.j[i], last_value = queue.value[i];
            interpolated = queue.interpolated[i], skipped = queue.skipped[i];
            return true;
        }
        return false;
    };
    for (int j = 0; j < n && !opaque;) {
        const Float4 u = u0 + static_cast<float>(j) * du;
        const Cell c = locate(u);
        [[maybe_unused]] const double t = t_first + j * dt;  // unused (not computed) unless surfaces or a cut
        if (invisible) {
            const std::size_t b = part_x[c.i()] + part_y[c.j()] + part_z[c.k()];
            if (invisible[b]) {
                // Every value in the block lies on the same side of each
                // level as its minimum: it stands for the skipped samples.
                const double representative = blocks_->range(b).min;
                if (Surfaces && mine.valid && crosses_any(mine.value, representative))
                    add_crossings(r.ray, r.stretch, r.lights, mine, t, representative, acc, r.crossings);
                // A hidden block beside a shown one (radius 1): its few
                // samples are stepped over one by one, each a block look-up
                // whose next position is known ahead; a jump's position
                // waits for the jump's arithmetic, which costs more time
                // than the handful of look-ups it saves. The same samples
                // are skipped either way.
                const int next = invisible[b] == 1 ? j + 1
                                                   : std::min(block_exit(u, du, inverse_du, c.at, j, invisible[b]), n);
                if (Surfaces) mine = {true, t_first + (next - 1) * dt, representative};
                last = next - 1, last_value = representative;
                skipped += static_cast<std::uint64_t>(next - j);
                j = next;
                opaque = acc.opaque();
                continue;
            }
        }
        const float* const p = nodes + sx * node_of(c);
        [[maybe_unused]] Float4 lit_sample;
        float sample;
        if constexpr (Lit) {
            lit_sample = trilinear4(p, sx, sy, sz, c.f[0], c.f[1], c.f[2]);
            sample = lit_sample[0];
        } else {
            sample = trilinear8<float>(p, sx, sy, sz, c.f[0], c.f[1], c.f[2]);
        }
        double v = sample;
        if constexpr (Surfaces) {
            // Near a level, the value in double from the double position, as
            // the general sampler has it: a level that lies on a sample is
            // crossed exactly there, and float rounding never moves a value
            // across one.
            if (near_level(v)) v = value(r.u0 + static_cast<double>(j) * r.du);
            if (mine.valid && crosses_any(mine.value, v))
                add_crossings(r.ray, r.stretch, r.lights, mine, t, v, acc, r.crossings);
            mine = {true, t, v};
        }
        last = j, last_value = v;
        ++interpolated;
        const Float4 e = table.at_rgba(static_cast<float>(v));
        float alpha = e[3];
        // j == 0 or j == n − 1 (also the middle sample, where n = 1) in one
        // comparison: cut at the stretch's ends, its own length.
        if (static_cast<unsigned>(j - 1) >= static_cast<unsigned>(n - 2)) {
            const double from = (r.middle || j == 0) ? r.stretch.a : t - 0.5 * dt;
            const double to = (r.middle || j == n - 1) ? r.stretch.b : t + 0.5 * dt;
            alpha = e[3] >= 1.0f ? 1.0f : static_cast<float>(1.0 - std::pow(1.0 - e[3], (to - from) / dt));
        }
        ++j;
        if (!(alpha > 0.0f)) continue;
        if constexpr (Lit && !Surfaces) {  // shaded four at once, composited in order
            const int i = queue.size++;
            queue.r[i] = e[0], queue.g[i] = e[1], queue.b[i] = e[2], queue.alpha[i] = alpha;
            queue.gx[i] = lit_sample[1], queue.gy[i] = lit_sample[2], queue.gz[i] = lit_sample[3];
            queue.j[i] = j - 1, queue.value[i] = v, queue.interpolated[i] = interpolated, queue.skipped[i] = skipped;
            if (queue.size == 4) opaque = flush();
            continue;
        }
        Float4 premultiplied;
        if constexpr (Lit) {
            const glm::vec3 color = r.light.shade(glm::vec3(e[0], e[1], e[2]),
                                                  glm::vec3(lit_sample[1], lit_sample[2], lit_sample[3]));
            premultiplied = Float4{color.x, color.y, color.z, 1.0f} * alpha;
        } else {
            premultiplied = e * alpha;
            premultiplied[3] = alpha;
        }
        acc.add(premultiplied);
        opaque = acc.opaque();
    }
    if (!opaque) opaque = flush();
    mine_out = last >= 0 ? PreviousSample{true, t_first + last * dt, last_value} : mine;
    acc_out = acc;
    r.interpolated += interpolated;
    r.skipped += skipped;
    return opaque;
}

std::optional<bool> RectilinearMarcher::composite(const Ray& ray, const SampledStretch& stretch,
                                                  std::span<const Light> lights, PreviousSample& previous,
                                                  Pixel& pixel, std::vector<double>* crossings) const {
    const std::optional<RayPhong> phong = lit_phong(ray, lights);
    const RayPhong* const light = lighting(phong);
    if (!light || style_->isosurfaces.size() > kMaxIsosurfaces) return std::nullopt;
    const StepTables& tables = tables_for(stretch.dt);
    const double first = std::ceil((stretch.a - stretch.t0) / stretch.dt);
    const double last = std::ceil((stretch.b - stretch.t0) / stretch.dt) - 1.0;
    const bool middle = last < first;
    const double t_first = middle ? 0.5 * (stretch.a + stretch.b) : stretch.t0 + first * stretch.dt;
    const glm::dvec3 u0 = (placement_.inverse_point(ray.at(t_first)) - origin_) * inverse_spacing_;
    const glm::dvec3 du = placement_.inverse_vector(ray.direction) * inverse_spacing_ * stretch.dt;
    const IndexRay index{glm::vec3(u0), glm::vec3(du)};
    SampledRay r{ray,
                 stretch,
                 lights,
                 *light,
                 tables,
                 index,
                 u0,
                 du,
                 glm::vec3(1.0f / index.du.x, 1.0f / index.du.y, 1.0f / index.du.z),
                 t_first,
                 middle ? 1 : static_cast<int>(last - first) + 1,
                 middle,
                 blocks_ && !tables.invisible.empty(),
                 crossings};
    PreviousSample mine = previous;  // in registers, written back at the end
    Accumulator acc(pixel.alpha(), pixel.threshold());
    const bool lit = light->lit() && !lit_nodes_.empty(), surfaces = !style_->isosurfaces.empty();
    const bool opaque = lit ? (surfaces ? march_sampled<true, true>(r, mine, acc) : march_sampled<true, false>(r, mine, acc))
                            : (surfaces ? march_sampled<false, true>(r, mine, acc)
                                        : march_sampled<false, false>(r, mine, acc));
    previous = mine;
    if (counts_) {
        counts_->interpolated += r.interpolated;
        counts_->skipped += r.skipped;
    }
    pixel.composite_premultiplied(acc.color(), acc.alpha());
    return opaque || pixel.is_opaque();
}

// The stretch [ta, tb] along which the value goes linearly from va to vb,
// integrated exactly (composite/segment_integral.h), cut at the isosurface
// crossings (refined on the field), each composited in depth order; lit by
// the gradient at its middle, as the generic pre-integration.
void RectilinearMarcher::add_exact(const Ray& ray, const SampledStretch& stretch, std::span<const Light> lights,
                                   const RayPhong& light, double ta, double va, double tb, double vb,
                                   Accumulator& acc, std::vector<double>* crossings) const {
    if (!(tb > ta)) return;
    AffineLight affine;
    if (light.lit() && !lit_nodes_.empty()) {
        glm::vec3 scale, offset;
        light.factors(glm::vec3(world_gradient(index_at(ray, 0.5 * (ta + tb)))), scale, offset);
        affine = {glm::dvec3(scale), glm::dvec3(offset)};
    }
    std::array<std::pair<double, const Isosurface*>, kMaxIsosurfaces> found{};
    std::size_t count = 0;
    const auto along_ray = [&](double s) { return value(index_at(ray, s)); };
    for (const Isosurface& iso : style_->isosurfaces) {
        if (!crosses_level(va, vb, iso.value)) continue;
        const double tc = refine_crossing(along_ray, ta, va, tb, vb, iso.value, stretch.crossing_tolerance);
        std::size_t at = count++;  // insertion, nearest first
        for (; at > 0 && found[at - 1].first > tc; --at) found[at] = found[at - 1];
        found[at] = {tc, &iso};
    }
    const auto add_part = [&](double v0, double v1, double length) {
        if (!(length > 0.0)) return;
        const SegmentColor part = integrate_segment(style_->transfer, v0, v1, length, affine);
        acc.add(glm::vec3(part.premultiplied), static_cast<float>(part.alpha));
    };
    double t = ta, v = va;
    for (std::size_t c = 0; c < count; ++c) {
        const auto [tc, iso] = found[c];
        if (tc > t) {
            add_part(v, iso->value, tc - t);
            t = tc;
            v = iso->value;
        }
        add_surface(ray, lights, tc, *iso, acc, crossings);
    }
    add_part(v, vb, tb - t);
}

// The value at the stretch's front, joined to the group's last one: a level
// between them is crossed at the front (as the generic path has it).
double RectilinearMarcher::joined_front_value(const Ray& ray, const SampledStretch& stretch,
                                              std::span<const Light> lights, const PreviousSample& previous,
                                              Accumulator& acc, std::vector<double>* crossings) const {
    double va = value(index_at(ray, stretch.a));
    if (previous.valid && std::abs(previous.t - stretch.a) <= stretch.crossing_tolerance &&
        std::abs(va - previous.value) <= 1e-9 * (std::max(std::abs(va), std::abs(previous.value)) +
                                                 style_->transfer.value_resolution()))
        va = previous.value;
    if (previous.valid)
        for (const Isosurface& iso : style_->isosurfaces)
            if (crosses_level(previous.value, va, iso.value)) add_surface(ray, lights, stretch.a, iso, acc, crossings);
    return va;
}

// A step cut short at the stretch's front or back: the table's step between
// the same values, its opacity corrected for the length (exact: at fixed end
// values the optical depth scales with the length; the colour's weighting
// along it is the full step's), lit at its middle.
void RectilinearMarcher::add_cut_step_of(const Ray& ray, const SampledStretch& stretch, std::span<const Light> lights,
                                         const RayPhong& light, const PreintegrationTable& table, double ta,
                                         double v0, double tb, double v1, Accumulator& acc,
                                         std::vector<double>* crossings) const {
    if (!(tb > ta)) return;
    if (!style_->isosurfaces.empty() && crosses_any(v0, v1)) {
        add_exact(ray, stretch, lights, light, ta, v0, tb, v1, acc, crossings);
        return;
    }
    const PreintegrationTable::Entry e = table.at(static_cast<float>(v0), static_cast<float>(v1));
    if (!(e.alpha > 0.0f)) return;
    const float alpha =
        e.alpha >= 1.0f ? 1.0f : static_cast<float>(1.0 - std::pow(1.0 - e.alpha, (tb - ta) / stretch.dt));
    glm::vec3 color = glm::vec3(e.r, e.g, e.b) * (alpha / e.alpha);
    if (light.lit() && !lit_nodes_.empty()) {
        glm::vec3 scale, offset;
        light.factors(cell_gradient(locate(glm::vec3(index_at(ray, 0.5 * (ta + tb))))), scale, offset);
        color = color * scale + alpha * offset;
    }
    acc.add(color, alpha);
}

std::optional<bool> RectilinearMarcher::composite_preintegrated(const Ray& ray, const SampledStretch& stretch,
                                                                std::span<const Light> lights,
                                                                PreviousSample& previous, Pixel& pixel,
                                                                std::vector<double>* crossings) const {
    const std::optional<RayPhong> phong = lit_phong(ray, lights);
    const RayPhong* const light = lighting(phong);
    if (!light || style_->isosurfaces.size() > kMaxIsosurfaces) return std::nullopt;
    const StepTables& tables = tables_for(stretch.dt);
    const PreintegrationTable& table = preintegration_table(stretch.dt);
    // The generic path's breakpoints: a, the positions strictly inside (a, b), b.
    const double first = std::floor((stretch.a - stretch.t0) / stretch.dt) + 1.0;
    const double last = std::ceil((stretch.b - stretch.t0) / stretch.dt) - 1.0;
    const int n = last < first ? 0 : static_cast<int>(last - first) + 1;
    const double t_first = stretch.t0 + first * stretch.dt;
    const glm::dvec3 u0 = index_at(ray, t_first);
    const glm::dvec3 du = placement_.inverse_vector(ray.direction) * inverse_spacing_ * stretch.dt;
    const IndexRay index{glm::vec3(u0), glm::vec3(du)};
    const Float4 lanes_u0{index.u0.x, index.u0.y, index.u0.z, 0.0f}, lanes_du{index.du.x, index.du.y, index.du.z, 0.0f};
    const Float4 inverse_du{1.0f / index.du.x, 1.0f / index.du.y, 1.0f / index.du.z, 0.0f};
    const bool skipping = blocks_ && !tables.invisible.empty();
    const bool lit = light->lit() && !lit_nodes_.empty();
    const bool surfaces = !style_->isosurfaces.empty();
    Accumulator acc(pixel.alpha(), pixel.threshold());
    std::uint64_t interpolated = 0, skipped = 0;

    const double va = joined_front_value(ray, stretch, lights, previous, acc, crossings);
    const double vb = value(index_at(ray, stretch.b));
    const auto sample = [&](const Cell& c, int j) {
        ++interpolated;
        double v = trilinear8<float>(values_ + node_of(c), 1, stride_y_, stride_z_, c.f[0], c.f[1], c.f[2]);
        if (surfaces && near_level(v)) v = value(u0 + static_cast<double>(j) * du);
        return v;
    };

    const auto add_cut_step = [&](double ta, double v0, double tb, double v1) {
        add_cut_step_of(ray, stretch, lights, *light, table, ta, v0, tb, v1, acc, crossings);
    };
    if (n == 0) {
        add_cut_step(stretch.a, va, stretch.b, vb);
    } else {
        Cell front = locate(index.at(0));
        double v_front = sample(front, 0);
        add_cut_step(stretch.a, va, t_first, v_front);
        glm::vec3 g_front(0.0f);
        bool g_known = false;
        int j = 0;  // the step [j, j + 1] comes next
        while (j + 1 < n && !acc.opaque()) {
            const Cell back = locate(index.at(j + 1));
            const double v_back = sample(back, j + 1);
            const double ta = t_first + j * stretch.dt;
            glm::vec3 g_back(0.0f);
            bool g_back_known = false;
            if (surfaces && crosses_any(v_front, v_back)) {
                add_exact(ray, stretch, lights, *light, ta, v_front, ta + stretch.dt, v_back, acc, crossings);
            } else {
                const PreintegrationTable::Entry e =
                    table.at(static_cast<float>(v_front), static_cast<float>(v_back));
                if (e.alpha > 0.0f) {
                    glm::vec3 color(e.r, e.g, e.b);
                    if (lit) {
                        if (!g_known) g_front = cell_gradient(front);
                        g_back = cell_gradient(back);
                        g_back_known = true;
                        glm::vec3 scale, offset;
                        light->factors(0.5f * (g_front + g_back), scale, offset);
                        color = color * scale + e.alpha * offset;
                    }
                    acc.add(color, e.alpha);
                }
            }
            int next = j + 1;
            front = back;
            v_front = v_back;
            g_front = g_back;
            g_known = g_back_known;
            if (skipping) {
                const std::size_t b = block_part_[0][static_cast<std::size_t>(back.i())] +
                                      block_part_[1][static_cast<std::size_t>(back.j())] +
                                      block_part_[2][static_cast<std::size_t>(back.k())];
                // Samples j + 1 up to the exit lie in one cube of hidden
                // blocks, holding no visible value and no level: the steps
                // between them add nothing; the last one's value is taken.
                if (tables.invisible[b]) {
                    const Float4 u = lanes_u0 + static_cast<float>(j + 1) * lanes_du;  // index.at(j + 1)
                    const int exit = std::min(block_exit(u, lanes_du, inverse_du, back.at, j + 1, tables.invisible[b]), n);
                    if (exit - 1 > next) {
                        skipped += static_cast<std::uint64_t>(exit - 1 - next);
                        next = exit - 1;
                        front = locate(index.at(next));
                        v_front = sample(front, next);
                        g_known = false;
                    }
                }
            }
            j = next;
        }
        if (!acc.opaque()) add_cut_step(t_first + (n - 1) * stretch.dt, v_front, stretch.b, vb);
    }
    previous = {true, stretch.b, vb};
    if (counts_) {
        counts_->interpolated += interpolated;
        counts_->skipped += skipped;
    }
    pixel.composite_premultiplied(acc.color(), acc.alpha());
    return acc.opaque() || pixel.is_opaque();
}

}  // namespace hexray
