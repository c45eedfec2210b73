#include "composite/colormap_presets.h"

#include <cmath>

namespace hexray {
namespace {

// Evenly spaced samples of a 256-entry table: entries 0, 16, ..., 240, 255.
std::vector<ColorPoint> every_sixteenth(const std::vector<glm::dvec3>& samples) {
    std::vector<ColorPoint> points;
    for (std::size_t i = 0; i < samples.size(); ++i) {
        const double entry = i + 1 == samples.size() ? 255.0 : 16.0 * static_cast<double>(i);
        points.push_back({entry / 255.0, samples[i]});
    }
    return points;
}

std::vector<ColorPoint> evenly(const std::vector<glm::dvec3>& samples) {
    std::vector<ColorPoint> points;
    for (std::size_t i = 0; i < samples.size(); ++i)
        points.push_back({static_cast<double>(i) / static_cast<double>(samples.size() - 1), samples[i]});
    return points;
}

std::vector<ColormapPreset> make_presets() {
    std::vector<ColormapPreset> presets;
    presets.push_back({"paper", "Wilhelms et al. 1990 (R): low values green, medium blue, high red",
                       {{0.0, {0.0, 1.0, 0.0}}, {0.5, {0.0, 0.0, 1.0}}, {1.0, {1.0, 0.0, 0.0}}}, false});
    // matplotlib's _viridis_data (lib/matplotlib/_cm_listed.py; van der
    // Walt and Smith, CC0), entries 0, 16, ..., 240 and 255 of its 256.
    presets.push_back({"viridis", "matplotlib's _viridis_data, every 16th of its 256 entries",
                       every_sixteenth({{0.267004, 0.004874, 0.329415}, {0.282327, 0.094955, 0.417331},
                                        {0.278826, 0.175490, 0.483397}, {0.258965, 0.251537, 0.524736},
                                        {0.229739, 0.322361, 0.545706}, {0.199430, 0.387607, 0.554642},
                                        {0.172719, 0.448791, 0.557885}, {0.149039, 0.508051, 0.557250},
                                        {0.127568, 0.566949, 0.550556}, {0.120638, 0.625828, 0.533488},
                                        {0.157851, 0.683765, 0.501686}, {0.246070, 0.738910, 0.452024},
                                        {0.369214, 0.788888, 0.382914}, {0.515992, 0.831158, 0.294279},
                                        {0.678489, 0.863742, 0.189503}, {0.845561, 0.887322, 0.099702},
                                        {0.993248, 0.906157, 0.143936}})});
    // matplotlib's _inferno_data, the same entries.
    presets.push_back({"inferno", "matplotlib's _inferno_data, every 16th of its 256 entries",
                       every_sixteenth({{0.001462, 0.000466, 0.013866}, {0.042253, 0.028139, 0.141141},
                                        {0.129285, 0.047293, 0.290788}, {0.238273, 0.036621, 0.396353},
                                        {0.341500, 0.062325, 0.429425}, {0.441207, 0.099338, 0.431594},
                                        {0.540920, 0.134729, 0.415123}, {0.640135, 0.171438, 0.381065},
                                        {0.735683, 0.215906, 0.330245}, {0.822386, 0.275197, 0.266085},
                                        {0.894305, 0.353399, 0.193584}, {0.946965, 0.449191, 0.115272},
                                        {0.978422, 0.557937, 0.034931}, {0.987874, 0.675267, 0.065257},
                                        {0.974638, 0.797692, 0.206332}, {0.947594, 0.917399, 0.410665},
                                        {0.988362, 0.998364, 0.644924}})});
    // Moreland, "Diverging Color Maps for Scientific Visualization" (2009),
    // CoolWarmFloat33.csv: his smooth cool-warm map sampled 33 times in
    // its Msh space, so linear pieces between them stay close to it.
    presets.push_back({"cool_to_warm", "Moreland 2009, CoolWarmFloat33.csv (33 samples of the Msh diverging map)",
                       evenly({{0.2298057, 0.298717966, 0.753683153},   {0.26623388, 0.353094838, 0.801466763},
                               {0.30386891, 0.406535296, 0.84495867},   {0.342804478, 0.458757618, 0.883725899},
                               {0.38301334, 0.50941904, 0.917387822},   {0.424369608, 0.558148092, 0.945619588},
                               {0.46666708, 0.604562568, 0.968154911},  {0.509635204, 0.648280772, 0.98478814},
                               {0.552953156, 0.688929332, 0.995375608}, {0.596262162, 0.726149107, 0.999836203},
                               {0.639176211, 0.759599947, 0.998151185}, {0.681291281, 0.788964712, 0.990363227},
                               {0.722193294, 0.813952739, 0.976574709}, {0.761464949, 0.834302879, 0.956945269},
                               {0.798691636, 0.849786142, 0.931688648}, {0.833466556, 0.860207984, 0.901068838},
                               {0.865395197, 0.86541021, 0.865395561},  {0.897787179, 0.848937047, 0.820880546},
                               {0.924127593, 0.827384882, 0.774508472}, {0.944468518, 0.800927443, 0.726736146},
                               {0.958852946, 0.769767752, 0.678007945}, {0.96732803, 0.734132809, 0.628751763},
                               {0.969954137, 0.694266682, 0.579375448}, {0.966811177, 0.650421156, 0.530263762},
                               {0.958003065, 0.602842431, 0.481775914}, {0.943660866, 0.551750968, 0.434243684},
                               {0.923944917, 0.49730856, 0.387970225},  {0.89904617, 0.439559467, 0.343229596},
                               {0.869186849, 0.378313092, 0.300267182}, {0.834620542, 0.312874446, 0.259301199},
                               {0.795631745, 0.24128379, 0.220525627},  {0.752534934, 0.157246067, 0.184115123},
                               {0.705673158, 0.01555616, 0.150232812}})});
    // ParaView's "Jet" preset (RGBPoints on [-1, 1], here moved to [0, 1]).
    presets.push_back({"jet", "ParaView's \"Jet\" preset, RGBPoints moved from [-1, 1] to [0, 1]",
                       {{0.0, {0.0, 0.0, 0.5625}},
                        {(1.0 - 0.777778) / 2.0, {0.0, 0.0, 1.0}},
                        {(1.0 - 0.269841) / 2.0, {0.0, 1.0, 1.0}},
                        {(1.0 - 0.015873) / 2.0, {0.5, 1.0, 0.5}},
                        {(1.0 + 0.238095) / 2.0, {1.0, 1.0, 0.0}},
                        {(1.0 + 0.746032) / 2.0, {1.0, 0.0, 0.0}},
                        {1.0, {0.5, 0.0, 0.0}}}});
    presets.push_back({"grayscale", "ParaView's \"Grayscale\" preset: black to white",
                       {{0.0, {0.0, 0.0, 0.0}}, {1.0, {1.0, 1.0, 1.0}}}});
    return presets;
}

}  // namespace

const std::vector<ColormapPreset>& colormap_presets() {
    static const std::vector<ColormapPreset> presets = make_presets();
    return presets;
}

const ColormapPreset* find_colormap_preset(std::string_view name) {
    for (const auto& preset : colormap_presets())
        if (preset.name == name) return &preset;
    return nullptr;
}

std::string colormap_preset_choices() {
    std::string out;
    for (const auto& preset : colormap_presets())
        out += (out.empty() ? "\"" : ", \"") + std::string(preset.name) + "\"";
    return out;
}

glm::dvec3 srgb_to_linear(const glm::dvec3& encoded) {
    return {srgb_to_linear(encoded.x), srgb_to_linear(encoded.y), srgb_to_linear(encoded.z)};
}

std::vector<ColorPoint> stretch_colors(const std::vector<ColorPoint>& points, double lo, double hi, bool decode_srgb) {
    std::vector<ColorPoint> out;
    if (points.empty()) return out;
    const double first = points.front().value, last = points.back().value;
    const auto place = [&](double v) {
        const double f = last > first ? (v - first) / (last - first) : 0.0;
        return f >= 1.0 ? hi : lo + f * (hi - lo);
    };
    constexpr double kParts = 64.0;
    const std::size_t pieces = points.size() > 1 ? points.size() - 1 : 1;
    const int parts = decode_srgb ? static_cast<int>(std::ceil(kParts / static_cast<double>(pieces))) : 1;
    for (std::size_t i = 0; i < points.size(); ++i) {
        const ColorPoint& p = points[i];
        out.push_back({place(p.value), decode_srgb ? srgb_to_linear(p.color) : p.color});
        if (i + 1 == points.size()) break;
        const ColorPoint& q = points[i + 1];
        for (int k = 1; k < parts && q.value > p.value; ++k) {
            const double f = static_cast<double>(k) / parts;
            out.push_back({place(p.value + f * (q.value - p.value)), srgb_to_linear(p.color + f * (q.color - p.color))});
        }
    }
    if (out.size() == 1) out.push_back({hi, out.front().color});
    return out;
}

}  // namespace hexray
