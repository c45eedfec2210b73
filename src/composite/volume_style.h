#pragma once
// How a volume looks, whatever grid it came from: its transfer function,
// isosurfaces, and whether samples are lit by their gradient (R §7).

#include <optional>
#include <string>
#include <vector>

#include "composite/integration.h"
#include "composite/transfer_function.h"

namespace hexray {

/// Phong coefficients for lit samples and isosurfaces.
struct Material {
    double ambient = 0.3;
    double diffuse = 0.7;
    double specular = 0.3;
    double shininess = 32.0;  // the specular exponent ("glossiness")
};

struct Isosurface {
    double value = 0.0;
    glm::dvec3 color{1.0};
    double opacity = 1.0;
};

struct VolumeStyle {
    TransferFunction transfer = TransferFunction::paper(0.0, 1.0);
    std::string colors_field;  // the field whose values the colours show, for the legend's title
    std::vector<Isosurface> isosurfaces;
    bool shading = false;           // light each sample by its normalised gradient
    double gradient_threshold = 0;  // |∇f| at or below which a sample is not lit (emission only)
    Material material;
    std::optional<Integration> integration;  // none: [render] integration, else kDefaultIntegration
};

}  // namespace hexray
