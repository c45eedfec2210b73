#include "resample/splat_filter.h"

namespace hexray {

std::optional<SplatFilter> parse_splat_filter(std::string_view name) {
    if (name == "gaussian") return SplatFilter::gaussian;
    if (name == "density") return SplatFilter::density;
    if (name == "zbuffer") return SplatFilter::zbuffer;
    return std::nullopt;
}

std::string_view splat_filter_name(SplatFilter filter) {
    switch (filter) {
        case SplatFilter::gaussian: return "gaussian";
        case SplatFilter::density: return "density";
        case SplatFilter::zbuffer: return "zbuffer";
    }
    return "gaussian";
}

}  // namespace hexray
