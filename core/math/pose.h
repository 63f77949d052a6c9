// Rigid poses: an origin and a right-handed orthonormal frame (the lecture's pose class).
#pragma once

#include "math/types.h"

namespace motionlab {

// A rigid transform. The local point (x, y, z) maps to the world point O + x I + y J + z K.
// I, J, K are the columns of the rotation matrix and form a right-handed orthonormal frame
// (isValid() checks it). Plain value type: copy freely.
struct Pose {
    Vec3 O{0.0, 0.0, 0.0};
    Vec3 I{1.0, 0.0, 0.0};
    Vec3 J{0.0, 1.0, 0.0};
    Vec3 K{0.0, 0.0, 1.0};

    static Pose identity() { return Pose{}; }
    // From a position and a rotation; q is normalised first (it must not be zero).
    static Pose fromPositionRotation(const Vec3& position, const Quat& rotation);
    // The rotation as a unit quaternion with w >= 0 (see quatFromFrame).
    Quat rotation() const;

    Vec3 transformPoint(const Vec3& local) const {
        return O + local.x * I + local.y * J + local.z * K;
    }
    Vec3 transformVector(const Vec3& local) const {
        return local.x * I + local.y * J + local.z * K;
    }
    // World to local coordinates (the inverse transform).
    Vec3 inverseTransformPoint(const Vec3& world) const {
        return inverseTransformVector(world - O);
    }
    Vec3 inverseTransformVector(const Vec3& world) const;
    Pose inverse() const;

    // Rotate the frame about its own local axis I, J or K by angle a (radians); O stays.
    void Rx(double a);
    void Ry(double a);
    void Rz(double a);

    // Finite, unit axes, mutually orthogonal and right-handed, all within tol.
    bool isValid(double tol = 1e-9) const;

    // Bit-for-bit equality of origin and frame (NaN is unequal to itself).
    bool operator==(const Pose&) const = default;
};

// Composition: (a * b).transformPoint(p) == a.transformPoint(b.transformPoint(p)).
Pose operator*(const Pose& a, const Pose& b);

// Rotations of consecutive poses kept on one hemisphere: Pose::rotation() (w >= 0), negated when
// it is on the other side of the previous one, so that glTF's LINEAR (short-arc slerp) and
// clients that blend quaternions linearly take the short way (motionlab-cli eval and refine,
// core/export).
class HemisphereKeeper {
  public:
    // The next rotation, on the previous one's hemisphere.
    Quat next(const Quat& rotation) {
        Quat q = rotation;
        if (started_ && glm::dot(q, previous_) < 0.0) q = -q;
        previous_ = q;
        started_ = true;
        return q;
    }
    Quat next(const Pose& pose) { return next(pose.rotation()); }

  private:
    Quat previous_{1, 0, 0, 0};
    bool started_ = false;
};

}  // namespace motionlab
