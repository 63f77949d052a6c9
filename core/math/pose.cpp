#include "math/pose.h"

#include <cmath>

#include "math/quaternion.h"

namespace motionlab {

namespace {

bool finite(const Vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

}  // namespace

Pose Pose::fromPositionRotation(const Vec3& position, const Quat& rotation) {
    const double n = std::sqrt(rotation.w * rotation.w + rotation.x * rotation.x +
                               rotation.y * rotation.y + rotation.z * rotation.z);
    const Quat q(rotation.w / n, rotation.x / n, rotation.y / n, rotation.z / n);
    Pose p;
    p.O = position;
    frameFromQuat(q, p.I, p.J, p.K);
    return p;
}

Quat Pose::rotation() const {
    return quatFromFrame(I, J, K);
}

Vec3 Pose::inverseTransformVector(const Vec3& world) const {
    return Vec3(glm::dot(world, I), glm::dot(world, J), glm::dot(world, K));
}

Pose Pose::inverse() const {
    Pose p;
    p.I = Vec3(I.x, J.x, K.x);
    p.J = Vec3(I.y, J.y, K.y);
    p.K = Vec3(I.z, J.z, K.z);
    p.O = -inverseTransformVector(O);
    return p;
}

void Pose::Rx(double a) {
    const double c = std::cos(a), s = std::sin(a);
    const Vec3 j = J;
    J = c * j + s * K;
    K = -s * j + c * K;
}

void Pose::Ry(double a) {
    const double c = std::cos(a), s = std::sin(a);
    const Vec3 i = I;
    I = c * i - s * K;
    K = s * i + c * K;
}

void Pose::Rz(double a) {
    const double c = std::cos(a), s = std::sin(a);
    const Vec3 i = I;
    I = c * i + s * J;
    J = -s * i + c * J;
}

bool Pose::isValid(double tol) const {
    if (!finite(O) || !finite(I) || !finite(J) || !finite(K)) return false;
    const auto unit = [tol](const Vec3& v) { return std::abs(glm::length(v) - 1.0) <= tol; };
    if (!unit(I) || !unit(J) || !unit(K)) return false;
    if (std::abs(glm::dot(I, J)) > tol || std::abs(glm::dot(J, K)) > tol ||
        std::abs(glm::dot(K, I)) > tol)
        return false;
    return glm::length(glm::cross(I, J) - K) <= tol;
}

Pose operator*(const Pose& a, const Pose& b) {
    Pose p;
    p.O = a.transformPoint(b.O);
    p.I = a.transformVector(b.I);
    p.J = a.transformVector(b.J);
    p.K = a.transformVector(b.K);
    return p;
}

}  // namespace motionlab
