#include "document.h"

#include <algorithm>

#include "math/pose.h"
#include "math/quaternion.h"
#include "motion/screw.h"

namespace motionlab::ui {

namespace {

constexpr std::size_t kMaxUndoSteps = 1000;

bool validIndex(const Preset& p, int index) {
    return index >= 0 && index < static_cast<int>(p.motion.keyPoses.size());
}

}  // namespace

Preset newPreset() {
    Preset p;
    p.name = "untitled";
    const double s = std::sin(0.5 * 1.5707963267948966), c = std::cos(0.5 * 1.5707963267948966);
    p.motion.keyPoses = {KeyPose{Vec3(-3.0, 0.0, 0.0), Quat(1.0, 0.0, 0.0, 0.0)},
                         KeyPose{Vec3(3.0, 1.0, 0.0), Quat(c, 0.0, s, 0.0)}};
    return p;
}

bool samePreset(const Preset& a, const Preset& b) {
    // The serialised form holds every field of every section, each double bit-exact.
    return serializePreset(a) == serializePreset(b);
}

Document::Document() {
    state_.preset = newPreset();
}

void Document::select(int keyPose) {
    state_.selected = validIndex(state_.preset, keyPose) ? keyPose : -1;
}

std::string Document::title() const {
    std::string t = hasPath() ? path_.filename().string() : std::string("untitled");
    if (dirty()) t += " *";
    return t;
}

void Document::beginEdit() {
    if (!editStart_) editStart_ = Step{state_, revision_, ""};
}

bool Document::commitEdit(std::string label) {
    if (!editStart_) return false;
    Step start = std::move(*editStart_);
    editStart_.reset();
    if (samePreset(start.state.preset, state_.preset)) return false;
    // The rules of a valid preset live in core/ (the reader checks the same ones).
    if (std::optional<PresetDiagnostic> error =
            validate(state_.preset, hasPath() ? path_.string() : "untitled")) {
        state_ = std::move(start.state);
        rejection_ = std::move(error);
        return false;
    }
    start.label = std::move(label);
    undo_.push_back(std::move(start));
    if (undo_.size() > kMaxUndoSteps) undo_.erase(undo_.begin());
    redo_.clear();
    revision_ = nextRevision_++;
    return true;
}

void Document::cancelEdit() {
    if (!editStart_) return;
    state_ = std::move(editStart_->state);
    editStart_.reset();
}

std::string Document::undoLabel() const {
    return undo_.empty() ? "" : undo_.back().label;
}
std::string Document::redoLabel() const {
    return redo_.empty() ? "" : redo_.back().label;
}

bool Document::undo() {
    if (editStart_ || undo_.empty()) return false;
    Step step = std::move(undo_.back());
    undo_.pop_back();
    redo_.push_back(Step{state_, revision_, step.label});
    state_ = std::move(step.state);
    revision_ = step.revision;
    return true;
}

bool Document::redo() {
    if (editStart_ || redo_.empty()) return false;
    Step step = std::move(redo_.back());
    redo_.pop_back();
    undo_.push_back(Step{state_, revision_, step.label});
    state_ = std::move(step.state);
    revision_ = step.revision;
    return true;
}

namespace {

// The time of a key pose inserted after key pose index of a motion whose key poses have times:
// halfway to the next key; after the last, one mean key spacing later for an open motion and
// half of one (halfway to the loop's end) for a closed loop. Nothing without times.
std::optional<double> insertedTime(const MotionSpec& motion, int index) {
    const auto& keys = motion.keyPoses;
    const std::size_t i = static_cast<std::size_t>(index);
    if (keys.empty() || !keys.front().time || !keys[i].time) return std::nullopt;
    if (i + 1 < keys.size() && keys[i + 1].time) return 0.5 * (*keys[i].time + *keys[i + 1].time);
    const double n = static_cast<double>(keys.size());
    const double mean = keys.size() < 2 ? 1.0 : (*keys.back().time - *keys.front().time) / (n - 1);
    return *keys[i].time + (motion.closed ? 0.5 : 1.0) * mean;
}

}  // namespace

bool Document::addAfter(int index) {
    if (state_.preset.motion.keyPoses.empty()) {
        // A preset without a motion gets the two key poses of a new document (a motion has at
        // least two).
        return apply("Add a motion", [&](Preset& p) {
            p.motion.keyPoses = newPreset().motion.keyPoses;
            state_.selected = 0;
        });
    }
    if (!validIndex(state_.preset, index)) return false;
    return apply("Add key pose", [&](Preset& p) {
        KeyPose k = p.motion.keyPoses[static_cast<std::size_t>(index)];
        k.position += rotate(k.rotation, Vec3(0.0, 0.0, 1.0));
        k.time = insertedTime(p.motion, index);
        p.motion.keyPoses.insert(p.motion.keyPoses.begin() + index + 1, k);
        state_.selected = index + 1;
    });
}

bool Document::insertBetween(int index) {
    const int n = static_cast<int>(state_.preset.motion.keyPoses.size());
    if (!validIndex(state_.preset, index)) return false;
    if (index == n - 1 && !state_.preset.motion.closed) return false;
    return apply("Insert key pose", [&](Preset& p) {
        const auto& keys = p.motion.keyPoses;
        const Pose a = keys[static_cast<std::size_t>(index)].toPose();
        const Pose b = keys[static_cast<std::size_t>((index + 1) % n)].toPose();
        KeyPose mid = KeyPose::fromPose(screwBlend(a, 0.5, b));
        mid.time = insertedTime(p.motion, index);
        p.motion.keyPoses.insert(p.motion.keyPoses.begin() + index + 1, mid);
        state_.selected = index + 1;
    });
}

bool Document::duplicate(int index) {
    if (!validIndex(state_.preset, index)) return false;
    return apply("Duplicate key pose", [&](Preset& p) {
        KeyPose k = p.motion.keyPoses[static_cast<std::size_t>(index)];
        k.time = insertedTime(p.motion, index);
        p.motion.keyPoses.insert(p.motion.keyPoses.begin() + index + 1, k);
        state_.selected = index + 1;
    });
}

bool Document::remove(int index) {
    if (!validIndex(state_.preset, index) || state_.preset.motion.keyPoses.size() <= 2)
        return false;
    return apply("Delete key pose", [&](Preset& p) {
        p.motion.keyPoses.erase(p.motion.keyPoses.begin() + index);
        const int n = static_cast<int>(p.motion.keyPoses.size());
        state_.selected = std::min(index, n - 1);
    });
}

bool Document::move(int index, int offset) {
    const int target = index + offset;
    if (!validIndex(state_.preset, index) || !validIndex(state_.preset, target) || offset == 0)
        return false;
    return apply("Reorder key poses", [&](Preset& p) {
        auto& keys = p.motion.keyPoses;
        // The poses change places; the times stay in their slots, so they still increase.
        std::vector<std::optional<double>> times;
        for (const KeyPose& key : keys)
            times.push_back(key.time);
        const KeyPose k = keys[static_cast<std::size_t>(index)];
        keys.erase(keys.begin() + index);
        keys.insert(keys.begin() + target, k);
        for (std::size_t i = 0; i < keys.size(); ++i)
            keys[i].time = times[i];
        state_.selected = target;
    });
}

std::optional<PresetDiagnostic> Document::load(const std::filesystem::path& file,
                                               std::vector<PresetDiagnostic>* warnings) {
    PresetLoadResult result = loadPreset(file);
    if (warnings) *warnings = result.warnings;
    if (!result.ok()) return result.error;
    reset(std::move(*result.preset), file);
    return std::nullopt;
}

std::optional<PresetDiagnostic> Document::saveAs(const std::filesystem::path& file) {
    return saveAs(file, state_.preset.view);
}

std::optional<PresetDiagnostic> Document::saveAs(const std::filesystem::path& file,
                                                 const std::optional<ViewSpec>& view) {
    if (file.empty()) {
        return PresetDiagnostic{"", "", "no file name: use Save As to choose where to save"};
    }
    Preset written = state_.preset;
    written.view = view;
    if (std::optional<PresetDiagnostic> error = savePreset(file, written)) return error;
    path_ = file;
    savedRevision_ = revision_;
    return std::nullopt;
}

void Document::reset(Preset preset, std::filesystem::path path) {
    state_ = DocumentState{std::move(preset), 0};
    if (state_.preset.motion.keyPoses.empty()) state_.selected = -1;
    editStart_.reset();
    undo_.clear();
    redo_.clear();
    path_ = std::move(path);
    revision_ = nextRevision_++;
    savedRevision_ = revision_;
}

void Document::markRecovered() {
    savedRevision_ = -1;
}

}  // namespace motionlab::ui
