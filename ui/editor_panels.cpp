// The editor's panels: key poses, motion, view options (left), timeline and speed plots
// (bottom) and the viewport toolbar.
#include <imgui.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "editor.h"
#include "math/quaternion.h"
#include "motion/screw.h"
#include "motion/subdivision.h"
#include "widgets.h"

namespace motionlab::ui {

namespace {

constexpr double kDegrees = 180.0 / 3.141592653589793;
constexpr double kMinSpeed = 0.1, kMaxSpeed = 4.0;

constexpr std::array<const char*, 5> kSchemeLabels = {
    "Polyscrew (no smoothing)", "4-point (J0)", "Jarek (J1/2)", "B-spline (J1)", "J-spline (Js)"};

}  // namespace

void Editor::drawSidePanel(const Rect& area) {
    beginPanel("##side", area);
    const bool keysOpen = ImGui::CollapsingHeader("Key poses", ImGuiTreeNodeFlags_DefaultOpen);
    noteItem("panel.keyposes");
    if (keysOpen) drawKeyPosePanel();
    const bool motionOpen = ImGui::CollapsingHeader("Motion", ImGuiTreeNodeFlags_DefaultOpen);
    noteItem("panel.motion");
    if (motionOpen) drawMotionPanel();
    const bool viewOpen = ImGui::CollapsingHeader("View");
    noteItem("panel.view");
    if (viewOpen) drawViewPanel();
    ImGui::End();
}

void Editor::drawKeyPosePanel() {
    Document& doc = document_;
    const auto& keys = doc.motion().keyPoses;
    const int n = static_cast<int>(keys.size());
    const int selected = doc.selected();

    ImGui::BeginChild("##keylist", ImVec2(0, ImGui::GetTextLineHeightWithSpacing() * 7.5f), true);
    for (int i = 0; i < n; ++i) {
        const Vec3& p = keys[static_cast<std::size_t>(i)].position;
        char label[96];
        std::snprintf(label, sizeof label, "%2d   %8.3f %8.3f %8.3f##key%d", i, shownValue(p.x, 3),
                      shownValue(p.y, 3), shownValue(p.z, 3), i);
        if (ImGui::Selectable(label, i == selected)) doc.select(i);
        noteItem("key.list." + std::to_string(i));
        if (i == selected && ImGui::IsWindowAppearing()) ImGui::SetScrollHereY();
    }
    ImGui::EndChild();

    const bool has = selected >= 0;
    if (n == 0) {
        ImGui::PushTextWrapPos(0.0f);
        ImGui::TextDisabled("This preset has no motion. Add starts one with two key poses.");
        ImGui::PopTextWrapPos();
    }
    ImGui::BeginDisabled(!has && n > 0);
    if (ImGui::Button("Add")) doc.addAfter(selected);
    noteItem("key.add");
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("Add a key pose after the selected one, one unit ahead of it");
    ImGui::SameLine();
    ImGui::BeginDisabled(!has || (selected == n - 1 && !doc.motion().closed));
    if (ImGui::Button("Insert")) doc.insertBetween(selected);
    noteItem("key.insert");
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
        ImGui::SetTooltip(
            "Insert a key pose at the screw midpoint between the selected one and the next");
    ImGui::EndDisabled();
    ImGui::SameLine();
    if (ImGui::Button("Duplicate")) doc.duplicate(selected);
    noteItem("key.duplicate");
    ImGui::SameLine();
    ImGui::BeginDisabled(!has || n <= 2);
    if (ImGui::Button("Delete")) doc.remove(selected);
    noteItem("key.delete");
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::BeginDisabled(!has || selected == 0);
    if (ImGui::ArrowButton("##up", ImGuiDir_Up)) doc.move(selected, -1);
    noteItem("key.up");
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::BeginDisabled(!has || selected == n - 1);
    if (ImGui::ArrowButton("##down", ImGuiDir_Down)) doc.move(selected, +1);
    noteItem("key.down");
    ImGui::EndDisabled();
    ImGui::EndDisabled();

    bool closed = doc.motion().closed;
    if (ImGui::Checkbox("Closed loop", &closed)) {
        doc.apply(closed ? "Close the loop" : "Open the loop",
                  [&](Preset& p) { p.motion.closed = closed; });
    }
    noteItem("key.closed");
    if (!has) {
        ImGui::TextDisabled("Select a key pose to edit it.");
        return;
    }

    const KeyPose current = keys[static_cast<std::size_t>(selected)];
    ImGui::Text("Key pose %d", selected);
    ImGui::PushItemWidth(ImGui::GetContentRegionAvail().x / 3.0f - 4.0f);
    static constexpr std::array<const char*, 3> kPositionIds = {"##px", "##py", "##pz"};
    for (int c = 0; c < 3; ++c) {
        double v = current.position[c];
        if (c > 0) ImGui::SameLine(0, 4);
        if (dragDouble(kPositionIds[static_cast<std::size_t>(c)], v, 0.01f,
                       c == 0 ? "x %.3f" : (c == 1 ? "y %.3f" : "z %.3f"))) {
            doc.beginEdit();
            doc.mutablePreset().motion.keyPoses[static_cast<std::size_t>(selected)].position[c] = v;
        }
        trackEdit(doc, "Edit position");
        noteItem(std::string("key.") + "xyz"[c]);
    }
    // Rotation as Euler angles in degrees (about world X, then Y, then Z), stored as a quaternion.
    Vec3 euler = editingEuler_.value_or(eulerFromQuat(current.rotation) * kDegrees);
    bool anyActive = false;
    static constexpr std::array<const char*, 3> kEulerIds = {"##rx", "##ry", "##rz"};
    for (int c = 0; c < 3; ++c) {
        if (c > 0) ImGui::SameLine(0, 4);
        double v = euler[c];
        if (dragDouble(kEulerIds[static_cast<std::size_t>(c)], v, 0.5f,
                       c == 0 ? "rx %.1f" : (c == 1 ? "ry %.1f" : "rz %.1f"))) {
            euler[c] = v;
            editingEuler_ = euler;
            doc.beginEdit();
            doc.mutablePreset().motion.keyPoses[static_cast<std::size_t>(selected)].rotation =
                quatFromEuler(euler / kDegrees);
        }
        anyActive = anyActive || ImGui::IsItemActive();
        noteItem(std::string("key.r") + "xyz"[c]);
        if (ImGui::IsItemActivated()) editingEuler_ = euler;
        trackEdit(doc, "Edit rotation");
    }
    if (!anyActive) editingEuler_.reset();
    ImGui::PopItemWidth();
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextDisabled("Rotation in degrees about world X, then Y, then Z.");
    ImGui::PopTextWrapPos();
}

void Editor::drawMotionPanel() {
    Document& doc = document_;
    const MotionSpec& spec = doc.motion();
    const int current = static_cast<int>(spec.subdivision.scheme);
    const bool comboOpen =
        ImGui::BeginCombo("Scheme", kSchemeLabels[static_cast<std::size_t>(current)]);
    noteItem("motion.scheme");
    if (comboOpen) {
        for (int i = 0; i < static_cast<int>(kSchemeLabels.size()); ++i) {
            if (ImGui::Selectable(kSchemeLabels[static_cast<std::size_t>(i)], i == current) &&
                i != current) {
                doc.apply("Change scheme",
                          [&](Preset& p) { p.motion.subdivision.scheme = static_cast<Scheme>(i); });
            }
            noteItem("motion.scheme." + std::string(schemeName(static_cast<Scheme>(i))));
        }
        ImGui::EndCombo();
    }
    ImGui::BeginDisabled(spec.subdivision.scheme == Scheme::Polyscrew);
    int levels = spec.subdivision.levels;
    if (ImGui::SliderInt("Levels", &levels, 0, kMaxLevels)) {
        doc.beginEdit();
        doc.mutablePreset().motion.subdivision.levels = levels;
    }
    trackEdit(doc, "Change levels");
    noteItem("motion.levels");
    ImGui::EndDisabled();
    if (spec.subdivision.scheme == Scheme::JSpline) {
        double s = spec.subdivision.s;
        const double lo = kMinJSplineS, hi = kMaxJSplineS;
        if (sliderDouble("s", s, lo, hi, "%.3f")) {
            doc.beginEdit();
            doc.mutablePreset().motion.subdivision.s = std::clamp(s, lo, hi);
        }
        trackEdit(doc, "Change s");
    }
    int interpolation = spec.interpolation == Interpolation::Screw ? 0 : 1;
    bool changed = ImGui::RadioButton("Screw", &interpolation, 0);
    noteItem("motion.screw");
    ImGui::SameLine();
    changed = ImGui::RadioButton("Decoupled (lerp + slerp)", &interpolation, 1) || changed;
    noteItem("motion.decoupled");
    if (changed) {
        doc.apply("Change interpolation", [&](Preset& p) {
            p.motion.interpolation =
                interpolation == 0 ? Interpolation::Screw : Interpolation::Decoupled;
        });
    }

    ImGui::Text("%zu refined poses, path length %.3f", motion_.refinedPoses().size(),
                analysis_.pathLength);
    ImGui::Text("largest jumps: velocity %.3g, angular %.3g", analysis_.maxLinearVelocityJump,
                analysis_.maxAngularVelocityJump);

    const int k = doc.selected();
    const Polyscrew& path = raw_.path();
    if (k >= 0 && k < path.segmentCount()) {
        const Screw& s = path.screw(k);
        ImGui::Separator();
        ImGui::TextUnformatted("Screw of the selected segment");
        ImGui::Text("key pose %d -> %d", k, (k + 1) % std::max(path.keyPoseCount(), 1));
        ImGui::Text("angle %.3f deg, distance %.4f", s.angle * kDegrees, s.distance);
        if (s.angle > 0.0) {
            ImGui::Text("pitch %.4f per radian", shownValue(s.pitch(), 4));
        } else {
            ImGui::TextUnformatted("pure translation");
        }
        ImGui::Text("axis point     %8.3f %8.3f %8.3f", shownValue(s.axisPoint.x, 3),
                    shownValue(s.axisPoint.y, 3), shownValue(s.axisPoint.z, 3));
        ImGui::Text("axis direction %8.4f %8.4f %8.4f", shownValue(s.axisDirection.x, 4),
                    shownValue(s.axisDirection.y, 4), shownValue(s.axisDirection.z, 4));
    }
}

void Editor::drawViewPanel() {
    const auto check = [&](const char* label, bool& value, const char* id, bool sameLine) {
        if (sameLine) ImGui::SameLine();
        ImGui::Checkbox(label, &value);
        noteItem(id);
    };
    check("Grid", view_.grid, "view.grid", false);
    check("Frames", view_.frames, "view.frames", true);
    check("Labels", view_.labels, "view.labels", true);
    check("Object", view_.object, "view.object", false);
    check("Smoothed path", view_.smoothPath, "view.smoothPath", true);
    check("Raw path", view_.rawPath, "view.rawPath", true);
    ImGui::SliderInt("Ghosts", &view_.ghosts, 0, 64);
    noteItem("view.ghosts");
    const double minScale = 0.05, maxScale = 50.0;
    ImGui::SliderScalar("Object size", ImGuiDataType_Double, &view_.objectScale, &minScale,
                        &maxScale, "%.2f", ImGuiSliderFlags_Logarithmic);
    int axes = static_cast<int>(view_.screwAxes);
    ImGui::Combo("Screw axes", &axes, "None\0Selected segment\0All segments\0");
    noteItem("view.screwAxes");
    view_.screwAxes = static_cast<ScrewAxes>(axes);
    check("Helices (polyscrew)", view_.rawHelices, "view.rawHelices", false);
    check("Helices (smoothed)", view_.smoothHelices, "view.smoothHelices", true);
    // The traced points are the document's: each change is an undo step.
    ImGui::TextUnformatted("Traced points (object coordinates)");
    Document& doc = document_;
    int remove = -1;
    for (std::size_t i = 0; i < tracedPoints().size(); ++i) {
        ImGui::PushID(static_cast<int>(i));
        ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - 30.0f);
        Vec3 point = tracedPoints()[i];
        if (ImGui::DragScalarN("##point", ImGuiDataType_Double, &point.x, 3, 0.01f, nullptr,
                               nullptr, "%.2f")) {
            doc.beginEdit();
            editTracedPoints()[i] = point;
        }
        trackEdit(doc, "Edit traced point");
        noteItem("view.point." + std::to_string(i));
        ImGui::SameLine();
        if (ImGui::SmallButton("x")) remove = static_cast<int>(i);
        noteItem("view.point." + std::to_string(i) + ".remove");
        ImGui::PopID();
    }
    if (remove >= 0) {
        doc.apply("Remove traced point", [&](Preset&) {
            std::vector<Vec3>& points = editTracedPoints();
            points.erase(points.begin() + remove);
        });
    }
    ImGui::BeginDisabled(tracedPoints().size() >= view_limits::kMaxTracedPoints);
    if (ImGui::Button("Add point"))
        doc.apply("Add traced point",
                  [&](Preset&) { editTracedPoints().emplace_back(0.0, 0.0, 0.8); });
    noteItem("view.point.add");
    ImGui::EndDisabled();
    ImGui::SameLine();
    if (ImGui::Button("Corners")) {
        // The default (no traced_points in the file): the object's corners.
        doc.apply("Trace the corners", [](Preset& p) {
            if (p.view) p.view->tracedPoints.reset();
        });
    }
    noteItem("view.point.corners");
    ImGui::SameLine();
    if (ImGui::Button("None"))
        doc.apply("Trace no points", [&](Preset&) { editTracedPoints().clear(); });
    noteItem("view.point.none");
}

void Editor::drawViewportToolbar() {
    beginToolbar("##toolbar", viewport_);
    ToolbarRows row(viewport_.width);
    const float scale = ImGui::GetFontSize() / 13.0f;
    int mode = gizmoSettings_.mode == GizmoMode::Translate ? 0 : 1;
    row.item(checkWidth("Move (G)"));
    ImGui::RadioButton("Move (G)", &mode, 0);
    noteItem("tool.move");
    row.item(checkWidth("Rotate (R)"));
    ImGui::RadioButton("Rotate (R)", &mode, 1);
    noteItem("tool.rotate");
    if (!gizmo_.dragging())
        gizmoSettings_.mode = mode == 0 ? GizmoMode::Translate : GizmoMode::Rotate;
    bool local = gizmoSettings_.space == GizmoSpace::Local;
    row.item(checkWidth("Local (L)"));
    if (ImGui::Checkbox("Local (L)", &local) && !gizmo_.dragging())
        gizmoSettings_.space = local ? GizmoSpace::Local : GizmoSpace::World;
    noteItem("tool.local");
    row.item(checkWidth("Snap"));
    ImGui::Checkbox("Snap", &gizmoSettings_.snap);
    noteItem("tool.snap");
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("Snap moves to the grid step and turns to the angle step (or hold Ctrl)");
    row.item(60.0f * scale);
    ImGui::SetNextItemWidth(60.0f * scale);
    dragDouble("##grid", gizmoSettings_.gridStep, 0.01f, "%.2f");
    noteItem("tool.grid");
    gizmoSettings_.gridStep = std::clamp(gizmoSettings_.gridStep, 0.001, 100.0);
    row.item(56.0f * scale);
    ImGui::SetNextItemWidth(56.0f * scale);
    dragDouble("##angle", gizmoSettings_.angleStepDegrees, 0.5f, "%.0f deg");
    noteItem("tool.angle");
    gizmoSettings_.angleStepDegrees = std::clamp(gizmoSettings_.angleStepDegrees, 0.1, 180.0);
    const char* projection = camera_.orthographic ? "Ortho" : "Persp";
    row.separator(buttonWidth(projection));
    row.item(buttonWidth(projection));
    if (ImGui::SmallButton(projection)) camera_.orthographic = !camera_.orthographic;
    noteItem("tool.projection");
    row.item(buttonWidth("Front"));
    if (ImGui::SmallButton("Front")) camera_.setView(OrbitCamera::View::Front);
    noteItem("tool.front");
    row.item(buttonWidth("Side"));
    if (ImGui::SmallButton("Side")) camera_.setView(OrbitCamera::View::Side);
    noteItem("tool.side");
    row.item(buttonWidth("Top"));
    if (ImGui::SmallButton("Top")) camera_.setView(OrbitCamera::View::Top);
    noteItem("tool.top");
    row.item(buttonWidth("All (Home)"));
    if (ImGui::SmallButton("All (Home)")) frameAll();
    noteItem("tool.all");
    noteToolbar(endToolbar());
}

void Editor::drawBottomPanel(const Rect& area) {
    beginPanel("##bottom", area, ImGuiWindowFlags_NoScrollbar);
    if (ImGui::Button(playback_.playing ? "Pause" : "Play", ImVec2(60, 0)))
        playback_.playing = !playback_.playing;
    noteItem("play");
    ImGui::SameLine();
    ImGui::Checkbox("Loop", &playback_.loop);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(120);
    ImGui::SliderScalar("Speed", ImGuiDataType_Double, &playback_.speed, &kMinSpeed, &kMaxSpeed,
                        "%.2fx");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(100);
    dragDouble("Duration", playback_.duration, 0.05f, "%.2f s");
    playback_.duration = std::clamp(playback_.duration, 0.1, 3600.0);
    ImGui::SameLine();
    ImGui::Text("u %.4f   t %.2f s", playback_.u, playback_.u * playback_.duration);
    drawTimeline(34.0f);
    drawPlots();
    ImGui::End();
}

void Editor::drawTimeline(float height) {
    ImDrawList* list = ImGui::GetWindowDrawList();
    const ImVec2 p0 = ImGui::GetCursorScreenPos();
    const float width = std::max(ImGui::GetContentRegionAvail().x, 10.0f);
    ImGui::InvisibleButton("##timeline", ImVec2(width, height));
    noteItem("timeline");
    if (ImGui::IsItemActive()) {
        playback_.u = std::clamp((ImGui::GetIO().MousePos.x - p0.x) / width, 0.0f, 1.0f);
        playback_.playing = false;
    }
    const ImVec2 p1(p0.x + width, p0.y + height);
    list->AddRectFilled(p0, p1, IM_COL32(35, 36, 40, 255), 3.0f);
    for (int i = 0; i <= 20; ++i) {
        const float x = p0.x + width * static_cast<float>(i) / 20.0f;
        const bool major = i % 2 == 0;
        list->AddLine(ImVec2(x, p1.y - (major ? 10.0f : 5.0f)), ImVec2(x, p1.y),
                      IM_COL32(120, 120, 130, 255));
        if (major && i < 20) {
            char text[8];
            std::snprintf(text, sizeof text, "%.1f", i / 20.0);
            list->AddText(ImVec2(x + 2, p1.y - 24), IM_COL32(120, 120, 130, 255), text);
        }
    }
    // Key poses as diamonds at u = j/m.
    const int n = static_cast<int>(document_.motion().keyPoses.size());
    for (int j = 0; j < n; ++j) {
        const float x = p0.x + width * static_cast<float>(motion_.keyPoseParameter(j));
        const float y = p0.y + 9.0f;
        const ImU32 c =
            j == document_.selected() ? IM_COL32(255, 220, 90, 255) : IM_COL32(200, 200, 210, 255);
        list->AddQuadFilled(ImVec2(x, y - 5), ImVec2(x + 5, y), ImVec2(x, y + 5), ImVec2(x - 5, y),
                            c);
    }
    const float x = p0.x + width * static_cast<float>(playback_.u);
    list->AddLine(ImVec2(x, p0.y), ImVec2(x, p1.y), IM_COL32(255, 90, 70, 255), 2.0f);
    list->AddTriangleFilled(ImVec2(x - 5, p0.y), ImVec2(x + 5, p0.y), ImVec2(x, p0.y + 7),
                            IM_COL32(255, 90, 70, 255));
}

void Editor::drawPlots() {
    const float width = std::max(ImGui::GetContentRegionAvail().x, 10.0f);
    const float height = std::max(ImGui::GetContentRegionAvail().y - 4.0f, 20.0f);
    const std::size_t samples = static_cast<std::size_t>(std::clamp(width / 2.0f, 16.0f, 1024.0f));
    if (speedsDirty_ || linearSpeed_.size() != samples) {
        linearSpeed_.resize(samples);
        angularSpeed_.resize(samples);
        speedProfile(motion_.path(), linearSpeed_, angularSpeed_);
        speedsDirty_ = false;
    }
    const float half = (width - 8.0f) / 2.0f;
    const auto plot = [&](const char* id, const char* title, const std::vector<double>& values,
                          ImU32 color) {
        ImDrawList* list = ImGui::GetWindowDrawList();
        const ImVec2 p0 = ImGui::GetCursorScreenPos();
        ImGui::InvisibleButton(id, ImVec2(half, height));
        if (ImGui::IsItemActive()) {
            playback_.u = std::clamp((ImGui::GetIO().MousePos.x - p0.x) / half, 0.0f, 1.0f);
            playback_.playing = false;
        }
        const ImVec2 p1(p0.x + half, p0.y + height);
        list->AddRectFilled(p0, p1, IM_COL32(30, 31, 35, 255), 3.0f);
        double top = 0.0;
        for (double v : values)
            top = std::max(top, v);
        top = top > 0.0 ? top * 1.1 : 1.0;
        const int n = static_cast<int>(document_.motion().keyPoses.size());
        for (int j = 0; j < n; ++j) {
            const float x = p0.x + half * static_cast<float>(motion_.keyPoseParameter(j));
            list->AddLine(ImVec2(x, p0.y), ImVec2(x, p1.y), IM_COL32(80, 80, 90, 255));
        }
        std::array<ImVec2, 1024> points;
        const std::size_t count = std::min(values.size(), points.size());
        for (std::size_t i = 0; i < count; ++i) {
            const float x = p0.x + half * static_cast<float>(i) /
                                       static_cast<float>(std::max<std::size_t>(count - 1, 1));
            const float y = p1.y - 3.0f - (height - 18.0f) * static_cast<float>(values[i] / top);
            points[i] = ImVec2(x, y);
        }
        list->AddPolyline(points.data(), static_cast<int>(count), color, ImDrawFlags_None, 1.5f);
        const float xu = p0.x + half * static_cast<float>(playback_.u);
        list->AddLine(ImVec2(xu, p0.y), ImVec2(xu, p1.y), IM_COL32(255, 90, 70, 200), 1.0f);
        char text[96];
        std::snprintf(text, sizeof text, "%s (max %.3g)", title, top / 1.1);
        list->AddText(ImVec2(p0.x + 6, p0.y + 3), IM_COL32(200, 200, 205, 255), text);
    };
    plot("##linear", "speed |dO/du|", linearSpeed_, IM_COL32(255, 170, 60, 255));
    ImGui::SameLine(0, 8);
    plot("##angular", "angular speed (rad/u)", angularSpeed_, IM_COL32(120, 200, 255, 255));
}

}  // namespace motionlab::ui
