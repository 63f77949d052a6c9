// The CSV writers (docs/export.md, "CSV"): a header line, then one line per sample (motion) or
// per bug and key (bugs), every number in the shortest text that reads back as the same double
// (text::appendNumber), lines ended by '\n'.
#include <string>

#include "export/writers.h"
#include "text/format.h"

namespace motionlab {

using text::appendNumber;

void writeMotionCsv(const Motion& motion, const MotionSamples& samples,
                    const ExportProgress& progress, ExportResult& result) {
    std::string text = "u,time,px,py,pz,qx,qy,qz,qw\n";
    // About 9 numbers of up to 24 characters a line.
    text.reserve(text.size() + static_cast<std::size_t>(samples.count) * 160);
    HemisphereKeeper hemisphere;
    for (long long k = 0; k < samples.count; ++k) {
        if (progress && k % kProgressInterval == 0 &&
            !progress(static_cast<double>(k) / static_cast<double>(samples.count))) {
            result.cancelled = true;
            return;
        }
        const double t = samples.time(k);
        const double u = samples.timing.parameter(t);
        const Pose pose = motion.evaluate(u);
        const Quat q = hemisphere.next(pose);
        appendNumber(text, u);
        for (double x : {t, pose.O.x, pose.O.y, pose.O.z, q.x, q.y, q.z, q.w}) {
            text += ',';
            appendNumber(text, x);
        }
        text += '\n';
    }
    if (progress && !progress(1.0)) {
        result.cancelled = true;
        return;
    }
    result.frames = samples.count;
    result.bytes = std::move(text);
}

void writeBugsCsv(const BugWorldSpec& spec, const BugKeys& keys, const ExportProgress& progress,
                  ExportResult& result) {
    const auto legs = static_cast<std::size_t>(spec.gait.legs);
    std::string text = "step,time,id,x,y,heading,vx,vy,omega,out";
    for (std::size_t f = 0; f < legs; ++f) {
        const std::string foot = ",foot" + std::to_string(f);
        text += foot + "_x" + foot + "_y" + foot + "_z" + foot + "_down";
    }
    text += '\n';
    // About 12 characters a value (measured on random worlds: 11.9), so that the text is not
    // copied as it grows.
    text.reserve(text.size() +
                 static_cast<std::size_t>(keys.count) * spec.bugs.size() * (10 + 4 * legs) * 12);
    const bool done =
        simulateBugKeys(spec, keys, progress, result, [&](const BugWorld& world, long long key) {
            const std::string step = std::to_string(keys.step(key));
            const double time = keys.time(key);
            for (std::size_t i = 0; i < world.bugCount(); ++i) {
                const BugBody& b = world.bodies[i];
                text += step;
                text += ',';
                appendNumber(text, time);
                text += ',';
                text += std::to_string(i);
                for (double x : {b.x, b.y, b.heading, b.vx, b.vy, b.omega}) {
                    text += ',';
                    appendNumber(text, x);
                }
                text += world.outStep[i] >= 0 ? ",1" : ",0";
                for (std::size_t f = 0; f < legs; ++f) {
                    const Foot& foot = world.feet[i * legs + f];
                    for (double x : {foot.x, foot.y, foot.z}) {
                        text += ',';
                        appendNumber(text, x);
                    }
                    text += foot.state == FootState::ToeDown ? ",1" : ",0";
                }
                text += '\n';
            }
        });
    if (!done) return;
    if (progress && !progress(1.0)) {
        result.cancelled = true;
        return;
    }
    result.frames = keys.count;
    result.bytes = std::move(text);
}

}  // namespace motionlab
