// The "bugs" section of a preset: a BugWorldSpec (docs/presets.md, "The bugs section").
// [SECTION] Reading
// [SECTION] Writing
#include "preset/bugs_section.h"

#include <string>
#include <utility>

#include "text/format.h"

namespace motionlab::preset_sections {

using preset_json::Json;
using preset_json::JsonObject;
using preset_json::JsonValue;
using text::quoteForMessage;

namespace {

// [SECTION] Reading

double numberIn(const JsonValue& value, ValueRange range) {
    return value.numberInRange(range.lo, range.hi);
}

// [x, y], each coordinate within bug_limits::kCoordinate.
Vec2 parsePoint(const JsonValue& value) {
    value.finiteNumbers<2>("[x, y]");  // the shape and the types, with their messages
    const std::vector<JsonValue> c = value.elements();
    return Vec2(numberIn(c[0], bug_limits::kCoordinate), numberIn(c[1], bug_limits::kCoordinate));
}

// "a", "b", "c": the names of a table, quoted, for messages.
template <class Enum, std::size_t N, class NameOf>
std::string nameList(const Enum (&values)[N], NameOf nameOf) {
    std::string list;
    for (const Enum v : values) {
        if (!list.empty()) list += ", ";
        list += '"';
        list += nameOf(v);
        list += '"';
    }
    return list;
}

template <class Enum, std::size_t N, class FromName, class NameOf>
Enum parseName(const JsonValue& value, const Enum (&values)[N], FromName fromName, NameOf nameOf) {
    const std::string name = value.string();
    if (const std::optional<Enum> v = fromName(name)) return *v;
    value.fail("expected one of " + nameList(values, nameOf) + ", found " + quoteForMessage(name));
}

Ring parseRing(const JsonValue& value) {
    JsonObject object = value.object();
    Ring ring;
    ring.center = parsePoint(object.required("centre", "an array of 2 numbers [x, y]"));
    ring.radius = numberIn(object.required("radius", "a number"), bug_limits::kRingRadius);
    object.warnUnknownFields();
    return ring;
}

Tree parseTree(const JsonValue& value) {
    JsonObject object = value.object();
    Tree tree;
    tree.position = parsePoint(object.required("position", "an array of 2 numbers [x, y]"));
    tree.radius = numberIn(object.required("radius", "a number"), bug_limits::kTreeRadius);
    object.warnUnknownFields();
    return tree;
}

void parseWorld(const JsonValue& value, BugWorldSpec& spec) {
    JsonObject object = value.object();
    if (const auto ring = object.optional("ring")) spec.ring = parseRing(*ring);
    if (const auto trees = object.optional("trees")) {
        const std::vector<JsonValue> elements = trees->elements();
        if (elements.size() > bug_limits::kMaxTrees)
            trees->fail("expected at most " + std::to_string(bug_limits::kMaxTrees) +
                        " trees, found " + std::to_string(elements.size()));
        for (const JsonValue& element : elements)
            spec.trees.push_back(parseTree(element));
    }
    object.warnUnknownFields();
}

void parsePhysics(const JsonValue& value, BugPhysics& physics) {
    JsonObject object = value.object();
    for (const auto& field : kPhysicsFields)
        if (const auto v = object.optional(field.name))
            physics.*field.member = numberIn(*v, field.range);
    object.warnUnknownFields();
}

void parseGait(const JsonValue& value, GaitParams& gait) {
    JsonObject object = value.object();
    if (const auto legs = object.optional("legs"))
        gait.legs =
            static_cast<int>(legs->integerInRange(bug_limits::kMinLegs, bug_limits::kMaxLegs));
    for (const auto& field : kGaitFields)
        if (const auto v = object.optional(field.name))
            gait.*field.member = numberIn(*v, field.range);
    if (const auto mapping = object.optional("mapping"))
        gait.mapping = parseName(*mapping, kSwingMappings, swingMappingFromName, swingMappingName);
    if (const auto coordination = object.optional("coordination"))
        gait.coordination = parseName(*coordination, kLegCoordinations, legCoordinationFromName,
                                      legCoordinationName);
    object.warnUnknownFields();
}

// A target, waypoints, a path or a steering mode on a bug that is not controlled: kept
// (switching the behaviour to "controlled" later uses them), with a warning that says so.
void warnUnused(const JsonValue& value, Behavior behavior) {
    if (behavior == Behavior::Controlled) return;
    value.warn("used only by controlled bugs; \"" + std::string(behaviorName(behavior)) +
               "\" ignores it (the value is kept)");
}

// [x, y, heading]: coordinates within bug_limits::kCoordinate, the heading within kHeading.
PathKeyPose parsePathKeyPose(const JsonValue& value) {
    value.finiteNumbers<3>("[x, y, heading]");
    const std::vector<JsonValue> c = value.elements();
    return PathKeyPose{
        Vec2(numberIn(c[0], bug_limits::kCoordinate), numberIn(c[1], bug_limits::kCoordinate)),
        numberIn(c[2], bug_limits::kHeading)};
}

BugPath parsePath(const JsonValue& value) {
    JsonObject object = value.object();
    BugPath path;
    const JsonValue keyPoses =
        object.required("keyposes", "an array of at least 2 key poses [x, y, heading]");
    const std::vector<JsonValue> elements = keyPoses.elements();
    if (elements.size() < 2)
        keyPoses.fail("expected at least 2 key poses [x, y, heading], found " +
                      std::to_string(elements.size()));
    if (elements.size() > bug_limits::kMaxPathKeyPoses)
        keyPoses.fail("expected at most " + std::to_string(bug_limits::kMaxPathKeyPoses) +
                      " key poses, found " + std::to_string(elements.size()));
    path.keyPoses.reserve(elements.size());
    for (const JsonValue& element : elements)
        path.keyPoses.push_back(parsePathKeyPose(element));
    if (const auto closed = object.optional("closed")) path.closed = closed->boolean();
    if (const auto speed = object.optional("speed"))
        path.speed = numberIn(*speed, bug_limits::kPathSpeed);
    object.warnUnknownFields();
    return path;
}

// One target a step, [x, y] or null; validate() then checks that the bug exists, is controlled
// and follows no path.
BugRecording parseRecording(const JsonValue& value) {
    JsonObject object = value.object();
    BugRecording recording;
    recording.bug = static_cast<std::size_t>(
        object.required("bug", "the id of a controlled bug, an integer")
            .integerInRange(0, static_cast<std::int64_t>(bug_limits::kMaxBugs) - 1));
    const JsonValue targets =
        object.required("targets", "an array of targets, one a step, each [x, y] or null");
    const std::vector<JsonValue> elements = targets.elements();
    if (elements.size() > bug_limits::kMaxRecordingSteps)
        targets.fail("expected at most " + std::to_string(bug_limits::kMaxRecordingSteps) +
                     " steps, found " + std::to_string(elements.size()));
    recording.targets.reserve(elements.size());
    for (const JsonValue& element : elements)
        recording.targets.push_back(
            element.json().is_null() ? std::nullopt : std::optional<Vec2>(parsePoint(element)));
    object.warnUnknownFields();
    return recording;
}

BugSpec parseBug(const JsonValue& value) {
    JsonObject object = value.object();
    BugSpec bug;
    bug.behavior = parseName(object.required("behavior", "a behaviour name"), kBehaviors,
                             behaviorFromName, behaviorName);
    bug.mass = bug.behavior == Behavior::Sumo ? kDefaultSumoMass : kDefaultMass;
    if (const auto mass = object.optional("mass")) bug.mass = numberIn(*mass, bug_limits::kMass);
    bug.position = parsePoint(object.required("position", "an array of 2 numbers [x, y]"));
    if (const auto heading = object.optional("heading"))
        bug.heading = numberIn(*heading, bug_limits::kHeading);
    if (const auto steering = object.optional("steering")) {
        bug.steering = parseName(*steering, kSteeringModes, steeringModeFromName, steeringModeName);
        warnUnused(*steering, bug.behavior);
    }
    const auto target = object.optional("target");
    const auto waypoints = object.optional("waypoints");
    const auto path = object.optional("path");
    if (target && waypoints) value.fail("has both a target and waypoints; expected one of them");
    if (path && target) value.fail("has both a path and a target; expected one of them");
    if (path && waypoints) value.fail("has both a path and waypoints; expected one of them");
    if (target) {
        bug.target = parsePoint(*target);
        warnUnused(*target, bug.behavior);
    }
    if (waypoints) {
        const std::vector<JsonValue> elements = waypoints->elements();
        if (elements.empty()) waypoints->fail("expected at least 1 waypoint [x, y], found none");
        for (const JsonValue& element : elements)
            bug.waypoints.push_back(parsePoint(element));
        warnUnused(*waypoints, bug.behavior);
    }
    if (path) {
        bug.path = parsePath(*path);
        warnUnused(*path, bug.behavior);
    }
    object.warnUnknownFields();
    return bug;
}

}  // namespace

void parseBugs(const JsonValue& value, Preset& preset) {
    JsonObject object = value.object();
    BugWorldSpec spec;
    if (const auto world = object.optional("world")) parseWorld(*world, spec);
    if (const auto physics = object.optional("physics")) parsePhysics(*physics, spec.physics);
    if (const auto gait = object.optional("gait")) parseGait(*gait, spec.gait);
    if (const auto bugs = object.optional("bugs")) {
        const std::vector<JsonValue> elements = bugs->elements();
        if (elements.size() > bug_limits::kMaxBugs)
            bugs->fail("expected at most " + std::to_string(bug_limits::kMaxBugs) +
                       " bugs, found " + std::to_string(elements.size()));
        spec.bugs.reserve(elements.size());
        for (const JsonValue& element : elements)
            spec.bugs.push_back(parseBug(element));
    }
    if (const auto seed = object.optional("seed"))
        spec.seed = static_cast<std::uint64_t>(seed->integerInRange(0, bug_limits::kMaxSeed));
    if (const auto dt = object.optional("dt")) spec.dt = numberIn(*dt, bug_limits::kDt);
    if (const auto recording = object.optional("recording"))
        spec.recording = parseRecording(*recording);
    object.warnUnknownFields();
    // Every field is in its range; what is left are the rules that join fields.
    if (const std::optional<FieldError> error = validate(spec))
        value.failAt(error->field, error->message);
    preset.bugs = std::move(spec);
}

// [SECTION] Writing

namespace {

Json point(Vec2 p) {
    return Json::array({p.x, p.y});
}

}  // namespace

Json writeBugs(const Preset& preset) {
    const BugWorldSpec& spec = preset.bugs.value();
    Json world = Json::object();
    if (spec.ring) {
        Json ring = Json::object();
        ring["centre"] = point(spec.ring->center);
        ring["radius"] = spec.ring->radius;
        world["ring"] = std::move(ring);
    }
    Json trees = Json::array();
    for (const Tree& tree : spec.trees) {
        Json t = Json::object();
        t["position"] = point(tree.position);
        t["radius"] = tree.radius;
        trees.push_back(std::move(t));
    }
    world["trees"] = std::move(trees);

    Json physics = Json::object();
    for (const auto& field : kPhysicsFields)
        physics[std::string(field.name)] = spec.physics.*field.member;
    Json gait = Json::object();
    gait["legs"] = spec.gait.legs;
    for (const auto& field : kGaitFields)
        gait[std::string(field.name)] = spec.gait.*field.member;
    gait["mapping"] = std::string(swingMappingName(spec.gait.mapping));
    gait["coordination"] = std::string(legCoordinationName(spec.gait.coordination));

    Json bugs = Json::array();
    for (const BugSpec& bug : spec.bugs) {
        Json b = Json::object();
        b["behavior"] = std::string(behaviorName(bug.behavior));
        b["mass"] = bug.mass;
        b["position"] = point(bug.position);
        b["heading"] = bug.heading;
        // Written only when it is not the default, so that files that do not use it are saved
        // as they were before it existed.
        if (bug.steering != SteeringMode::Guided)
            b["steering"] = std::string(steeringModeName(bug.steering));
        if (bug.target) b["target"] = point(*bug.target);
        if (!bug.waypoints.empty()) {
            Json waypoints = Json::array();
            for (const Vec2& w : bug.waypoints)
                waypoints.push_back(point(w));
            b["waypoints"] = std::move(waypoints);
        }
        if (bug.path) {
            Json keyPoses = Json::array();
            for (const PathKeyPose& k : bug.path->keyPoses)
                keyPoses.push_back(Json::array({k.position.x, k.position.y, k.heading}));
            Json path = Json::object();
            path["keyposes"] = std::move(keyPoses);
            path["closed"] = bug.path->closed;
            path["speed"] = bug.path->speed;
            b["path"] = std::move(path);
        }
        bugs.push_back(std::move(b));
    }

    Json json = Json::object();
    json["world"] = std::move(world);
    json["physics"] = std::move(physics);
    json["gait"] = std::move(gait);
    json["bugs"] = std::move(bugs);
    json["seed"] = spec.seed;
    json["dt"] = spec.dt;
    if (spec.recording) {
        Json targets = Json::array();
        for (const std::optional<Vec2>& t : spec.recording->targets)
            targets.push_back(t ? point(*t) : Json(nullptr));
        Json recording = Json::object();
        recording["bug"] = spec.recording->bug;
        recording["targets"] = std::move(targets);
        json["recording"] = std::move(recording);
    }
    return json;
}

}  // namespace motionlab::preset_sections
