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
#include <string_view>

namespace motionlab::ui {

// Frame k's file in folder: folder / "frame_000000.png" (six digits, more when k needs them).
std::filesystem::path sequenceFramePath(const std::filesystem::path& folder, long k);

// Writes width x height RGBA8 pixels (top row first) as a PNG file, atomically (a temporary file
// renamed over file). Returns the error naming file, or nothing.
std::optional<std::string> writePngFile(const std::filesystem::path& file, int width, int height,
                                        std::span<const std::uint8_t> rgba);

// The executable file name in the first folder of PATH that has one (an empty entry is the
// working directory), or nothing.
std::optional<std::filesystem::path> findOnPath(std::string_view name);
// The ffmpeg program on PATH, or nothing.
std::optional<std::filesystem::path> findFfmpeg();

struct VideoResult {
    // Empty on success; else the reason, naming out: "ffmpeg is not installed: install
    // Debian's ffmpeg package (apt-get install ffmpeg)", a missing frame or folder, or ffmpeg's
    // exit status and the last lines of its stderr.
    std::string error;
    bool cancelled = false;
    bool ok() const { return error.empty() && !cancelled; }
};

// Encodes folder's frames 0 .. frames - 1 (sequenceFramePath) at fps into out (H.264 in MP4,
// yuv420p, even sizes), through a temporary file renamed over out, so a failed or cancelled
// encoding leaves any previous out as it was. progress(framesDone) is called as ffmpeg reports
// them; a frame that does not decode, or fewer frames encoded than asked, is an error; cancel,
// when set to true, stops ffmpeg (killed within 50 ms, its temporary file
// removed). fps from 1 to 1000, frames >= 1; every frame file must exist. Blocks until ffmpeg
// ends. The command: ffmpeg -hide_banner -nostdin -loglevel error -xerror -y -framerate FPS -i
// folder/frame_%06d.png -frames:v N -c:v libx264 -pix_fmt yuv420p -vf
// "pad=ceil(iw/2)*2:ceil(ih/2)*2" -progress pipe:1 -nostats TEMPORARY.mp4.
VideoResult encodeVideo(const std::filesystem::path& folder, long frames, double fps,
                        const std::filesystem::path& out, const std::atomic<bool>* cancel = nullptr,
                        const std::function<void(long framesDone)>& progress = {});

}  // namespace motionlab::ui
