#include "app/bench_rows.h"

namespace hexray {

std::string_view representation_name(BenchRepresentation representation) {
    switch (representation) {
        case BenchRepresentation::direct: return "direct";
        case BenchRepresentation::interpolate1: return "interpolate-1";
        case BenchRepresentation::interpolate2: return "interpolate-2";
        case BenchRepresentation::splatted: return "splatted";
        case BenchRepresentation::octree: return "octree";
    }
    return "direct";
}

std::string BenchRow::representation_name() const {
    std::string name(hexray::representation_name(representation));
    if (representation == BenchRepresentation::direct) name += strategy == CellStrategy::walk ? "-walk" : "-scanline";
    if (representation == BenchRepresentation::splatted && adaptive_radius) name += "-adaptive-radius";
    if (representation == BenchRepresentation::octree && empty_boundary) name += "-empty-boundary";
    return name;
}

std::string BenchRow::label() const {
    std::string text = representation_name() + " " + std::string(to_string(method));
    text += integration == Integration::preintegrated ? " pre" : " sampled";
    if (adaptive) text += " adaptive";
    return text;
}

std::string BenchRow::file_stem() const {
    std::string stem = dataset + "-" + label();
    for (char& c : stem)
        if (c == ' ') c = '-';
    return stem;
}

namespace {

// Curvilinear cells are pre-integrated by default (hexray's default); a
// rectilinear grid is sampled, as R's and VTK's rectilinear ray casters do,
// which is also the rectilinear marcher's fast path.
BenchRow row(const std::string& dataset, BenchRepresentation representation, Interpolation method) {
    BenchRow r;
    r.dataset = dataset;
    r.representation = representation;
    r.method = method;
    const bool rectilinear = representation == BenchRepresentation::interpolate1 ||
                             representation == BenchRepresentation::interpolate2 ||
                             representation == BenchRepresentation::splatted;
    r.integration = rectilinear ? Integration::sampled : Integration::preintegrated;
    return r;
}

}  // namespace

std::vector<BenchRow> bench_rows_for(const std::string& dataset) {
    using R = BenchRepresentation;
    using I = Interpolation;
    std::vector<BenchRow> rows;
    // Direct: every interpolation R compares, then the scanline strategy,
    // sampled integration and adaptive refinement against the reference's method.
    for (I m : {I::nearest, I::inverse_distance, I::trilinear, I::isoparametric}) rows.push_back(row(dataset, R::direct, m));
    BenchRow scanline = row(dataset, R::direct, I::isoparametric);
    scanline.strategy = CellStrategy::scanline;
    rows.push_back(scanline);
    BenchRow sampled = row(dataset, R::direct, I::isoparametric);
    sampled.integration = Integration::sampled;
    rows.push_back(sampled);
    BenchRow adaptive = row(dataset, R::direct, I::isoparametric);
    adaptive.adaptive = true;
    rows.push_back(adaptive);
    // R §4–5: each resampled volume rendered with the method it was made by
    // (isoparametric resampling rendered trilinearly: on a rectilinear cell the two coincide).
    for (R r : {R::interpolate1, R::interpolate2})
        for (I m : {I::nearest, I::inverse_distance, I::trilinear, I::isoparametric}) rows.push_back(row(dataset, r, m));
    BenchRow preintegrated = row(dataset, R::interpolate2, I::isoparametric);
    preintegrated.integration = Integration::preintegrated;
    rows.push_back(preintegrated);
    BenchRow refined = row(dataset, R::interpolate2, I::isoparametric);
    refined.adaptive = true;
    rows.push_back(refined);
    rows.push_back(row(dataset, R::splatted, I::trilinear));
    BenchRow adaptive_radius = row(dataset, R::splatted, I::trilinear);
    adaptive_radius.adaptive_radius = true;
    rows.push_back(adaptive_radius);
    rows.push_back(row(dataset, R::octree, I::trilinear));      // leaf sampling
    rows.push_back(row(dataset, R::octree, I::isoparametric));  // sampling = "original"
    BenchRow as_written = row(dataset, R::octree, I::trilinear);
    as_written.empty_boundary = true;
    rows.push_back(as_written);
    return rows;
}

}  // namespace hexray
