#include "grid/derived_fields.h"

#include <limits>

#include <array>
#include <cmath>

#include "core/error.h"

namespace hexray {
namespace {

// VTK's free-stream reference state (vtkMultiBlockPLOT3DReader): ρ∞ = c∞ = 1,
// so p∞ = ρ∞·c∞²/γ.
constexpr double kRhoInfinity = 1.0;

// The primitive state at a node. A zero density is read as 1, as VTK does,
// so a node with no data gives finite numbers rather than a division by zero.
struct NodeState {
    double rho = 1.0;
    glm::dvec3 velocity{0.0};
    double energy = 0.0;  // e, total energy per unit volume

    double speed_squared() const { return glm::dot(velocity, velocity); }
    // e/ρ − |V|²/2: internal energy per unit mass.
    double specific_internal_energy() const { return energy / rho - 0.5 * speed_squared(); }
};

NodeState node_state(const FlowSolution& q, std::size_t n) {
    NodeState s;
    s.rho = q.density[n] != 0.0f ? static_cast<double>(q.density[n]) : 1.0;
    s.velocity = glm::dvec3(q.momentum_x[n], q.momentum_y[n], q.momentum_z[n]) / s.rho;
    s.energy = q.energy[n];
    return s;
}

// p = (γ − 1)(e − ½ρ|V|²)   (PLOT3D function 110)
double pressure(const NodeState& s, const GasConstants& gas) {
    return (gas.gamma - 1.0) * (s.energy - 0.5 * s.rho * s.speed_squared());
}
// a² = γ(γ − 1)(e/ρ − ½|V|²) = γp/ρ, the speed of sound squared (113)
double sound_speed_squared(const NodeState& s, const GasConstants& gas) {
    return gas.gamma * (gas.gamma - 1.0) * s.specific_internal_energy();
}

using PointFormula = double (*)(const NodeState&, const GasConstants&);

struct PointField {
    std::string_view name;
    PointFormula formula;
};

// Fields that need only the node's own state. PLOT3D function numbers in the
// comments; where VTK implements one, the formula is VTK's.
const std::array<PointField, 13> kPointFields{{
    // ρ, as stored (100)
    {"density", [](const NodeState& s, const GasConstants&) { return s.rho; }},
    // p = (γ − 1)(e − ½ρ|V|²)   (110)
    {"pressure", pressure},
    // T = p / (ρR)   (120)
    {"temperature",
     [](const NodeState& s, const GasConstants& g) { return pressure(s, g) / (s.rho * g.gas_constant); }},
    // h = γ(e/ρ − ½|V|²), i.e. c_p·T   (130)
    {"enthalpy",
     [](const NodeState& s, const GasConstants& g) { return g.gamma * s.specific_internal_energy(); }},
    // e_i = e/ρ − ½|V|², per unit mass (140). PLOT3D's meaning; VTK's 140
    // returns the stored e unchanged, which is function 163 (stagnation energy).
    {"internal_energy", [](const NodeState& s, const GasConstants&) { return s.specific_internal_energy(); }},
    // ½|V|², per unit mass   (144)
    {"kinetic_energy", [](const NodeState& s, const GasConstants&) { return 0.5 * s.speed_squared(); }},
    // |V| = |ρV| / ρ   (153)
    {"velocity_magnitude",
     [](const NodeState& s, const GasConstants&) { return std::sqrt(s.speed_squared()); }},
    // u, v, w: the components of the velocity vector (200)
    {"velocity_x", [](const NodeState& s, const GasConstants&) { return s.velocity.x; }},
    {"velocity_y", [](const NodeState& s, const GasConstants&) { return s.velocity.y; }},
    {"velocity_z", [](const NodeState& s, const GasConstants&) { return s.velocity.z; }},
    // M = sqrt(|V|² / a²), a² = γ(γ − 1)(e/ρ − ½|V|²)   (112)
    {"mach", [](const NodeState& s,
                const GasConstants& g) { return std::sqrt(s.speed_squared() / sound_speed_squared(s, g)); }},
    // s = c_v ln((p/p∞) / (ρ/ρ∞)^γ), c_v = R/(γ − 1), p∞ = 1/γ   (170)
    {"entropy",
     [](const NodeState& s, const GasConstants& g) {
         const double cv = g.gas_constant / (g.gamma - 1.0);
         const double p_infinity = kRhoInfinity / g.gamma;
         return cv * std::log((pressure(s, g) / p_infinity) / std::pow(s.rho / kRhoInfinity, g.gamma));
     }},
    // p₀ = p(1 + (γ − 1)/2 · M²)^(γ/(γ − 1)), the isentropic stagnation
    // (total) pressure; VTK has no function for it.
    {"stagnation_pressure",
     [](const NodeState& s, const GasConstants& g) {
         const double mach_squared = s.speed_squared() / sound_speed_squared(s, g);
         return pressure(s, g) *
                std::pow(1.0 + 0.5 * (g.gamma - 1.0) * mach_squared, g.gamma / (g.gamma - 1.0));
     }},
}};

constexpr std::string_view kVorticityMagnitude = "vorticity_magnitude";

std::vector<float> point_field(PointFormula formula, const FlowSolution& q, const GasConstants& gas) {
    std::vector<float> out(q.density.size());
    for (std::size_t n = 0; n < out.size(); ++n) out[n] = static_cast<float>(formula(node_state(q, n), gas));
    return out;
}

// The derivative along one index direction of the node positions and of the
// velocity: central differences inside, one-sided at the two ends, as
// vtkMultiBlockPLOT3DReader does. Along a direction with a single node (a 2-D
// grid) the position derivative is that axis's unit vector and the velocity
// does not change, so the metrics stay invertible.
struct IndexDerivative {
    glm::dvec3 position{0.0};
    glm::dvec3 velocity{0.0};
};

IndexDerivative index_derivative(const CurvilinearGrid& grid, const std::vector<glm::dvec3>& velocity,
                                 std::array<std::size_t, 3> node, int axis) {
    const GridDims d = grid.dims();
    const std::array<std::size_t, 3> extent{d.nx, d.ny, d.nz};
    const auto a = static_cast<std::size_t>(axis);
    IndexDerivative out;
    if (extent[a] == 1) {
        out.position[axis] = 1.0;
        return out;
    }
    std::array<std::size_t, 3> lo = node, hi = node;
    if (node[a] > 0) --lo[a];
    if (node[a] + 1 < extent[a]) ++hi[a];
    const double step = static_cast<double>(hi[a] - lo[a]);
    const std::size_t n_lo = grid.node_index(lo[0], lo[1], lo[2]);
    const std::size_t n_hi = grid.node_index(hi[0], hi[1], hi[2]);
    out.position = (grid.point(n_hi) - grid.point(n_lo)) / step;
    out.velocity = (velocity[n_hi] - velocity[n_lo]) / step;
    return out;
}

// |∇ × V| at one node. With J = ∂(x,y,z)/∂(ξ,η,ζ) (columns x_ξ, x_η, x_ζ) and
// G = ∂V/∂(ξ,η,ζ) (columns V_ξ, V_η, V_ζ), the chain rule G = (∂V/∂x)·J gives
// ∂V/∂x = G·J⁻¹; the curl is its antisymmetric part:
//   ω = (∂w/∂y − ∂v/∂z, ∂u/∂z − ∂w/∂x, ∂v/∂x − ∂u/∂y).
// Where J is singular (a collapsed edge) VTK sets the vorticity to zero, and
// so do we.
double vorticity_magnitude_at(const CurvilinearGrid& grid, const std::vector<glm::dvec3>& velocity,
                              std::array<std::size_t, 3> node) {
    glm::dmat3 jacobian(0.0), velocity_gradient_index(0.0);
    for (int axis = 0; axis < 3; ++axis) {
        const IndexDerivative d = index_derivative(grid, velocity, node, axis);
        jacobian[axis] = d.position;
        velocity_gradient_index[axis] = d.velocity;
    }
    const double det = glm::determinant(jacobian);
    if (det == 0.0 || !std::isfinite(det)) return 0.0;
    // glm is column-major: m[c][r]; here column s holds ∂V/∂x_s.
    const glm::dmat3 dv_dx = velocity_gradient_index * glm::inverse(jacobian);
    const glm::dvec3 curl(dv_dx[1][2] - dv_dx[2][1], dv_dx[2][0] - dv_dx[0][2], dv_dx[0][1] - dv_dx[1][0]);
    return glm::length(curl);
}

// |∇ × V|   (PLOT3D/VTK function 211; the vector is 201)
std::vector<float> vorticity_magnitude(const CurvilinearGrid& grid, const FlowSolution& q) {
    std::vector<glm::dvec3> velocity(q.density.size());
    for (std::size_t n = 0; n < velocity.size(); ++n) velocity[n] = node_state(q, n).velocity;
    const GridDims d = grid.dims();
    std::vector<float> out(velocity.size());
    for (std::size_t k = 0; k < d.nz; ++k)
        for (std::size_t j = 0; j < d.ny; ++j)
            for (std::size_t i = 0; i < d.nx; ++i)
                out[grid.node_index(i, j, k)] =
                    static_cast<float>(vorticity_magnitude_at(grid, velocity, {i, j, k}));
    return out;
}

void check_inputs(const CurvilinearGrid& grid, const FlowSolution& q, const GasConstants& gas) {
    const std::size_t n = grid.node_count();
    if (q.dims != grid.dims() || q.density.size() != n || q.momentum_x.size() != n ||
        q.momentum_y.size() != n || q.momentum_z.size() != n || q.energy.size() != n)
        throw InputError("the solution's size does not match the grid's (" + std::to_string(grid.dims().nx) +
                         " x " + std::to_string(grid.dims().ny) + " x " + std::to_string(grid.dims().nz) +
                         " nodes)");
    if (!(gas.gamma > 1.0) || !std::isfinite(gas.gamma))
        throw InputError("gamma must be a finite number greater than 1, not " + std::to_string(gas.gamma));
    if (!(gas.gas_constant > 0.0) || !std::isfinite(gas.gas_constant))
        throw InputError("the gas constant must be a finite positive number, not " +
                         std::to_string(gas.gas_constant));
}

std::string known_names() {
    std::string list;
    for (const std::string& name : derived_field_names()) list += (list.empty() ? "" : ", ") + name;
    return list;
}

}  // namespace

std::vector<std::string> derived_field_names() {
    std::vector<std::string> names;
    for (const PointField& f : kPointFields) names.emplace_back(f.name);
    names.emplace_back(kVorticityMagnitude);
    return names;
}

bool is_derived_field(std::string_view name) {
    if (name == kVorticityMagnitude) return true;
    for (const PointField& f : kPointFields)
        if (f.name == name) return true;
    return false;
}

std::vector<float> derive_field(std::string_view name, const CurvilinearGrid& grid, const FlowSolution& q,
                                const GasConstants& gas) {
    if (!is_derived_field(name))
        throw InputError("unknown field '" + std::string(name) + "' (expected one of: " + known_names() +
                         ")");
    check_inputs(grid, q, gas);
    if (name == "density") return q.density;  // exactly as stored, zeros included
    if (name == kVorticityMagnitude) return vorticity_magnitude(grid, q);
    for (const PointField& f : kPointFields)
        if (f.name == name) return point_field(f.formula, q, gas);
    return {};  // unreachable: is_derived_field said yes
}

namespace {

// The fields that divide by the speed of sound, or take the log of the pressure.
bool needs_positive_internal_energy(std::string_view name) {
    return name == "mach" || name == "stagnation_pressure" || name == "entropy";
}

bool must_be_positive(std::string_view name) {
    return name == "pressure" || name == "density" || name == "temperature";
}

}  // namespace

DerivedFieldNotes examine_derived_field(std::string_view name, const CurvilinearGrid& grid, const FlowSolution& q,
                                        const std::vector<float>& values) {
    DerivedFieldNotes notes;
    std::size_t cold = 0, non_positive = 0;
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (std::size_t n = 0; n < values.size(); ++n) {
        if (!grid.is_valid(n)) continue;
        ++notes.valid_nodes;
        if (node_state(q, n).specific_internal_energy() <= 0.0) ++cold;
        if (!std::isfinite(values[n])) {
            ++notes.undefined_nodes;
            continue;
        }
        non_positive += values[n] <= 0.0f;
        lo = std::min(lo, double(values[n]));
        hi = std::max(hi, double(values[n]));
    }
    const std::string of = " of " + std::to_string(notes.valid_nodes) + " nodes";
    if (notes.undefined_nodes > 0)
        notes.why_undefined = needs_positive_internal_energy(name) && cold > 0
                                  ? "the internal energy e/ρ − ½|V|² is ≤ 0 at " + std::to_string(cold) + of
                                  : "its formula gives no finite value at " + std::to_string(notes.undefined_nodes) + of;
    if (notes.undefined_nodes > 0 && notes.undefined_nodes < notes.valid_nodes)
        notes.warnings.push_back("'" + std::string(name) + "' is undefined at " + std::to_string(notes.undefined_nodes) +
                                 of + " (" + notes.why_undefined + "); those cells are left transparent");
    if (lo == hi)
        notes.warnings.push_back("'" + std::string(name) + "' is constant (" + std::to_string(lo) + ") over the grid");
    else if (must_be_positive(name) && non_positive > 0)
        notes.warnings.push_back("'" + std::string(name) + "' is ≤ 0 at " + std::to_string(non_positive) + of +
                                 ", which is not physical (a zero or negative energy in the Q file?)");
    return notes;
}

}  // namespace hexray
