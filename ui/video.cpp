// A stub until the recording is written.
#include "video.h"

#include <cstdio>

namespace motionlab::ui {

std::filesystem::path sequenceFramePath(const std::filesystem::path& folder, long k) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%06ld.png", k);
    return folder / name;
}

std::optional<std::string> writePngFile(const std::filesystem::path& file, int, int,
                                        std::span<const std::uint8_t>) {
    return "cannot write " + file.string() + ": not implemented yet";
}

std::optional<std::filesystem::path> findFfmpeg() {
    return std::nullopt;
}

VideoResult encodeVideo(const std::filesystem::path&, long, double, const std::filesystem::path&,
                        const std::atomic<bool>*, const std::function<void(long)>&) {
    return VideoResult{.error = "video encoding is not implemented yet"};
}

}  // namespace motionlab::ui
