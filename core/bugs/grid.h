// Neighbour search for the bug world: a uniform grid of square cells, wrapped onto a table of
// W x H buckets (powers of two): cell (column, row) is bucket (row mod H) W + (column mod W).
// It is rebuilt from scratch by a counting sort (count per bucket, prefix sum, scatter) in flat
// arrays that a rebuild reuses. Locally the table is a row-major grid, so the cells next to one
// another in a row are one contiguous span; far away, cells wrap onto the same buckets, which
// adds candidates that the distance test drops but never coarsens the cells, however far a few
// bugs fly off. A brute-force search is the reference the tests compare it with.
#pragma once

#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "math/types.h"

namespace motionlab {

// The cells: cell (column, row) covers [column * cellSize, (column + 1) * cellSize) by
// [row * cellSize, ...), and its points are in bucket bucketOf(column, row).
struct GridLayout {
    double cellSize = 1.0;
    double inverseCellSize = 1.0;  // 1 / cellSize: coordinates multiply rather than divide
    std::uint64_t columnMask = 0;  // W - 1
    std::uint64_t rowMask = 0;     // H - 1
    int columnBits = 0;            // log2 W

    std::size_t columns() const { return static_cast<std::size_t>(columnMask) + 1; }
    std::size_t rows() const { return static_cast<std::size_t>(rowMask) + 1; }
    std::size_t bucketCount() const { return columns() * rows(); }
    // The column (or row) of coordinate v: floor(v / cellSize), clamped to +-2^40 so that any
    // finite v has one. Monotonic in v, and computed the same way for building and for
    // searching, which is all the search needs.
    std::int64_t cellCoordinate(double v) const {
        constexpr double kLimit = 0x1.0p40;
        const double cell = v * inverseCellSize;
        if (!(cell > -kLimit)) return -static_cast<std::int64_t>(kLimit);  // also NaN
        if (cell > kLimit) return static_cast<std::int64_t>(kLimit);
        // floor, without the call std::floor is on x86-64 without SSE 4.1: truncate, then step
        // down for a negative cell that is not whole.
        const auto truncated = static_cast<std::int64_t>(cell);
        return truncated - static_cast<std::int64_t>(cell < static_cast<double>(truncated));
    }
    // Bits of two's complement: the masks take the coordinates modulo W and H, negative ones too.
    std::uint32_t bucketOf(std::int64_t column, std::int64_t row) const {
        return static_cast<std::uint32_t>(
            ((static_cast<std::uint64_t>(row) & rowMask) << columnBits) |
            (static_cast<std::uint64_t>(column) & columnMask));
    }
    std::uint32_t bucketOf(double x, double y) const {
        return bucketOf(cellCoordinate(x), cellCoordinate(y));
    }
};

struct UniformGrid {
    GridLayout layout;
    std::vector<std::uint32_t> bucketStart;  // bucketCount() + 1 offsets into items
    std::vector<std::uint32_t> items;        // point indices by bucket; within one, increasing
    std::vector<std::uint32_t> slotOf;       // the inverse: items[slotOf[i]] == i
    // Scratch of the counting sort, kept so that a rebuild allocates nothing.
    std::vector<std::uint32_t> bucketOfPoint;
    std::vector<std::uint32_t> chunkOffsets;
};

// Below this many points one thread builds the grid: the prefix sum over (bucket, chunk) is
// serial and grows with the chunks, so sharing the count and the scatter between threads does
// not pay at these sizes (docs/benchmarks.md).
inline constexpr std::size_t kGridParallelPoints = std::size_t{1} << 20;

// Rebuilds grid over points with square cells of side cellSize, in a table of W x H buckets
// with W x H the power of two at or above the number of points (at least 1024) and W = H or
// 2H. singleCell puts every point in one bucket: the brute-force search through the same code.
// From parallelFrom points on, the counting sort is shared between up to threads threads; the
// result does not depend on it. Points must be finite. Allocates only when the grid outgrows
// its buffers.
void buildGrid(UniformGrid& grid, std::span<const Vec2> points, double cellSize, int threads,
               bool singleCell = false, std::size_t parallelFrom = kGridParallelPoints);

// Calls visitSpan(begin, end) for the slots [begin, end) of grid.items in the buckets of the
// cells that the box [x0, x1] x [y0, y1] touches, each bucket once, a row of cells at a time
// (one span, or two where the row wraps round the table): every point in the box, and others
// (of the same cells, or of far cells that wrap onto them), which the caller tests. A box as
// wide as the table visits every bucket.
template <class VisitSpan>
void forEachCandidateSpanInBox(const UniformGrid& grid, double x0, double y0, double x1, double y1,
                               VisitSpan&& visitSpan) {
    const GridLayout& g = grid.layout;
    const std::int64_t c0 = g.cellCoordinate(x0), c1 = g.cellCoordinate(x1);
    const std::int64_t r0 = g.cellCoordinate(y0), r1 = g.cellCoordinate(y1);
    if (c1 - c0 >= static_cast<std::int64_t>(g.columnMask) ||
        r1 - r0 >= static_cast<std::int64_t>(g.rowMask)) {
        visitSpan(std::uint32_t{0}, grid.bucketStart[g.bucketCount()]);
        return;
    }
    const std::uint32_t* start = grid.bucketStart.data();
    const std::uint32_t first = g.bucketOf(c0, std::int64_t{0});
    const std::uint32_t last = g.bucketOf(c1, std::int64_t{0});
    for (std::int64_t row = r0; row <= r1; ++row) {
        const std::uint32_t base = g.bucketOf(std::int64_t{0}, row);
        if (first <= last) {
            visitSpan(start[base + first], start[base + last + 1]);
        } else {  // the row wraps: its end of the table, then its start
            visitSpan(start[base + first], start[base + g.columnMask + 1]);
            visitSpan(start[base], start[base + last + 1]);
        }
    }
}

// The same for the square of half-side radius around (x, y): every point within radius. At most
// 3 x 3 cells while radius <= cellSize.
template <class VisitSpan>
void forEachCandidateSpan(const UniformGrid& grid, double x, double y, double radius,
                          VisitSpan&& visitSpan) {
    // A hair wider than radius, so that rounding never drops a point at the edge of a cell.
    const double r = radius * (1.0 + 0x1.0p-40);
    forEachCandidateSpanInBox(grid, x - r, y - r, x + r, y + r, visitSpan);
}

// Calls visit(slot) for every slot forEachCandidateSpan covers.
template <class Visit>
void forEachCandidate(const UniformGrid& grid, double x, double y, double radius, Visit&& visit) {
    forEachCandidateSpan(grid, x, y, radius, [&](std::uint32_t begin, std::uint32_t end) {
        for (std::uint32_t slot = begin; slot < end; ++slot)
            visit(slot);
    });
}

}  // namespace motionlab
