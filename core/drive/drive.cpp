// [SECTION] Arcs of twists
// [SECTION] Paths
// [SECTION] The drive
#include "drive/drive.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>

#include "bugs/sin_cos.h"
#include "math/series.h"

namespace motionlab {

namespace {

// [SECTION] Arcs of twists
//
// A twist turns the frame by angle a about a fixed centre, so the origin moves from O0 to O1 on
// a circle arc that turns by a (a line when a = 0), at a uniform rate: after a fraction f of the
// twist it has covered f of the arc. With d = O1 - O0 the chord and L the arc's length,
// |d| = L sinc(a/2), and the chord from O0 to the point at fraction f has length f L sinc(f a/2)
// and the direction of d turned by (f - 1) a/2. Written so, neither formula needs the centre,
// which flies off to infinity as a goes to 0: both hold through a = 0 and are exact at a = pi.

double sincOf(double x) {
    return detail::sinc(x, sinCos(x).sin);
}

// The length of the arc from O0 to O1 turning by a.
double arcLength(Vec2 d, double a) {
    return std::sqrt(d.x * d.x + d.y * d.y) / sincOf(0.5 * a);
}

// The point at fraction f in [0, 1] of the arc from o0 turning by a with chord d.
Vec2 arcPoint(Vec2 o0, Vec2 d, double a, double f) {
    const double scale = f * sincOf(0.5 * f * a) / sincOf(0.5 * a);
    const SinCos turn = sinCos(0.5 * (f - 1.0) * a);
    return Vec2(o0.x + scale * (turn.cos * d.x - turn.sin * d.y),
                o0.y + scale * (turn.sin * d.x + turn.cos * d.y));
}

}  // namespace

// [SECTION] Paths

Vec2 pathPoint(const DrivenPath& path, double s) {
    const std::span<const Pose2> keys = path.polytwist.keyPoses();
    if (keys.empty()) return Vec2(0.0, 0.0);
    const double length = path.length();
    if (std::isnan(s)) s = 0.0;
    if (!(length > 0.0)) return keys.front().O;
    if (path.closed()) {
        s = std::fmod(s, length);  // exact
        if (s < 0.0) s += length;
    } else if (s >= length) {
        return keys.back().O;
    }
    if (!(s > 0.0)) return keys.front().O;
    // The segment s falls in: the last k with arcLength[k] <= s. It is never one of zero length,
    // since s < arcLength[k + 1].
    const auto end = path.arcLength.end() - 1;
    const auto k = static_cast<std::size_t>(std::upper_bound(path.arcLength.begin(), end, s) -
                                            path.arcLength.begin()) -
                   1;
    const double begin = path.arcLength[k];
    const double f = std::min((s - begin) / (path.arcLength[k + 1] - begin), 1.0);
    const Vec2 o0 = keys[k].O;
    const Vec2 o1 = keys[(k + 1) % keys.size()].O;
    return arcPoint(o0, o1 - o0, path.polytwist.twist(static_cast<int>(k)).angle, f);
}

// [SECTION] The drive

Drive makeDrive(const BugWorldSpec& spec) {
    Drive drive;
    std::vector<Pose2> keys;
    for (std::size_t i = 0; i < spec.bugs.size(); ++i) {
        const std::optional<BugPath>& bugPath = spec.bugs[i].path;
        if (!bugPath) continue;
        keys.clear();
        for (const PathKeyPose& k : bugPath->keyPoses)
            keys.push_back(Pose2{k.position, k.heading});
        DrivenPath path;
        path.bug = i;
        path.polytwist = Polytwist(keys, bugPath->closed);
        path.speed = bugPath->speed;
        const int segments = path.polytwist.segmentCount();
        path.arcLength.reserve(static_cast<std::size_t>(segments) + 1);
        path.arcLength.push_back(0.0);
        for (int k = 0; k < segments; ++k) {
            const Vec2 o0 = keys[static_cast<std::size_t>(k)].O;
            const Vec2 o1 = keys[static_cast<std::size_t>(k + 1) % keys.size()].O;
            path.arcLength.push_back(path.arcLength.back() +
                                     arcLength(o1 - o0, path.polytwist.twist(k).angle));
        }
        drive.paths.push_back(std::move(path));
    }
    drive.recording = spec.recording;
    return drive;
}

void applyDrive(const Drive& drive, BugWorld& world, double dt) {
    const double step = static_cast<double>(world.step);
    for (const DrivenPath& path : drive.paths)
        setTarget(world, path.bug, pathPoint(path, path.speed * dt * step));
    if (drive.recording && world.step >= 0 &&
        static_cast<std::uint64_t>(world.step) < drive.recording->targets.size())
        setTarget(world, drive.recording->bug,
                  drive.recording->targets[static_cast<std::size_t>(world.step)]);
}

}  // namespace motionlab
