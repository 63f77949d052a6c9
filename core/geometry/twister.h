// Twister (Llamas, Kim, Gargus, Rossignac and Shaw, SIGGRAPH 2003), docs/twister.md: a space
// warp driven by handles. Handle h is grabbed at pose G_h and moved to pose H_h; its twist is
// xi_h = log(H_h G_h^-1) in world coordinates, and a point p moves to exp(sum_h w_h(p) xi_h) p,
// with weights that decay from the handle's grab point c_h to 0 at its radius r_h, equal 1 at its
// own grab point and 0 at the others', and have zero gradient at every grab point.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "geometry/shape.h"
#include "math/pose.h"
#include "math/types.h"
#include "text/field_error.h"

namespace motionlab {

inline constexpr int kMaxTwisterHandles = 8;

// phi(x) = (1 - x^2)^3 for 0 <= x < 1, 0 beyond.
double twisterFalloff(double x);

struct TwisterHandle {
    Pose grab;            // G_h: where the handle was grabbed; its origin is c_h
    Pose current;         // H_h: where it is now
    double radius = 1.0;  // r_h > 0
};

// The first problem of a set of handles (at most kMaxTwisterHandles; each grab and current pose
// valid (Pose::isValid), each radius finite and above 0), its field "handles[1].radius",
// "handles[0].grab", "handles[0].pose"; or none.
std::optional<FieldError> validate(std::span<const TwisterHandle> handles);

// The warp of a set of handles (docs/twister.md): with d_h = |p - c_h| and phi as above,
//   w_h(p) = phi(d_h / r_h) prod_{k != h} d_k^2 / sum_j prod_{k != j} d_k^2,
// which is phi(d / r) for one handle and phi(d_1 / r_1) d_2^2 / (d_1^2 + d_2^2) for two. At a
// grab point w_h = 1 and the others 0, and every weight's gradient vanishes there, so the grab
// point moves to the handle's current position and the warp's Jacobian there is the rotation of
// H_h G_h^-1. Points beyond every radius do not move (bit for bit). Handles grabbed at the same
// point share the weight there (each phi(0) / count). assign() computes the twists once;
// apply() allocates nothing.
class TwisterWarp {
  public:
    // Takes the handles (validate(handles)) and computes their twists; on an error keeps no
    // handle (the identity warp) and returns it. Allocates only when the count grows.
    std::optional<FieldError> assign(std::span<const TwisterHandle> handles);
    int handleCount() const { return static_cast<int>(handles_.size()); }
    const std::vector<TwisterHandle>& handles() const { return handles_; }

    // The weights w_h(p), as many as handles (out.size() >= handleCount()).
    void weights(const Vec3& p, std::span<double> out) const;
    // Where the warp moves p: exp(sum_h w_h(p) xi_h) p. About 60 flops per handle, one sincos.
    Vec3 apply(const Vec3& p) const;
    // out[i] = apply(in[i]) (in and out the same size; they may be the same span), on up to
    // threadCount() threads (fewer than 4096 points: on the caller). The result does not depend on
    // the number of threads. Allocates nothing.
    void apply(std::span<const Vec3> in, std::span<Vec3> out) const;
    // Threads of apply over spans (OpenMP); 0 or less: as many as the machine has.
    void setThreadCount(int threads) { threads_ = threads; }
    int threadCount() const;

    // The twist xi_h = log(H_h G_h^-1) of each handle: exp(xi_h) G_h = H_h.
    struct Twist {
        Vec3 omega{0.0}, v{0.0};  // world coordinates: velocity of x is omega x x + v
    };
    const std::vector<Twist>& twists() const { return twists_; }

  private:
    std::vector<TwisterHandle> handles_;
    std::vector<Twist> twists_;
    int threads_ = 0;
};

// The "twister" section of a preset (docs/presets.md, "Twister"): the mesh and its handles.
struct TwisterHandleSpec {
    Vec3 grabPosition{0.0, 0.0, 0.0};
    Quat grabRotation{1.0, 0.0, 0.0, 0.0};  // (w, x, y, z); unit
    Vec3 position{0.0, 0.0, 0.0};           // the handle's current pose
    Quat rotation{1.0, 0.0, 0.0, 0.0};
    double radius = 1.0;

    bool operator==(const TwisterHandleSpec&) const = default;
    // The spec of a handle (rotations as Pose::rotation gives them: unit, w >= 0), as an editor
    // stores a handle it has moved; handle() of it gives back the poses to rounding.
    static TwisterHandleSpec fromHandle(const TwisterHandle& handle) {
        return {handle.grab.O, handle.grab.rotation(), handle.current.O, handle.current.rotation(),
                handle.radius};
    }
    TwisterHandle handle() const {
        return {Pose::fromPositionRotation(grabPosition, grabRotation),
                Pose::fromPositionRotation(position, rotation), radius};
    }
};

struct TwisterSpec {
    ShapeSpec mesh = ShapeSpec::sphere(1.0);
    std::vector<TwisterHandleSpec> handles;  // 0 to kMaxTwisterHandles

    bool operator==(const TwisterSpec&) const = default;
};

// The first problem of the section (field relative to it: "mesh.radius", "handles[1].radius",
// "handles[0].grab.rotation", "handles[0].pose.position[2]"), or none: the mesh passes
// validate(ShapeSpec), at most kMaxTwisterHandles handles, each grab and current placement
// passes validatePlacement (motion/spec.h), each radius from kMinShapeLength to kMaxShapeLength.
std::optional<FieldError> validate(const TwisterSpec& twister);

// The section's handles as the warp takes them (TwisterHandleSpec::handle, in order). Build the
// mesh with buildMesh(twister.mesh, presetFolder) (geometry/shape.h).
std::vector<TwisterHandle> twisterHandles(const TwisterSpec& twister);

}  // namespace motionlab
