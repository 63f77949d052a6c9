#include "bugs/gait.h"

#include <cmath>
#include <cstdint>

#include "bugs/sin_cos.h"

namespace motionlab {

namespace {

using bug_limits::kMaxLegs;

// The offset b - g of toe-down foot i from its rest point, in the hip's frame.
struct ZoneOffset {
    double u, v;  // b - g
    double distance2;
};

// Lifts foot i: its target is the point of the zone farthest from it through the centre g,
// g - zoneRadius (b - g)/|b - g|, and the swing starts where the foot is. A foot exactly at g
// has no far side and stays down (false).
bool lift(int i, const ZoneOffset& offset, Foot& foot, Swing& swing, const LegLayout& layout,
          const GaitParams& gait) {
    if (offset.distance2 == 0.0) return false;
    const double distance = std::sqrt(offset.distance2);
    const double gx = layout.restX[static_cast<std::size_t>(i)];
    const double gy = layout.restY[static_cast<std::size_t>(i)];
    swing.startX = gx + offset.u;
    swing.startY = gy + offset.v;
    const double scale = gait.zoneRadius / distance;
    swing.targetX = gx - scale * offset.u;
    swing.targetY = gy - scale * offset.v;
    const double sx = swing.targetX - swing.startX, sy = swing.targetY - swing.startY;
    swing.duration = swingDuration(gait, std::sqrt(sx * sx + sy * sy));
    swing.elapsed = 0.0;
    foot.state = FootState::ToeUp;
    return true;
}

bool isDown(const Foot& foot) {
    return foot.state == FootState::ToeDown;
}

}  // namespace

LegLayout legLayout(const GaitParams& gait) {
    LegLayout layout;
    layout.legs = gait.legs < 0 ? 0 : (gait.legs > kMaxLegs ? kMaxLegs : gait.legs);
    const double reach = gait.restRadius - gait.hipRadius;
    for (int i = 0; i < layout.legs; ++i) {
        const double angle = 2.0 * kPi * (i + 0.5) / layout.legs;
        const SinCos trig = sinCos(angle);
        const double c = trig.cos, s = trig.sin;
        const auto k = static_cast<std::size_t>(i);
        layout.hipX[k] = gait.hipRadius * c;
        layout.hipY[k] = gait.hipRadius * s;
        layout.restX[k] = reach * c;
        layout.restY[k] = reach * s;
    }
    return layout;
}

namespace {

// mapSwingPhase for a mapping known when compiling: the feet's loop is made once per mapping,
// without a switch per foot.
template <SwingMapping kMapping>
double mappedPhase(double s) {
    if constexpr (kMapping == SwingMapping::Smoothstep) return s * s * (3.0 - 2.0 * s);
    if constexpr (kMapping == SwingMapping::Sine) return 0.5 * (1.0 - sinCos(kPi * s).cos);
    return s;
}

}  // namespace

double mapSwingPhase(SwingMapping mapping, double s) {
    switch (mapping) {
        case SwingMapping::Smoothstep:
            return mappedPhase<SwingMapping::Smoothstep>(s);
        case SwingMapping::Sine:
            return mappedPhase<SwingMapping::Sine>(s);
        case SwingMapping::Linear:
            break;
    }
    return mappedPhase<SwingMapping::Linear>(s);
}

double longestSwing(const GaitParams& gait) {
    return std::sqrt(8.0 * gait.stepHeight / gait.gravity);
}

double swingDuration(const GaitParams& gait, double distance) {
    const double atSwingSpeed = distance / gait.swingSpeed;
    const double longest = longestSwing(gait);
    return atSwingSpeed < longest ? atSwingSpeed : longest;
}

double swingHeight(const GaitParams& gait, double duration, double sigma) {
    const double tau = sigma * duration;
    return 0.5 * gait.gravity * tau * (duration - tau);
}

namespace {

// The lifting rules' view of a bug's feet after advanceFeet: offsets[k] is set for the feet that
// were down at the start of the step (the only ones the rules read it for), bit k of landed for
// a foot that landed in this step.
struct FeetState {
    std::array<ZoneOffset, kMaxLegs> offsets;
    std::uint32_t landed = 0;
    bool anyOut = false;
};

// One pass: a toe-up foot advances (and may land), a toe-down one is measured against its zone
// at the body's new pose. A foot that lands this step is toe-down for the lifting rules but does
// not lift again before the next step: it stands on its zone's edge, where rounding alone could
// put it outside and lift it straight back.
template <SwingMapping kMapping>
void advanceFeet(const BugBody& body, double cosA, double sinA, std::span<Foot> feet,
                 std::span<Swing> swings, const LegLayout& layout, const GaitParams& gait,
                 double dt, FeetState& state) {
    const int n = layout.legs;
    const double x = body.x, y = body.y;
    const double zone2 = gait.zoneRadius * gait.zoneRadius;
    for (int i = 0; i < n; ++i) {
        const auto k = static_cast<std::size_t>(i);
        Foot& foot = feet[k];
        const double hipX = layout.hipX[k], hipY = layout.hipY[k];
        if (isDown(foot)) {
            const Vec2 b = worldToHip(x, y, cosA, sinA, hipX, hipY, foot.x, foot.y);
            ZoneOffset& o = state.offsets[k];
            o.u = b.x - layout.restX[k];
            o.v = b.y - layout.restY[k];
            o.distance2 = o.u * o.u + o.v * o.v;
            state.anyOut = state.anyOut || o.distance2 > zone2;
            continue;
        }
        Swing& swing = swings[k];
        swing.elapsed += dt;
        double u = swing.targetX, v = swing.targetY, z = 0.0;
        if (swing.elapsed >= swing.duration) {
            foot.state = FootState::ToeDown;
            state.landed |= std::uint32_t{1} << i;
        } else {
            const double sigma = mappedPhase<kMapping>(swing.elapsed / swing.duration);
            u = swing.startX + sigma * (swing.targetX - swing.startX);
            v = swing.startY + sigma * (swing.targetY - swing.startY);
            z = swingHeight(gait, swing.duration, sigma);
        }
        const Vec2 world = hipToWorld(x, y, cosA, sinA, hipX, hipY, u, v);
        foot.x = world.x;
        foot.y = world.y;
        foot.z = z;
    }
}

}  // namespace

void updateFeet(BugBody& body, double cosA, double sinA, std::span<Foot> feet,
                std::span<Swing> swings, const LegLayout& layout, const GaitParams& gait,
                double dt) {
    const int n = layout.legs;
    const double zone2 = gait.zoneRadius * gait.zoneRadius;
    FeetState state;
    switch (gait.mapping) {
        case SwingMapping::Linear:
            advanceFeet<SwingMapping::Linear>(body, cosA, sinA, feet, swings, layout, gait, dt,
                                              state);
            break;
        case SwingMapping::Smoothstep:
            advanceFeet<SwingMapping::Smoothstep>(body, cosA, sinA, feet, swings, layout, gait, dt,
                                                  state);
            break;
        case SwingMapping::Sine:
            advanceFeet<SwingMapping::Sine>(body, cosA, sinA, feet, swings, layout, gait, dt,
                                            state);
            break;
    }
    const std::array<ZoneOffset, kMaxLegs>& offsets = state.offsets;
    const std::uint32_t landed = state.landed;
    if (!state.anyOut) return;

    const auto hasLanded = [&](int i) { return ((landed >> i) & 1u) != 0; };
    const auto out = [&](int i) {
        const auto k = static_cast<std::size_t>(i);
        return isDown(feet[k]) && !hasLanded(i) && offsets[k].distance2 > zone2;
    };
    const auto liftFoot = [&](int i) {
        const auto k = static_cast<std::size_t>(i);
        return !hasLanded(i) && lift(i, offsets[k], feet[k], swings[k], layout, gait);
    };
    switch (gait.coordination) {
        case LegCoordination::Independent:
            for (int i = 0; i < n; ++i)
                if (out(i)) liftFoot(i);
            break;
        case LegCoordination::NoNeighborLift:
            // In leg order, against the states as they change: a foot lifted here blocks its
            // neighbours for the rest of the step.
            for (int i = 0; i < n; ++i) {
                const auto left = static_cast<std::size_t>((i + n - 1) % n);
                const auto right = static_cast<std::size_t>((i + 1) % n);
                if (out(i) && isDown(feet[left]) && isDown(feet[right])) liftFoot(i);
            }
            break;
        case LegCoordination::Tripod: {
            for (int i = 0; i < n; ++i)
                if (!isDown(feet[static_cast<std::size_t>(i)])) return;  // a group is still up
            // The group whose turn it is lifts, every foot of it that can; if none can, the other.
            for (int attempt = 0; attempt < 2; ++attempt) {
                const int group = body.nextTripodGroup;
                bool lifted = false;
                for (int i = group; i < n; i += 2)
                    lifted = liftFoot(i) || lifted;
                body.nextTripodGroup = static_cast<std::uint8_t>(1 - group);
                if (lifted) break;
            }
            break;
        }
    }
}

}  // namespace motionlab
