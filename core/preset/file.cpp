// Preset files: reading a whole file with precise errors, and saving atomically
// (write and sync a temporary file in the same folder, rename it over the target, then sync
// the folder).
// [SECTION] Reading
// [SECTION] Atomic save
#include <atomic>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <new>
#include <system_error>

#include <fcntl.h>   // open (a folder, to sync it)
#include <unistd.h>  // getpid, fsync, close

#include "preset/preset.h"

namespace motionlab {

namespace fs = std::filesystem;

namespace {

// Larger files are refused unread: no preset comes near this size, and reading a huge or
// endless file (a device, say) must not exhaust memory.
constexpr std::size_t kMaxPresetBytes = std::size_t{64} << 20;

// How many temporary names savePreset tries when one is already taken.
constexpr int kTemporaryNameAttempts = 8;
// Bytes of the target's file name kept in the temporary name, so that it stays within the
// usual 255-byte limit of a file name.
constexpr std::size_t kTemporaryNameStemBytes = 200;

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
    text.clear();
    char buffer[16 * 1024];
    std::size_t got = 0;
    do {
        got = std::fread(buffer, 1, sizeof buffer, in.get());
        if (text.size() + got > kMaxPresetBytes)
            return fileError(file, "is larger than 64 MiB, too large for a preset");
        text.append(buffer, got);
    } while (got == sizeof buffer);
    if (std::ferror(in.get())) return fileError(file, "cannot be read: " + errnoMessage(errno));
    return std::nullopt;
}

// fileError for the last line of defence, when memory may be exhausted: if the diagnostic
// cannot be allocated, one with empty fields is returned rather than an exception thrown.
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

// [SECTION] Atomic save

std::atomic<unsigned> temporaryCounter{0};

// ".<name>.tmp-<pid>-<n>" next to file: hidden, and unique per process and call.
fs::path temporaryPath(const fs::path& file) {
    const std::string stem = file.filename().string().substr(0, kTemporaryNameStemBytes);
    const std::string name = "." + stem + ".tmp-" + std::to_string(::getpid()) + "-" +
                             std::to_string(temporaryCounter.fetch_add(1));
    return file.parent_path() / name;
}

// errno after a failed call, or EIO should the call not have set it (so it is never 0).
int lastError() {
    return errno != 0 ? errno : EIO;
}

// Creates a new file at path (never an existing one: that fails with EEXIST) holding text,
// flushed to the disk. Returns 0, or the errno of the failure; created tells whether the file
// had been created. On a failure after creation the file is removed again.
int writeNewFile(const fs::path& path, std::string_view text, bool& created) {
    errno = 0;
    std::FILE* out = std::fopen(path.c_str(), "wbx");
    created = out != nullptr;
    if (!out) return lastError();
    int error = 0;
    if (std::fwrite(text.data(), 1, text.size(), out) != text.size()) error = lastError();
    if (error == 0 && std::fflush(out) != 0) error = lastError();
    if (error == 0 && ::fsync(::fileno(out)) != 0) error = lastError();
    if (std::fclose(out) != 0 && error == 0) error = lastError();
    if (error != 0) {
        std::error_code ignored;
        fs::remove(path, ignored);
    }
    return error;
}

// Writes text to a fresh temporary file next to file, trying the next name while a name is
// taken. Returns its path, or nothing with the reason in reason.
std::optional<fs::path> writeTemporaryFile(const fs::path& file, std::string_view text,
                                           std::string& reason) {
    for (int attempt = 0; attempt < kTemporaryNameAttempts; ++attempt) {
        const fs::path temporary = temporaryPath(file);
        bool created = false;
        const int error = writeNewFile(temporary, text, created);
        if (error == 0) return temporary;
        if (!created && error == EEXIST) continue;
        reason = (created ? "cannot write the temporary file: "
                          : "cannot create a temporary file in the folder: ") +
                 errnoMessage(error);
        return std::nullopt;
    }
    reason = "cannot find an unused temporary file name";
    return std::nullopt;
}

// A replaced file keeps its permissions. Best effort: the save does not fail over this.
void copyPermissions(const fs::path& from, const fs::path& to) {
    std::error_code ec;
    const fs::file_status status = fs::status(from, ec);
    if (!ec && fs::is_regular_file(status)) fs::permissions(to, status.permissions(), ec);
}

// savePreset writes only what loadPreset accepts: the text is parsed back first, so the
// rules of a valid preset live in one place, the loader.
std::optional<PresetDiagnostic> checkLoadsBack(const fs::path& file, const std::string& text) {
    PresetLoadResult loaded = parsePreset(text, file.string());
    if (loaded.ok()) return std::nullopt;
    PresetDiagnostic error = loaded.error.value_or(fileError(file, "invalid preset"));
    error.message = "not saved, because the preset would not load: " + error.message;
    return error;
}

// rename(2) replaces anything but a folder, so a device, FIFO or socket at the target would
// silently become a regular file: only a regular file (or nothing) is replaced. A folder needs
// no check here, since rename refuses to put a file in its place. When the target's status
// cannot be read, the later steps report the failure.
std::optional<PresetDiagnostic> checkReplaceable(const fs::path& file) {
    std::error_code ec;
    const fs::file_status status = fs::status(file, ec);
    if (ec || !fs::exists(status) || fs::is_regular_file(status) || fs::is_directory(status))
        return std::nullopt;
    return fileError(file, "not saved: the file exists and is not a regular file");
}

// Asks the system to write the folder's entries to disk, so that a rename into it survives a
// crash of the machine too. Best effort: the file is already in place, and a folder that cannot
// be opened or synced (some file systems refuse) does not undo the save.
void syncFolder(const fs::path& folder) {
    const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) return;
    ::fsync(fd);
    ::close(fd);
}

std::optional<PresetDiagnostic> replaceAtomically(const fs::path& file, std::string_view text) {
    const fs::path folder = file.parent_path().empty() ? fs::path(".") : file.parent_path();
    std::error_code ec;
    const fs::file_status folderStatus = fs::status(folder, ec);
    if (folderStatus.type() == fs::file_type::not_found)
        return fileError(file, "not saved: the folder " + folder.string() + " does not exist");
    if (!ec && !fs::is_directory(folderStatus))
        return fileError(file, "not saved: " + folder.string() + " is not a folder");
    if (std::optional<PresetDiagnostic> error = checkReplaceable(file)) return error;
    std::string reason;
    const std::optional<fs::path> temporary = writeTemporaryFile(file, text, reason);
    if (!temporary) return fileError(file, "not saved: " + reason);
    copyPermissions(file, *temporary);
    fs::rename(*temporary, file, ec);
    if (!ec) {
        syncFolder(folder);
        return std::nullopt;
    }
    std::error_code ignored;
    fs::remove(*temporary, ignored);
    return fileError(file, "not saved: cannot replace the file: " + ec.message());
}

}  // namespace

PresetLoadResult loadPreset(const fs::path& file) {
    try {
        std::string text;
        if (std::optional<PresetDiagnostic> error = readFile(file, text)) {
            PresetLoadResult result;
            result.error = std::move(error);
            return result;
        }
        return parsePreset(text, file.string());
    } catch (const std::bad_alloc&) {
        return failedLoad(file, "out of memory while reading the preset");
    } catch (...) {
        return failedLoad(file, "internal error while reading the preset");
    }
}

std::optional<PresetDiagnostic> savePreset(const fs::path& file, const Preset& preset) {
    try {
        if (!file.has_filename())
            return fileError(file, "not saved: the path names a folder, not a file");
        const std::string text = serializePreset(preset);
        if (std::optional<PresetDiagnostic> error = checkLoadsBack(file, text)) return error;
        return replaceAtomically(file, text);
    } catch (const std::bad_alloc&) {
        return fileErrorOrEmpty(file, "not saved: out of memory");
    } catch (...) {
        return fileErrorOrEmpty(file, "not saved: internal error");
    }
}

}  // namespace motionlab
