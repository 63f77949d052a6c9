// Twister: the warp (stub until Twister lands).
#include "geometry/twister.h"

#include <algorithm>

namespace motionlab {

double twisterFalloff(double x) {
    if (!(x < 1.0)) return 0.0;
    const double s = 1.0 - x * x;
    return s * s * s;
}

void TwisterWarp::assign(std::span<const TwisterHandle> handles) {
    handles_.assign(handles.begin(), handles.end());
    twists_.assign(handles_.size(), Twist{});
}

void TwisterWarp::weights(const Vec3&, std::span<double> out) const {
    std::fill(out.begin(), out.end(), 0.0);
}

Vec3 TwisterWarp::apply(const Vec3& p) const {
    return p;
}

void TwisterWarp::apply(std::span<const Vec3> in, std::span<Vec3> out) const {
    for (std::size_t i = 0; i < in.size() && i < out.size(); ++i)
        out[i] = apply(in[i]);
}

int TwisterWarp::threadCount() const {
    return threads_ > 0 ? threads_ : 1;
}

std::optional<FieldError> validate(const TwisterSpec& twister) {
    if (static_cast<int>(twister.handles.size()) > kMaxTwisterHandles)
        return FieldError{"handles", "at most 8 handles"};
    return std::nullopt;
}

}  // namespace motionlab
