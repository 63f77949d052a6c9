// Preset files: reading a whole file or stream with precise errors, and saving atomically
// (preset/atomic_file.h: through symbolic links, in the target's folder, renamed over it).
// [SECTION] Reading
// [SECTION] Saving
#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <new>
#include <system_error>

#include <sys/stat.h>  // fstat

#include "preset/atomic_file.h"
#include "preset/preset.h"

namespace motionlab {

namespace fs = std::filesystem;

namespace {

// Larger files are refused unread: no preset comes near this size, and reading a huge or
// endless file (a device, say) must not exhaust memory.
constexpr std::size_t kMaxPresetBytes = std::size_t{64} << 20;

struct FileCloser {
    void operator()(std::FILE* f) const { std::fclose(f); }
};
using UniqueFile = std::unique_ptr<std::FILE, FileCloser>;

std::string errnoMessage(int error) {
    return std::error_code(error, std::generic_category()).message();
}

PresetDiagnostic fileError(const fs::path& file, std::string message) {
    return PresetDiagnostic{file.string(), "", std::move(message)};
}

// [SECTION] Reading

// The rest of stream into text, at most kMaxPresetBytes. A regular file (also one redirected to
// standard input) that is larger is refused unread; another stream (a pipe, a device) is read
// to one byte past the limit to tell a stream of exactly the limit from a larger one, and
// refused there (an endless stream ends there too). Returns the reason it cannot be read,
// naming label.
std::optional<PresetDiagnostic> readStream(std::FILE* stream, const std::string& label,
                                           std::string& text) {
    const auto tooLarge = [&] {
        return PresetDiagnostic{label, "", "is larger than 64 MiB, too large for a preset"};
    };
    text.clear();
    struct stat status {};
    if (::fstat(::fileno(stream), &status) == 0 && S_ISREG(status.st_mode)) {
        const auto size = static_cast<std::uintmax_t>(std::max<off_t>(status.st_size, 0));
        const auto offset = static_cast<std::uintmax_t>(std::max(std::ftell(stream), 0L));
        const std::uintmax_t left = size - std::min(offset, size);
        if (left > kMaxPresetBytes) return tooLarge();
        text.reserve(static_cast<std::size_t>(left) + 1);  // the file may grow meanwhile
    } else {
        // Room for the longest stream allowed, so that a long one is not copied at every
        // doubling: the system provides the pages only as they are written.
        text.reserve(kMaxPresetBytes + 1);
    }
    char buffer[64 * 1024];
    for (;;) {
        const std::size_t wanted = std::min(sizeof buffer, kMaxPresetBytes + 1 - text.size());
        errno = 0;
        const std::size_t got = std::fread(buffer, 1, wanted, stream);
        text.append(buffer, got);
        if (text.size() > kMaxPresetBytes) return tooLarge();
        if (got < wanted) break;  // the end, or an error
    }
    if (std::ferror(stream))
        return PresetDiagnostic{label, "",
                                "cannot be read: " + errnoMessage(errno != 0 ? errno : EIO)};
    return std::nullopt;
}

// The whole content of a regular file into text, or the reason it cannot be read.
std::optional<PresetDiagnostic> readFile(const fs::path& file, std::string& text) {
    std::error_code ec;
    const fs::file_status status = fs::status(file, ec);
    if (status.type() == fs::file_type::not_found) return fileError(file, "file not found");
    if (ec) return fileError(file, "cannot be read: " + ec.message());
    if (fs::is_directory(status)) return fileError(file, "is a folder, not a preset file");
    if (!fs::is_regular_file(status)) return fileError(file, "is not a regular file");
    const UniqueFile in(std::fopen(file.c_str(), "rb"));
    if (!in) return fileError(file, "cannot be read: " + errnoMessage(errno));
    return readStream(in.get(), file.string(), text);
}

bool isBlank(std::string_view text) {
    return text.find_first_not_of(" \t\r\n") == std::string_view::npos;
}

// A diagnostic for the last line of defence, when memory may be exhausted: if it cannot be
// allocated, one with empty fields is returned rather than an exception thrown.
PresetDiagnostic fileErrorOrEmpty(const fs::path& file, const char* message) noexcept {
    try {
        return fileError(file, message);
    } catch (...) {
        return PresetDiagnostic{};
    }
}

PresetLoadResult failedLoad(const fs::path& file, const char* message) noexcept {
    PresetLoadResult result;
    result.error = fileErrorOrEmpty(file, message);
    return result;
}

PresetLoadResult failedLoad(const std::string& label, const char* message) noexcept {
    PresetLoadResult result;
    try {
        result.error = PresetDiagnostic{label, "", message};
    } catch (...) {
        result.error = PresetDiagnostic{};
    }
    return result;
}

PresetLoadResult failedLoad(PresetDiagnostic error) {
    PresetLoadResult result;
    result.error = std::move(error);
    return result;
}

// [SECTION] Saving

// savePreset writes only what loadPreset accepts: the text is parsed back first, so the
// rules of a valid preset live in one place, the loader.
std::optional<PresetDiagnostic> checkLoadsBack(const fs::path& file, const std::string& text) {
    PresetLoadResult loaded = parsePreset(text, file.string());
    if (loaded.ok()) return std::nullopt;
    PresetDiagnostic error = loaded.error.value_or(fileError(file, "invalid preset"));
    error.message = "not saved, because the preset would not load: " + error.message;
    return error;
}

}  // namespace

PresetLoadResult loadPreset(const fs::path& file) {
    try {
        std::string text;
        if (std::optional<PresetDiagnostic> error = readFile(file, text))
            return failedLoad(std::move(*error));
        return parsePreset(text, file.string());
    } catch (const std::bad_alloc&) {
        return failedLoad(file, "out of memory while reading the preset");
    } catch (...) {
        return failedLoad(file, "internal error while reading the preset");
    }
}

PresetLoadResult loadPreset(std::FILE* stream, const std::string& fileLabel) {
    try {
        std::string text;
        if (std::optional<PresetDiagnostic> error = readStream(stream, fileLabel, text))
            return failedLoad(std::move(*error));
        if (isBlank(text)) {
            return failedLoad(PresetDiagnostic{
                fileLabel, "", "the input is empty; expected a motionlab preset (a JSON object)"});
        }
        return parsePreset(text, fileLabel);
    } catch (const std::bad_alloc&) {
        return failedLoad(fileLabel, "out of memory while reading the preset");
    } catch (...) {
        return failedLoad(fileLabel, "internal error while reading the preset");
    }
}

std::optional<PresetDiagnostic> savePreset(const fs::path& file, const Preset& preset) {
    try {
        if (!file.has_filename())
            return fileError(file, "not saved: the path names a folder, not a file");
        const std::string text = serializePreset(preset);
        if (std::optional<PresetDiagnostic> error = checkLoadsBack(file, text)) return error;
        if (std::optional<std::string> reason = replaceFileAtomically(file, text))
            return fileError(file, "not saved: " + *reason);
        return std::nullopt;
    } catch (const std::bad_alloc&) {
        return fileErrorOrEmpty(file, "not saved: out of memory");
    } catch (...) {
        return fileErrorOrEmpty(file, "not saved: internal error");
    }
}

}  // namespace motionlab
