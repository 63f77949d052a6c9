// Small widget helpers the editor's panels share.
#pragma once

#include <imgui.h>

#include "camera.h"
#include "document.h"

namespace motionlab::ui {

// One undo step per widget edit: open it when the widget activates, commit when it lets go
// (commitEdit makes no step when nothing changed).
inline void trackEdit(Document& document, const char* label) {
    if (ImGui::IsItemActivated()) document.beginEdit();
    if (ImGui::IsItemDeactivated()) document.commitEdit(label);
}

// A drag field for a double; min and max bound the drag (a typed value may go beyond them,
// for the document's rules to refuse with the range).
inline bool dragDouble(const char* label, double& value, float speed, const char* format,
                       const double* min = nullptr, const double* max = nullptr) {
    return ImGui::DragScalar(label, ImGuiDataType_Double, &value, speed, min, max, format);
}

// Begins a panel window that fills area and stays put (the side and bottom panels); end it with
// ImGui::End(). extraFlags add to the panel's own.
inline void beginPanel(const char* id, const Rect& area, ImGuiWindowFlags extraFlags = 0) {
    ImGui::SetNextWindowPos(ImVec2(area.x, area.y));
    ImGui::SetNextWindowSize(ImVec2(area.width, area.height));
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                   ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoTitleBar |
                                   ImGuiWindowFlags_NoBringToFrontOnFocus | extraFlags;
    ImGui::Begin(id, nullptr, flags);
}

// Begins the toolbar that floats in the viewport's top left corner; end it with ImGui::End().
inline void beginToolbar(const char* id, const Rect& viewport) {
    ImGui::SetNextWindowPos(ImVec2(viewport.x + 8.0f, viewport.y + 8.0f));
    ImGui::SetNextWindowBgAlpha(0.75f);
    const ImGuiWindowFlags flags =
        ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
        ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing |
        ImGuiWindowFlags_NoNav | ImGuiWindowFlags_NoMove;
    ImGui::Begin(id, nullptr, flags);
}

}  // namespace motionlab::ui
