#include "bug_grid.h"

#include <algorithm>
#include <array>
#include <limits>

#include "parallel.h"

namespace motionlab {

namespace {

// Below this many points one thread builds the grid: waking the others costs more.
constexpr std::size_t kParallelPoints = 4096;
constexpr std::size_t kMinMaxCells = 1024;
// The most chunks the points are split into (one per thread).
constexpr int kMaxChunks = 64;

struct Bounds {
    double minX, minY, maxX, maxY;
};

// min and max are exact, so the bounds do not depend on how the points are shared out.
Bounds boundsOf(std::span<const Vec2> points, int chunks) {
    const double inf = std::numeric_limits<double>::infinity();
    std::array<Bounds, kMaxChunks> partial;
    partial.fill(Bounds{inf, inf, -inf, -inf});
    const std::size_t n = points.size();
    const auto count = static_cast<std::size_t>(chunks);
    parallelFor(count, chunks, [&](std::size_t c) {
        Bounds& b = partial[c];
        for (std::size_t i = chunkBegin(n, count, c); i < chunkBegin(n, count, c + 1); ++i) {
            b.minX = std::min(b.minX, points[i].x);
            b.maxX = std::max(b.maxX, points[i].x);
            b.minY = std::min(b.minY, points[i].y);
            b.maxY = std::max(b.maxY, points[i].y);
        }
    });
    Bounds all = partial[0];
    for (std::size_t c = 1; c < count; ++c) {
        all.minX = std::min(all.minX, partial[c].minX);
        all.maxX = std::max(all.maxX, partial[c].maxX);
        all.minY = std::min(all.minY, partial[c].minY);
        all.maxY = std::max(all.maxY, partial[c].maxY);
    }
    return all;
}

// Cells of at least minCellSize, doubled until there are at most maxCells of them.
GridLayout layoutFor(const Bounds& b, double minCellSize, std::size_t maxCells) {
    GridLayout layout;
    layout.originX = b.minX;
    layout.originY = b.minY;
    const double width = b.maxX - b.minX, height = b.maxY - b.minY;
    double cell = minCellSize;
    for (;;) {
        // Counted as index() counts, so that the farthest point falls in the last cell.
        const double columns = std::floor(width * (1.0 / cell)) + 1.0;
        const double rows = std::floor(height * (1.0 / cell)) + 1.0;
        if (columns * rows <= static_cast<double>(maxCells)) {
            layout.cellSize = cell;
            layout.inverseCellSize = 1.0 / cell;
            layout.columns = static_cast<std::uint32_t>(columns);
            layout.rows = static_cast<std::uint32_t>(rows);
            return layout;
        }
        cell *= 2.0;
    }
}

}  // namespace

void buildGrid(UniformGrid& grid, std::span<const Vec2> points, double minCellSize, int threads,
               bool singleCell) {
    const std::size_t n = points.size();
    const int chunks = n >= kParallelPoints ? std::clamp(threads, 1, kMaxChunks) : 1;
    if (n == 0 || singleCell) {
        grid.layout = GridLayout{};
        if (n > 0) {
            const Bounds b = boundsOf(points, chunks);
            grid.layout.originX = b.minX;
            grid.layout.originY = b.minY;
            // One cell that covers everything, whatever radius is asked for.
            grid.layout.cellSize = std::numeric_limits<double>::infinity();
            grid.layout.inverseCellSize = 0.0;
        }
        grid.cellStart.assign({0, static_cast<std::uint32_t>(n)});
        grid.items.resize(n);
        grid.slotOf.resize(n);
        for (std::size_t i = 0; i < n; ++i)
            grid.items[i] = grid.slotOf[i] = static_cast<std::uint32_t>(i);
        return;
    }
    const std::size_t maxCells = std::max(kMinMaxCells, 4 * n);
    grid.layout = layoutFor(boundsOf(points, chunks), minCellSize, maxCells);
    const GridLayout& layout = grid.layout;
    const std::size_t cells = layout.cellCount();
    // Room for the most cells this many points can have, so that a world spreading out (its
    // bounding box growing) does not make a rebuild allocate.
    grid.cellStart.reserve(maxCells + 1);
    grid.chunkOffsets.reserve(maxCells * static_cast<std::size_t>(chunks));

    // Counting sort, stable: the points of a cell keep their order. Chunk c of the points counts
    // into its own row of chunkOffsets; the prefix sum runs over (cell, chunk), so chunk c's
    // points of a cell land after chunk c - 1's. Every chunking gives the same stable order.
    grid.cellOfPoint.resize(n);
    grid.chunkOffsets.assign(cells * static_cast<std::size_t>(chunks), 0);
    grid.items.resize(n);
    grid.slotOf.resize(n);
    grid.cellStart.resize(cells + 1);
    const auto count = static_cast<std::size_t>(chunks);
    parallelFor(count, chunks, [&](std::size_t c) {
        std::uint32_t* counts = grid.chunkOffsets.data() + c * cells;
        for (std::size_t i = chunkBegin(n, count, c); i < chunkBegin(n, count, c + 1); ++i) {
            const std::uint32_t cell = layout.cellOf(points[i].x, points[i].y);
            grid.cellOfPoint[i] = cell;
            ++counts[cell];
        }
    });
    std::uint32_t running = 0;
    for (std::size_t cell = 0; cell < cells; ++cell) {
        grid.cellStart[cell] = running;
        for (std::size_t c = 0; c < count; ++c) {
            std::uint32_t& slot = grid.chunkOffsets[c * cells + cell];
            const std::uint32_t inCell = slot;
            slot = running;
            running += inCell;
        }
    }
    grid.cellStart[cells] = running;
    parallelFor(count, chunks, [&](std::size_t c) {
        std::uint32_t* offsets = grid.chunkOffsets.data() + c * cells;
        for (std::size_t i = chunkBegin(n, count, c); i < chunkBegin(n, count, c + 1); ++i) {
            const std::uint32_t slot = offsets[grid.cellOfPoint[i]]++;
            grid.items[slot] = static_cast<std::uint32_t>(i);
            grid.slotOf[i] = slot;
        }
    });
}

void gridNeighbours(const UniformGrid& grid, std::span<const Vec2> points, Vec2 p, double radius,
                    std::vector<std::uint32_t>& out) {
    out.clear();
    const double r2 = radius * radius;
    forEachCandidate(grid, p.x, p.y, radius, [&](std::uint32_t slot) {
        const std::uint32_t i = grid.items[slot];
        const double dx = points[i].x - p.x, dy = points[i].y - p.y;
        if (dx * dx + dy * dy < r2) out.push_back(i);
    });
    std::sort(out.begin(), out.end());
}

void bruteForceNeighbours(std::span<const Vec2> points, Vec2 p, double radius,
                          std::vector<std::uint32_t>& out) {
    out.clear();
    const double r2 = radius * radius;
    for (std::size_t i = 0; i < points.size(); ++i) {
        const double dx = points[i].x - p.x, dy = points[i].y - p.y;
        if (dx * dx + dy * dy < r2) out.push_back(static_cast<std::uint32_t>(i));
    }
}

}  // namespace motionlab
