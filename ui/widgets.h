// Small widget helpers the editor's panels share.
#pragma once

#include <imgui.h>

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

}  // namespace motionlab::ui
