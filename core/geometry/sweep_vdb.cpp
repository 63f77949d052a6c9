// The swept region as OpenVDB level sets: one narrow-band level set of the object per sample
// pose (tools::meshToLevelSet), their union (tools::csgUnion), its boundary
// (tools::volumeToMesh), volume and area (tools::levelSetVolume, levelSetArea). The only file
// that includes OpenVDB, whose headers take long to compile.
#include "geometry/sweep_vdb.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <limits>
#include <mutex>
#include <new>
#include <string>
#include <thread>
#include <vector>

#include <openvdb/openvdb.h>
#include <openvdb/tools/Composite.h>
#include <openvdb/tools/LevelSetMeasure.h>
#include <openvdb/tools/MeshToVolume.h>
#include <openvdb/tools/VolumeToMesh.h>
#include <tbb/parallel_for.h>

#include "text/format.h"

namespace motionlab::detail {

namespace {

using openvdb::FloatGrid;

// The level set of the object placed at pose, on the world grid of transform.
FloatGrid::Ptr placedLevelSet(const TriMesh& object, const Pose& pose,
                              const openvdb::math::Transform& transform, float halfWidth,
                              std::vector<openvdb::Vec3s>& points,
                              const std::vector<openvdb::Vec3I>& triangles) {
    points.resize(object.positions.size());
    for (std::size_t i = 0; i < object.positions.size(); ++i) {
        const Vec3 p = pose.transformPoint(object.positions[i]);
        points[i] = openvdb::Vec3s(static_cast<float>(p.x), static_cast<float>(p.y),
                                   static_cast<float>(p.z));
    }
    return openvdb::tools::meshToLevelSet<FloatGrid>(transform, points, triangles, halfWidth);
}

// The union of the level sets of poses[begin, end), in order; nullptr when cancelled.
FloatGrid::Ptr unionOfRange(const TriMesh& object, std::span<const Pose> poses, std::size_t begin,
                            std::size_t end, const openvdb::math::Transform& transform,
                            float halfWidth, const std::vector<openvdb::Vec3I>& triangles,
                            const std::atomic<bool>& cancel) {
    std::vector<openvdb::Vec3s> points;
    FloatGrid::Ptr sum;
    for (std::size_t i = begin; i < end; ++i) {
        if (cancel.load(std::memory_order_relaxed)) return nullptr;
        FloatGrid::Ptr grid =
            placedLevelSet(object, poses[i], transform, halfWidth, points, triangles);
        if (!sum)
            sum = grid;
        else
            openvdb::tools::csgUnion(*sum, *grid, /*prune=*/false);
    }
    return sum;
}

// The boundary of the level set as an outward, counter-clockwise triangle mesh: volumeToMesh's
// quads split along a diagonal, each triangle flipped when the mesh's signed volume is negative.
TriMesh boundaryMesh(const FloatGrid& grid, double adaptivity) {
    std::vector<openvdb::Vec3s> points;
    std::vector<openvdb::Vec3I> triangles;
    std::vector<openvdb::Vec4I> quads;
    openvdb::tools::volumeToMesh(grid, points, triangles, quads, 0.0, adaptivity);
    TriMesh mesh;
    mesh.positions.reserve(points.size());
    for (const openvdb::Vec3s& p : points)
        mesh.positions.emplace_back(p.x(), p.y(), p.z());
    mesh.triangles.reserve(triangles.size() + 2 * quads.size());
    auto index = [](openvdb::Index32 i) { return static_cast<std::int32_t>(i); };
    for (const openvdb::Vec3I& t : triangles)
        mesh.triangles.push_back({index(t[0]), index(t[1]), index(t[2])});
    for (const openvdb::Vec4I& q : quads) {
        mesh.triangles.push_back({index(q[0]), index(q[1]), index(q[2])});
        mesh.triangles.push_back({index(q[0]), index(q[2]), index(q[3])});
    }
    double signedVolume = 0.0;
    for (const std::array<std::int32_t, 3>& t : mesh.triangles) {
        const Vec3& a = mesh.positions[static_cast<std::size_t>(t[0])];
        const Vec3& b = mesh.positions[static_cast<std::size_t>(t[1])];
        const Vec3& c = mesh.positions[static_cast<std::size_t>(t[2])];
        signedVolume += glm::dot(a, glm::cross(b, c));
    }
    if (signedVolume < 0.0)
        for (std::array<std::int32_t, 3>& t : mesh.triangles)
            std::swap(t[1], t[2]);
    mesh.deriveEdges();
    return mesh;
}

std::once_flag initialized;

}  // namespace

SweepResult sweepLevelSets(const TriMesh& object, std::span<const Pose> poses,
                           const SweepSettings& settings, const SweepProgress& progress) {
    SweepResult result;
    result.voxel = settings.voxel;
    result.samples = static_cast<int>(poses.size());
    try {
        std::call_once(initialized, [] { openvdb::initialize(); });
        if (object.positions.size() + 2 * object.triangles.size() >
            static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max())) {
            result.error = "object: too many vertices for a level set";
            return result;
        }
        const openvdb::math::Transform::Ptr transform =
            openvdb::math::Transform::createLinearTransform(settings.voxel);
        const float halfWidth = static_cast<float>(settings.halfWidth);
        std::vector<openvdb::Vec3I> triangles;
        triangles.reserve(object.triangles.size());
        for (const std::array<std::int32_t, 3>& t : object.triangles)
            triangles.emplace_back(static_cast<openvdb::Index32>(t[0]),
                                   static_cast<openvdb::Index32>(t[1]),
                                   static_cast<openvdb::Index32>(t[2]));

        // Chunks of samples: the blocks of a chunk are built in parallel, each the union of its
        // consecutive samples; the calling thread unions the blocks, reports progress and asks
        // whether to go on between chunks.
        const std::size_t threads = std::max(1u, std::thread::hardware_concurrency());
        const std::size_t perBlock = 8;
        const std::size_t perChunk = perBlock * threads * 2;
        std::atomic<bool> cancel{false};
        FloatGrid::Ptr sum;
        std::vector<FloatGrid::Ptr> blocks;
        for (std::size_t chunk = 0; chunk < poses.size(); chunk += perChunk) {
            const std::size_t chunkEnd = std::min(poses.size(), chunk + perChunk);
            const std::size_t blockCount = (chunkEnd - chunk + perBlock - 1) / perBlock;
            blocks.assign(blockCount, nullptr);
            std::exception_ptr failure;
            std::mutex failureMutex;
            tbb::parallel_for(std::size_t{0}, blockCount, [&](std::size_t b) {
                try {
                    const std::size_t begin = chunk + b * perBlock;
                    blocks[b] =
                        unionOfRange(object, poses, begin, std::min(chunkEnd, begin + perBlock),
                                     *transform, halfWidth, triangles, cancel);
                } catch (...) {
                    const std::lock_guard lock(failureMutex);
                    failure = std::current_exception();
                    cancel = true;
                }
            });
            if (failure) std::rethrow_exception(failure);
            for (FloatGrid::Ptr& block : blocks) {
                if (!block) continue;
                if (!sum)
                    sum = block;
                else
                    openvdb::tools::csgUnion(*sum, *block, /*prune=*/false);
            }
            if (progress) {
                for (std::size_t i = chunk; i < chunkEnd; ++i) {
                    if (!progress(0.9 * static_cast<double>(i + 1) /
                                  static_cast<double>(poses.size()))) {
                        result.cancelled = true;
                        return result;
                    }
                }
            }
        }
        openvdb::tools::pruneLevelSet(sum->tree());

        result.volume = openvdb::tools::levelSetVolume(*sum, true);
        result.area = openvdb::tools::levelSetArea(*sum, true);
        TriMesh boundary = boundaryMesh(*sum, settings.adaptivity);
        if (boundary.triangles.empty() || !(result.volume > 0.0)) {
            result.volume = result.area = 0.0;
            result.error =
                "object: encloses no voxel at voxel " + text::formatNumber(settings.voxel) +
                ": an open or flat mesh sweeps a surface, not a volume, and an object thinner "
                "than about a voxel vanishes";
            return result;
        }
        result.boundary = std::move(boundary);
        if (progress && !progress(1.0)) {
            result.boundary.reset();
            result.cancelled = true;
        }
        return result;
    } catch (const std::bad_alloc&) {
        result.error = "out of memory while sweeping";
    } catch (const std::exception& e) {
        result.error = std::string("the level sets failed: ") + e.what();
    }
    result.boundary.reset();
    return result;
}

}  // namespace motionlab::detail
