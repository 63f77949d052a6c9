// Image sequences and video (docs/export.md, "Image sequences and video"): the numbered PNG files
// a recording writes, and their encoding to a video by ffmpeg (Debian's `ffmpeg`), run as a
// child process that can be cancelled. No GL: the pixels come from the app's renderer.
#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <span>
#include <string>

namespace motionlab::ui {

// Frame k's file in folder: folder / "frame_000000.png" (six digits, more when k needs them).
std::filesystem::path sequenceFramePath(const std::filesystem::path& folder, long k);

// Writes width x height RGBA8 pixels (top row first) as a PNG file, atomically (a temporary file
// renamed over file). Returns the error naming file, or nothing.
std::optional<std::string> writePngFile(const std::filesystem::path& file, int width, int height,
                                        std::span<const std::uint8_t> rgba);

// The ffmpeg program on PATH, or nothing.
std::optional<std::filesystem::path> findFfmpeg();

struct VideoResult {
    std::string error;  // empty on success; "ffmpeg is not installed (apt-get install ffmpeg)"...
    bool cancelled = false;
    bool ok() const { return error.empty() && !cancelled; }
};

// Encodes folder's frames 0 .. frames - 1 (sequenceFramePath) at fps into out (H.264 in MP4,
// yuv420p, even sizes), through a temporary file renamed over out, so a failed or cancelled
// encoding leaves any previous out as it was. progress(framesDone) is called as ffmpeg reports
// them; cancel, when set to true, stops ffmpeg. Blocks until ffmpeg ends.
VideoResult encodeVideo(const std::filesystem::path& folder, long frames, double fps,
                        const std::filesystem::path& out, const std::atomic<bool>* cancel = nullptr,
                        const std::function<void(long framesDone)>& progress = {});

}  // namespace motionlab::ui
