// What drives a world's controlled bugs from outside its step (docs/bugs.md, "Paths and
// recordings"): the paths they follow and a recording of a user's steering, turned into targets
// that are set before each stepWorld. The editor and motionlab-cli simulate share it, so that a
// preset's world reaches the same state (and state hash) in both.
// [SECTION] Paths
// [SECTION] The drive
//
// Usage, with spec valid (validate(spec)) and params = spec.params():
//   const Drive drive = makeDrive(spec);      // again whenever the spec changes
//   BugWorld world = makeWorld(spec);
//   for (each step) { applyDrive(drive, world, params.dt); stepWorld(world, params); }
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "bugs/spec.h"
#include "bugs/world.h"
#include "math/types.h"
#include "motion/polytwist.h"

namespace motionlab {

// [SECTION] Paths

// A bug's path (BugPath), built to be walked by arc length: its key poses joined by a Polytwist,
// the lecture's 2D polyscrew, and the arc length of the path of the twists' origin at each key
// pose. A twist moves the origin on a circle arc about its centre (a line for a pure
// translation), so the lengths are exact closed forms: |chord| / sinc(angle / 2).
struct DrivenPath {
    std::size_t bug = 0;  // the id of the bug it drives
    Polytwist polytwist;  // key poses, twists and their centres, for drawing
    double speed = 0.0;   // length per frame along the path
    // arcLength[k]: the length of the origin's path from key pose 0 to the start of segment k;
    // segmentCount() + 1 entries, the last the whole length (0 when every key pose is at the
    // same point).
    std::vector<double> arcLength;

    bool closed() const { return polytwist.closed(); }
    double length() const { return arcLength.empty() ? 0.0 : arcLength.back(); }
};

// The point at arc length s along the path of the twists' origin from key pose 0: wrapped round
// a closed path (s modulo its length), held at the first or last key pose of an open one outside
// [0, length]. On the arc (or line) of the segment s falls in; the sine and cosine are the bug
// world's (bugs/sin_cos.h), so the point does not depend on the C library. A NaN is taken as 0.
// O(log key poses), about 40 flops and three sines; allocates nothing.
Vec2 pathPoint(const DrivenPath& path, double s);

// [SECTION] The drive

// Everything that drives a world from outside its step, built once from a spec.
struct Drive {
    std::vector<DrivenPath> paths;          // one per bug that has a path, in increasing id
    std::optional<BugRecording> recording;  // the spec's, copied
};

// The drive of a valid spec (validate(spec)): the Polytwist and arc lengths of every bug's path
// (whatever its behaviour: a bug that is not controlled keeps its target unused), and the
// recording. O(path key poses + recorded steps).
Drive makeDrive(const BugWorldSpec& spec);

// Sets the targets that the drive gives for the world's current step k = world.step, before
// stepWorld(world, params) with dt = params.dt:
// - each path's bug: the point at arc length speed x dt x k along it (pathPoint), by setTarget;
// - the recorded bug, while k < the recording's size: entry k (setTarget; none clears the
//   target). After the last entry the target stays as the last one left it.
// Bugs the world does not have are skipped. O(paths x log key poses); allocates nothing.
void applyDrive(const Drive& drive, BugWorld& world, double dt);

}  // namespace motionlab
