// [SECTION] Weights
// [SECTION] TwisterWarp
// [SECTION] Validation
#include "geometry/twister.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "math/parallel.h"
#include "math/se3.h"
#include "motion/spec.h"
#include "text/format.h"

namespace motionlab {

namespace {

// Below this many points apply(span) runs on the caller: OpenMP's wake-up costs more.
constexpr std::size_t kMinParallelPoints = 4096;

// [SECTION] Weights

// The weights of handles at p into w (n of them, n <= kMaxTwisterHandles); true when any is not
// zero. w_h = phi(d_h / r_h) s_h / sum_j s_j with s_h = m / d_h^2 and m = min_j d_j^2: the
// product rule prod_{k != h} d_k^2 / sum_j prod_{k != j} d_k^2 divided through by
// prod_k d_k^2 / m, so every s_h is in [0, 1], the one nearest is 1, nothing overflows or
// underflows to 0 / 0. At a grab point (m == 0) s_h is 1 for the handles grabbed there and 0
// for the others.
bool computeWeights(const Vec3& p, const TwisterHandle* handles, int n, double* w) {
    std::array<double, kMaxTwisterHandles> d2{};
    bool any = false;
    double m = 0.0;
    for (int h = 0; h < n; ++h) {
        const Vec3 e = p - handles[h].grab.O;
        d2[h] = glm::dot(e, e);
        const double x2 = d2[h] / (handles[h].radius * handles[h].radius);
        // phi(x) = (1 - x^2)^3 for x < 1, 0 beyond.
        if (x2 < 1.0) {
            const double s = 1.0 - x2;
            w[h] = s * s * s;
            any = true;
        } else {
            w[h] = 0.0;
        }
        m = h == 0 ? d2[h] : std::min(m, d2[h]);
    }
    if (!any || n == 1) return any;
    double sum = 0.0;
    for (int h = 0; h < n; ++h) {
        d2[h] = m == 0.0 ? (d2[h] == 0.0 ? 1.0 : 0.0) : m / d2[h];
        sum += d2[h];
    }
    any = false;
    for (int h = 0; h < n; ++h) {
        w[h] *= d2[h] / sum;
        any = any || w[h] != 0.0;
    }
    return any;
}

// exp(omega, v) applied to p: R p + tau with R = I + a [omega]x + b [omega]x^2 (the Rodrigues
// form, cos(phi) I + b omega omega^T rewritten) and tau from expTranslation; exact through
// angle 0.
Vec3 expApply(const Vec3& omega, const Vec3& v, const Vec3& p) {
    const double angle = std::sqrt(glm::dot(omega, omega));
    const detail::ExpCoefficients k = detail::expCoefficients(angle, 1.0);
    const Vec3 wp = glm::cross(omega, p);
    return p + k.a * wp + k.b * glm::cross(omega, wp) + detail::expTranslation(k, omega, v, 1.0);
}

std::optional<FieldError> checkHandle(const TwisterHandle& handle, std::size_t index) {
    const std::string path = text::elementPath("handles", index);
    if (!handle.grab.isValid()) return FieldError{path + ".grab", "not a valid rigid pose"};
    if (!handle.current.isValid()) return FieldError{path + ".pose", "not a valid rigid pose"};
    if (!(handle.radius > 0.0 && std::isfinite(handle.radius)))
        return FieldError{path + ".radius", "expected a finite number above 0, found " +
                                                text::formatNumber(handle.radius)};
    return std::nullopt;
}

}  // namespace

double twisterFalloff(double x) {
    if (!(x < 1.0)) return 0.0;
    const double s = 1.0 - x * x;
    return s * s * s;
}

// [SECTION] TwisterWarp

std::optional<FieldError> validate(std::span<const TwisterHandle> handles) {
    if (handles.size() > static_cast<std::size_t>(kMaxTwisterHandles))
        return FieldError{"handles", "expected at most " + std::to_string(kMaxTwisterHandles) +
                                         " handles, found " + std::to_string(handles.size())};
    for (std::size_t i = 0; i < handles.size(); ++i)
        if (auto e = checkHandle(handles[i], i)) return e;
    return std::nullopt;
}

std::optional<FieldError> TwisterWarp::assign(std::span<const TwisterHandle> handles) {
    if (std::optional<FieldError> error = validate(handles)) {
        handles_.clear();
        twists_.clear();
        return error;
    }
    handles_.assign(handles.begin(), handles.end());
    twists_.resize(handles_.size());
    for (std::size_t h = 0; h < handles_.size(); ++h) {
        // xi_h = log(H_h G_h^-1): the motion that takes the grab pose to the current one, in
        // world coordinates (the spatial twist, as Screw's omega and v).
        const Pose d = handles_[h].current * handles_[h].grab.inverse();
        const Quat q = d.rotation();  // w >= 0
        const detail::TwistLog log = detail::twistLog(Vec3(q.x, q.y, q.z), q.w, d.O);
        twists_[h] = Twist{log.omega, log.v};
    }
    return std::nullopt;
}

void TwisterWarp::weights(const Vec3& p, std::span<double> out) const {
    std::fill(out.begin(), out.end(), 0.0);
    std::array<double, kMaxTwisterHandles> w{};
    computeWeights(p, handles_.data(), handleCount(), w.data());
    std::copy_n(w.begin(), std::min(out.size(), handles_.size()), out.begin());
}

Vec3 TwisterWarp::apply(const Vec3& p) const {
    std::array<double, kMaxTwisterHandles> w;
    const int n = handleCount();
    if (!computeWeights(p, handles_.data(), n, w.data())) return p;
    Vec3 omega(0.0), v(0.0);
    for (int h = 0; h < n; ++h) {
        omega += w[h] * twists_[h].omega;
        v += w[h] * twists_[h].v;
    }
    return expApply(omega, v, p);
}

void TwisterWarp::apply(std::span<const Vec3> in, std::span<Vec3> out) const {
    const std::size_t count = std::min(in.size(), out.size());
    const int threads = count < kMinParallelPoints ? 1 : threadCount();
    parallelFor(count, threads, [&](std::size_t i) { out[i] = apply(in[i]); });
}

int TwisterWarp::threadCount() const {
    return threads_ > 0 ? threads_ : defaultThreadCount();
}

// [SECTION] Validation

std::optional<FieldError> validate(const TwisterSpec& twister) {
    if (std::optional<FieldError> e = validate(twister.mesh))
        return FieldError{text::joinPath("mesh", e->field), e->message};
    if (twister.handles.size() > static_cast<std::size_t>(kMaxTwisterHandles))
        return FieldError{"handles", "expected at most " + std::to_string(kMaxTwisterHandles) +
                                         " handles, found " +
                                         std::to_string(twister.handles.size())};
    for (std::size_t i = 0; i < twister.handles.size(); ++i) {
        const TwisterHandleSpec& handle = twister.handles[i];
        const std::string path = text::elementPath("handles", i);
        if (auto e = validatePlacement(handle.grabPosition, handle.grabRotation, path + ".grab"))
            return e;
        if (auto e = validatePlacement(handle.position, handle.rotation, path + ".pose")) return e;
        if (!(handle.radius >= kMinShapeLength && handle.radius <= kMaxShapeLength))
            return FieldError{path + ".radius", "expected a number from " +
                                                    text::formatNumber(kMinShapeLength) + " to " +
                                                    text::formatNumber(kMaxShapeLength) +
                                                    ", found " + text::formatNumber(handle.radius)};
    }
    return std::nullopt;
}

std::vector<TwisterHandle> twisterHandles(const TwisterSpec& twister) {
    std::vector<TwisterHandle> handles;
    handles.reserve(twister.handles.size());
    for (const TwisterHandleSpec& spec : twister.handles)
        handles.push_back(spec.handle());
    return handles;
}

}  // namespace motionlab
