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
#include <openvdb/tools/Interpolation.h>
#include <openvdb/tools/LevelSetMeasure.h>
#include <openvdb/tools/MeshToVolume.h>
#include <openvdb/tools/SignedFloodFill.h>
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

// The object's level set is sampled this many times finer than the world grid: trilinear
// interpolation rounds the object's sharp edges by a fraction of its spacing, and a finer
// object grid leaves that much less (docs/sweep.md).
constexpr int kObjectRefinement = 2;

// The object's level set, built once in its own coordinates, and its band voxels as flat data
// for the resampling sweep.
struct ObjectLevelSet {
    FloatGrid::Ptr grid;       // object coordinates, voxel h / kObjectRefinement
    std::vector<Vec3> voxels;  // index coordinates of the voxels with |phi| < (halfWidth + 1/2) h
    bool hasInterior = false;  // some voxel centre is inside the object
};

// The band of the object's grid reaches (halfWidth + 1) h: the list's voxels are within
// (halfWidth + 1/2) h of the surface, and trilinear sampling reads one more object voxel.
ObjectLevelSet makeObjectLevelSet(const TriMesh& object, double voxel, int halfWidth,
                                  const std::vector<openvdb::Vec3I>& triangles) {
    ObjectLevelSet level;
    std::vector<openvdb::Vec3s> points;
    const openvdb::math::Transform::Ptr transform =
        openvdb::math::Transform::createLinearTransform(voxel / kObjectRefinement);
    level.grid =
        placedLevelSet(object, Pose::identity(), *transform,
                       static_cast<float>((halfWidth + 1) * kObjectRefinement), points, triangles);
    const float within = static_cast<float>((halfWidth + 0.5) * voxel);
    for (auto it = level.grid->tree().cbeginValueOn(); it; ++it) {
        if (!it.isVoxelValue()) continue;
        const float value = *it;
        if (value < 0.0f) level.hasInterior = true;
        const openvdb::Coord c = it.getCoord();
        if (std::abs(value) < within) level.voxels.emplace_back(c.x(), c.y(), c.z());
    }
    return level;
}

// Writes min(current, phi) into sum at the world voxels within the band of the object placed at
// pose, phi the object's level set sampled (trilinear) at the world voxel's centre taken back to
// object coordinates. Each world voxel is written from the object voxels nearest to its centre's
// preimage (one, or several at a tie: the min makes that harmless): the object grid is at least
// sqrt(3) times finer, so every world voxel has an object voxel within half a world voxel of its
// preimage (0.433 h at twice finer), and that object voxel is in the list whenever the world
// voxel is in the band. In index units, with f = kObjectRefinement: the object voxel c lands at
// q = O / h + R c / f, the world voxel w = round(q) has the preimage c + f R^T (w - q).
void resampleInto(const ObjectLevelSet& level, const Pose& pose, double voxel, float background,
                  FloatGrid::Accessor& sum, FloatGrid::ConstAccessor& object) {
    constexpr double f = kObjectRefinement;
    constexpr double kClaim = 0.5 + 1e-9;  // ties are claimed by both sides: no voxel is missed
    const Vec3 origin = pose.O / voxel;
    const Vec3 I = pose.I / f, J = pose.J / f, K = pose.K / f;
    for (const Vec3& c : level.voxels) {
        const Vec3 q = origin + c.x * I + c.y * J + c.z * K;
        const Vec3 w(std::floor(q.x + 0.5), std::floor(q.y + 0.5), std::floor(q.z + 0.5));
        const Vec3 d = w - q;
        // f R^T d: the preimage's offset from c, in object voxels.
        const double ex = f * f * glm::dot(I, d), ey = f * f * glm::dot(J, d),
                     ez = f * f * glm::dot(K, d);
        if (std::abs(ex) > kClaim || std::abs(ey) > kClaim || std::abs(ez) > kClaim) continue;
        const float phi = openvdb::tools::BoxSampler::sample(
            object, openvdb::Vec3R(c.x + ex, c.y + ey, c.z + ez));
        if (!(std::abs(phi) < background)) continue;
        const openvdb::Coord wc(static_cast<int>(w.x), static_cast<int>(w.y),
                                static_cast<int>(w.z));
        if (phi < sum.getValue(wc)) sum.setValue(wc, phi);
    }
}

// The union of the level sets of poses[begin, end), in order; nullptr when cancelled. The
// resampled union is not sign-filled yet (every inactive value is +background).
FloatGrid::Ptr unionOfRange(const TriMesh& object, const ObjectLevelSet* level,
                            std::span<const Pose> poses, std::size_t begin, std::size_t end,
                            const openvdb::math::Transform::Ptr& transform, float halfWidth,
                            const std::vector<openvdb::Vec3I>& triangles,
                            const std::atomic<bool>& cancel) {
    const double voxel = transform->voxelSize()[0];
    const float background = static_cast<float>(halfWidth * voxel);
    if (level) {
        FloatGrid::Ptr sum = FloatGrid::create(background);
        sum->setTransform(transform);
        sum->setGridClass(openvdb::GRID_LEVEL_SET);
        FloatGrid::Accessor accessor = sum->getAccessor();
        FloatGrid::ConstAccessor objectAccessor = level->grid->getConstAccessor();
        for (std::size_t i = begin; i < end; ++i) {
            if (cancel.load(std::memory_order_relaxed)) return nullptr;
            resampleInto(*level, poses[i], voxel, background, accessor, objectAccessor);
        }
        return sum;
    }
    std::vector<openvdb::Vec3s> points;
    FloatGrid::Ptr sum;
    for (std::size_t i = begin; i < end; ++i) {
        if (cancel.load(std::memory_order_relaxed)) return nullptr;
        FloatGrid::Ptr grid =
            placedLevelSet(object, poses[i], *transform, halfWidth, points, triangles);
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

std::string noVolume(double voxel) {
    return "object: encloses no voxel at voxel " + text::formatNumber(voxel) +
           ": an object thinner than about a voxel vanishes (a smaller voxel keeps it)";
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

        const bool resample = settings.method == SweepMethod::ResampleObject;
        ObjectLevelSet level;
        if (resample) {
            level = makeObjectLevelSet(object, settings.voxel, settings.halfWidth, triangles);
            if (!level.hasInterior) {
                result.error = noVolume(settings.voxel);
                return result;
            }
        }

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
                    blocks[b] = unionOfRange(object, resample ? &level : nullptr, poses, begin,
                                             std::min(chunkEnd, begin + perBlock), transform,
                                             halfWidth, triangles, cancel);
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
        // The resampled union holds the band alone: the sign of the voxels beyond it comes from
        // the band around them (every voxel within the band of the union's boundary is within
        // the band of a sample that contains it, or is outside them all).
        if (resample) openvdb::tools::signedFloodFill(sum->tree());
        openvdb::tools::pruneLevelSet(sum->tree());

        result.volume = openvdb::tools::levelSetVolume(*sum, true);
        result.area = openvdb::tools::levelSetArea(*sum, true);
        TriMesh boundary = boundaryMesh(*sum, settings.adaptivity);
        if (boundary.triangles.empty() || !(result.volume > 0.0)) {
            result.volume = result.area = 0.0;
            result.error = noVolume(settings.voxel);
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
