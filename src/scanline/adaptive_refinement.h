#pragma once
// Adaptive refinement in image space (after Levoy 1990, "Volume rendering by
// adaptive refinement", and Whitted's adaptive sampling): where an image is
// smooth, most of its pixels can be interpolated from a few traced ones, and
// a volume frame of CFD data is smooth nearly everywhere.
//
// A band of rows is cut into blocks of kBlock × kBlock pixels whose corners
// are traced. Each block's centre is traced too and compared with the blend
// of its corners (a block larger than kFinestTested also at its edge
// midpoints, so that the points tested are never more than kFinestTested
// apart). Where all are within `tolerance` in every channel, the block's
// other pixels are that bilinear blend; else the block splits in four and
// each quarter is treated alike, down to single pixels. A feature that misses
// every point tested is missed; the tolerance bounds the rest. The error is
// measured against every pixel traced (bench/), never assumed.
//
// Bands are refined on their own (their bottom corner row is the next band's
// first row; the frame traces those corners once for both), so the image
// does not depend on the number of threads.

#include <cstdint>
#include <functional>
#include <vector>

#include <glm/glm.hpp>

namespace hexray {

class AdaptiveRefinement {
public:
    /// The colour of pixel (column, row), traced.
    using Trace = std::function<glm::vec4(int column, int row)>;
    static constexpr int kBlock = 8;
    /// Blocks up to this size are tested at their centre alone.
    static constexpr int kFinestTested = 4;

    /// `tolerance`: the largest difference, in any channel, between a
    /// block's traced centre and its corners' blend for the block to be
    /// interpolated; 0 traces every pixel.
    explicit AdaptiveRefinement(float tolerance) : tolerance_(tolerance) {}

    /// The rows a band [row_begin, row_end) of an image `height` rows tall
    /// traces: its own and, below it, the next band's first.
    static int last_row(int row_begin, int row_end, int height);
    /// The columns of block corners in an image `width` pixels wide: 0,
    /// kBlock, 2·kBlock, ... and the last column.
    static std::vector<int> corner_columns(int width);
    /// The columns at which refinement traces a band's first and last rows
    /// whatever the image holds: the corners and, where a block is wider
    /// than kFinestTested, the midpoints between them.
    static std::vector<int> band_edge_columns(int width);

    /// Fills `pixels` (rows row_begin .. last_row, `width` each, row by row)
    /// for the band [row_begin, row_end). A block holding a pixel that
    /// `traced_only` (laid out as `pixels`; empty: none) marks is traced
    /// whole. Returns the pixels traced.
    std::uint64_t refine_band(int width, int row_begin, int row_end, int height, const Trace& trace,
                              const std::vector<std::uint8_t>& traced_only, std::vector<glm::vec4>& pixels);

private:
    glm::vec4 traced(int column, int row);
    void refine(int x0, int y0, int x1, int y1);
    void fill(int x0, int y0, int x1, int y1);
    bool holds_traced_only(int x0, int y0, int x1, int y1) const;
    glm::vec4 blend(int x0, int y0, int x1, int y1, int x, int y);
    bool blends_within_tolerance(int x0, int y0, int x1, int y1, int xm, int ym);
    void trace_all(int x0, int y0, int x1, int y1);
    std::size_t index(int column, int row) const;

    float tolerance_;
    // The band being refined.
    const Trace* trace_ = nullptr;
    std::vector<glm::vec4>* pixels_ = nullptr;
    const std::vector<std::uint8_t>* traced_only_ = nullptr;
    std::vector<std::uint8_t> is_traced_;
    int width_ = 0, row_begin_ = 0, row_end_ = 0;
    std::uint64_t traced_count_ = 0;
};

}  // namespace hexray
