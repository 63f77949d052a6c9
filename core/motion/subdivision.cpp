#include "motion/subdivision.h"

#include <array>

#include "math/parallel.h"
#include "math/rigid.h"

namespace motionlab {

namespace {

// Levels with fewer poses than this run on one thread: below it, waking the second thread
// costs more than it saves.
constexpr std::size_t kParallelPoses = 256;

using Blend = Rigid (*)(const Rigid& a, double t, const Rigid& b);

Blend blendFor(Interpolation interpolation) {
    return interpolation == Interpolation::Screw ? static_cast<Blend>(screwBlend)
                                                 : static_cast<Blend>(decoupledBlend);
}

// One level of J_s subdivision of v (at least two transforms), written to out (which must not
// alias v): a closed loop of n poses gives 2n, an open motion 2n - 1. S is the two-pose average,
// the screw or lerp + slerp. Open motions keep their first and last pose; the missing
// neighbours beyond them are phantom poses extrapolated by the end screws, S(V_0, -1, V_1) and
// S(V_{n-1}, -1, V_{n-2}).
void refineLevel(std::span<const Rigid> v, bool closed, double s, Blend S,
                 std::vector<Rigid>& out) {
    const std::size_t n = v.size();
    const std::size_t edges = closed ? n : n - 1;
    const std::size_t count = closed ? 2 * n : 2 * n - 1;
    out.resize(count);

    // Neighbours of the ends of an open motion: the end screws extrapolated one step back.
    Rigid before, after;
    if (!closed) {
        before = S(v[0], -1.0, v[1]);
        after = S(v[n - 1], -1.0, v[n - 2]);
    }
    // v[i] for i in [-1, n + 1], wrapping (closed) or through the phantoms (open).
    const auto at = [&](std::ptrdiff_t i) -> const Rigid& {
        const std::ptrdiff_t size = static_cast<std::ptrdiff_t>(n);
        if (closed) return v[static_cast<std::size_t>((i + size) % size)];
        if (i < 0) return before;
        if (i >= size) return after;
        return v[static_cast<std::size_t>(i)];
    };

    const double edgeParameter = 1.0 + (1.0 - s) / 8.0;
    // Each phase writes disjoint elements from inputs of earlier phases, so both cores may share
    // a level without changing any result. Small levels stay on one thread.
    const int threads = n >= kParallelPoses ? defaultThreadCount() : 1;
    parallelRegion(threads, [&](const ParallelTeam& team) {
        // Split: M_ij = S(V_i, 1/2, V_j), kept in the edge slots until the edge poses replace them.
        team.forEach(edges, [&](std::size_t e) {
            out[2 * e + 1] = S(v[e], 0.5, at(static_cast<std::ptrdiff_t>(e) + 1));
        });
        // Vertices: V_j' = S(V_j, s/2, S(M_ij, 1/2, M_jk)); the ends of an open motion stay.
        team.forEach(n, [&](std::size_t j) {
            if (s == 0.0 || (!closed && (j == 0 || j == n - 1))) {
                out[2 * j] = v[j];
            } else {
                const Rigid& previousMid = out[(2 * j + count - 1) % count];
                const Rigid& nextMid = out[2 * j + 1];
                out[2 * j] = S(v[j], 0.5 * s, S(previousMid, 0.5, nextMid));
            }
        });
        // Edges: F_ij = S(L_ij, 9/8, M_ij) with L_ij = S(V_h, 1/2, V_k), and E_ij = S(F_ij, s,
        // M_ij). F_ij lies on the screw from L_ij through M_ij, so E_ij does too: with
        // D = M_ij L_ij^-1, F_ij = D^(1/8) M_ij and E_ij = (D^(-1/8))^s F_ij = D^((1-s)/8) M_ij
        // = S(L_ij, 1 + (1-s)/8, M_ij), one screw instead of two (D^(1/8) turns by at most
        // pi/8, so no branch of the logarithm is crossed). For s = 1 (B-spline) E_ij = M_ij,
        // already in place.
        if (s != 1.0) {
            team.forEach(edges, [&](std::size_t e) {
                const std::ptrdiff_t i = static_cast<std::ptrdiff_t>(e);
                Rigid& mid = out[2 * e + 1];
                mid = S(S(at(i - 1), 0.5, at(i + 2)), edgeParameter, mid);
            });
        }
    });
}

void toRigid(std::span<const Pose> poses, std::vector<Rigid>& out) {
    out.resize(poses.size());
    for (std::size_t i = 0; i < poses.size(); ++i)
        out[i] = Rigid::fromPose(poses[i]);
}

void toPoses(std::span<const Rigid> transforms, std::vector<Pose>& out) {
    out.resize(transforms.size());
    for (std::size_t i = 0; i < transforms.size(); ++i)
        out[i] = transforms[i].toPose();
}

}  // namespace

double tweakParameter(const SubdivisionSettings& settings) {
    switch (settings.scheme) {
        case Scheme::FourPoint:
            return kFourPointS;
        case Scheme::Jarek:
            return kJarekS;
        case Scheme::BSpline:
            return kBSplineS;
        case Scheme::JSpline:
            return settings.s;
        case Scheme::Polyscrew:
            break;
    }
    return kFourPointS;
}

void subdivide(std::span<const Pose> keyPoses, bool closed, const SubdivisionSettings& settings,
               Interpolation interpolation, std::vector<Pose>& out,
               SubdivisionWorkspace& workspace) {
    const int levels = settings.scheme == Scheme::Polyscrew ? 0 : settings.levels;
    if (levels <= 0 || keyPoses.size() < 2) {
        out.assign(keyPoses.begin(), keyPoses.end());
        return;
    }
    const Blend S = blendFor(interpolation);
    std::vector<Rigid>& current = workspace.current;
    std::vector<Rigid>& next = workspace.next;
    toRigid(keyPoses, current);
    if (!closed && keyPoses.size() == 2) {
        // Every J_s rule keeps two points on their line; for two poses the refined poses are the
        // one screw (or lerp + slerp) between them, evenly sampled. The general rules would
        // average phantom poses three steps apart, which wraps past a half-turn as soon as the
        // two key poses differ by more than pi/3.
        const std::size_t count = refinedPoseCount(2, false, settings);
        next.resize(count);
        for (std::size_t i = 0; i < count; ++i) {
            next[i] =
                S(current[0], static_cast<double>(i) / static_cast<double>(count - 1), current[1]);
        }
        toPoses(next, out);
    } else {
        const double s = tweakParameter(settings);
        for (int level = 0; level < levels; ++level) {
            refineLevel(current, closed, s, S, next);
            std::swap(current, next);
        }
        toPoses(current, out);
        // Key poses the rules keep (every vertex for the 4-point scheme) come back bit for bit,
        // not through the quaternion round trip.
        if (s == 0.0) {
            for (std::size_t j = 0; j < keyPoses.size(); ++j)
                out[j << levels] = keyPoses[j];
        }
    }
    if (!closed) {
        out.front() = keyPoses.front();
        out.back() = keyPoses.back();
    }
}

}  // namespace motionlab
