#include "bugs/grid.h"

#include <algorithm>
#include <bit>

#include "math/parallel.h"

namespace motionlab {

namespace {

constexpr std::size_t kMinBuckets = 1024;
// The most chunks the points are split into (one per thread).
constexpr int kMaxChunks = 64;

}  // namespace

void buildGrid(UniformGrid& grid, std::span<const Vec2> points, double cellSize, int threads,
               bool singleCell, std::size_t parallelFrom) {
    const std::size_t n = points.size();
    const int chunks = n >= parallelFrom ? std::clamp(threads, 1, kMaxChunks) : 1;
    GridLayout& layout = grid.layout;
    layout.cellSize = cellSize;
    layout.inverseCellSize = 1.0 / cellSize;
    if (singleCell) {
        layout.columnMask = layout.rowMask = 0;
        layout.columnBits = 0;
    } else {
        const std::size_t buckets = std::bit_ceil(std::max(kMinBuckets, n));
        const int bits = std::countr_zero(buckets);
        layout.columnBits = (bits + 1) / 2;  // W = H, or W = 2H
        layout.columnMask = (std::uint64_t{1} << layout.columnBits) - 1;
        layout.rowMask = (std::uint64_t{1} << (bits - layout.columnBits)) - 1;
    }
    const std::size_t buckets = layout.bucketCount();

    // Counting sort, stable: the points of a bucket keep their order. Chunk c of the points
    // counts into its own row of chunkOffsets; the prefix sum runs over (bucket, chunk), so chunk
    // c's points of a bucket land after chunk c - 1's. Every chunking gives the same order.
    grid.bucketOfPoint.resize(n);
    grid.chunkOffsets.assign(buckets * static_cast<std::size_t>(chunks), 0);
    grid.items.resize(n);
    grid.slotOf.resize(n);
    grid.bucketStart.resize(buckets + 1);
    const auto count = static_cast<std::size_t>(chunks);
    parallelFor(count, chunks, [&](std::size_t c) {
        std::uint32_t* counts = grid.chunkOffsets.data() + c * buckets;
        for (std::size_t i = chunkBegin(n, count, c); i < chunkBegin(n, count, c + 1); ++i) {
            const std::uint32_t bucket = layout.bucketOf(points[i].x, points[i].y);
            grid.bucketOfPoint[i] = bucket;
            ++counts[bucket];
        }
    });
    std::uint32_t running = 0;
    for (std::size_t bucket = 0; bucket < buckets; ++bucket) {
        grid.bucketStart[bucket] = running;
        for (std::size_t c = 0; c < count; ++c) {
            std::uint32_t& slot = grid.chunkOffsets[c * buckets + bucket];
            const std::uint32_t inBucket = slot;
            slot = running;
            running += inBucket;
        }
    }
    grid.bucketStart[buckets] = running;
    parallelFor(count, chunks, [&](std::size_t c) {
        std::uint32_t* offsets = grid.chunkOffsets.data() + c * buckets;
        for (std::size_t i = chunkBegin(n, count, c); i < chunkBegin(n, count, c + 1); ++i) {
            const std::uint32_t slot = offsets[grid.bucketOfPoint[i]]++;
            grid.items[slot] = static_cast<std::uint32_t>(i);
            grid.slotOf[i] = slot;
        }
    });
}

}  // namespace motionlab
