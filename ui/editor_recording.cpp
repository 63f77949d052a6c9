// Recording (docs/export.md, "Image sequences and video"): the playback put at frame k of a
// recording. A stub until it is written.
#include "editor.h"

namespace motionlab::ui {

void Editor::seekRecordingFrame(long, double) {}

long Editor::recordingFrameCount(double) const {
    return 1;
}

}  // namespace motionlab::ui
