#include "motion/decoupled.h"

namespace motionlab {

DecoupledSegment makeDecoupledSegment(const Pose& a, const Pose& b) {
    return DecoupledSegment{a.O, b.O, makeSlerpArc(a.rotation(), b.rotation())};
}

Pose DecoupledSegment::evaluate(double t) const {
    Pose p;
    frameFromQuat(arc.at(t), p.I, p.J, p.K);
    p.O = p0 + t * (p1 - p0);
    return p;
}

}  // namespace motionlab
