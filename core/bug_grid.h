// Neighbour search for the bug world: a uniform grid of square cells over the points' bounding
// box, rebuilt from scratch by a counting sort (count per cell, prefix sum, scatter), in flat
// arrays that a rebuild reuses. Row-major cells make a scan of neighbouring cells one contiguous
// span per row. A brute-force search is the reference the tests compare it with.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "math_types.h"

namespace motionlab {

// Where the cells are: cell (column, row) covers [originX + column * cellSize, ... + cellSize)
// by [originY + row * cellSize, ...), and cells are numbered row by row.
struct GridLayout {
    double originX = 0.0, originY = 0.0;
    double cellSize = 1.0;
    double inverseCellSize = 1.0;  // 1 / cellSize: indices multiply rather than divide
    std::uint32_t columns = 1, rows = 1;

    std::size_t cellCount() const { return std::size_t{columns} * rows; }
    // The column (or row) of coordinate v, clamped to the grid. Monotonic in v, and computed the
    // same way for building and for searching, which is all the search needs.
    static std::uint32_t index(double v, double origin, double inverseCellSize,
                               std::uint32_t count) {
        const double cell = (v - origin) * inverseCellSize;
        if (!(cell > 0.0)) return 0;  // also NaN
        if (cell >= static_cast<double>(count - 1)) return count - 1;
        return static_cast<std::uint32_t>(cell);  // truncation: floor for cell > 0
    }
    std::uint32_t cellOf(double x, double y) const {
        return index(y, originY, inverseCellSize, rows) * columns +
               index(x, originX, inverseCellSize, columns);
    }
};

struct UniformGrid {
    GridLayout layout;
    std::vector<std::uint32_t> cellStart;  // cellCount() + 1 offsets into items
    std::vector<std::uint32_t> items;      // point indices by cell; within a cell, increasing
    std::vector<std::uint32_t> slotOf;     // the inverse: items[slotOf[i]] == i
    // Scratch of the counting sort, kept so that a rebuild allocates nothing.
    std::vector<std::uint32_t> cellOfPoint;
    std::vector<std::uint32_t> chunkOffsets;
};

// Rebuilds grid over points with square cells of side minCellSize, or larger when the points
// spread so far that the cells would outnumber max(1024, 4 x points): the search stays correct
// for any radius up to the cell size, and memory stays proportional to the points. singleCell
// puts every point in one cell: the brute-force search through the same code. Uses up to
// threads threads (1 below a few hundred points); the result does not depend on it. Points
// must be finite. Allocates only when the grid outgrows its buffers.
void buildGrid(UniformGrid& grid, std::span<const Vec2> points, double minCellSize, int threads,
               bool singleCell = false);

// Calls visit(slot) for every slot of grid.items in the cells that the square of half-side
// radius around (x, y) touches: every point within radius, and some beyond, which the caller
// tests. At most 3 x 3 cells while radius <= cellSize. Visits rows in order, each row one span.
template <class Visit>
void forEachCandidate(const UniformGrid& grid, double x, double y, double radius, Visit&& visit) {
    const GridLayout& g = grid.layout;
    // A hair wider than radius, so that rounding never drops a point at the edge of a cell.
    const double r = radius * (1.0 + 0x1.0p-40);
    const std::uint32_t c0 = GridLayout::index(x - r, g.originX, g.inverseCellSize, g.columns);
    const std::uint32_t c1 = GridLayout::index(x + r, g.originX, g.inverseCellSize, g.columns);
    const std::uint32_t r0 = GridLayout::index(y - r, g.originY, g.inverseCellSize, g.rows);
    const std::uint32_t r1 = GridLayout::index(y + r, g.originY, g.inverseCellSize, g.rows);
    for (std::uint32_t row = r0; row <= r1; ++row) {
        const std::size_t first = std::size_t{row} * g.columns;
        const std::uint32_t begin = grid.cellStart[first + c0];
        const std::uint32_t end = grid.cellStart[first + c1 + 1];
        for (std::uint32_t slot = begin; slot < end; ++slot)
            visit(slot);
    }
}

// The indices of points strictly within radius of p (|q - p|^2 < radius^2), in increasing order,
// into out: through the grid, and by testing every point. The tests compare the two.
void gridNeighbours(const UniformGrid& grid, std::span<const Vec2> points, Vec2 p, double radius,
                    std::vector<std::uint32_t>& out);
void bruteForceNeighbours(std::span<const Vec2> points, Vec2 p, double radius,
                          std::vector<std::uint32_t>& out);

}  // namespace motionlab
