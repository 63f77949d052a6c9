// Replacing a file atomically (atomic_file.h): resolve symbolic links, write and sync a temporary
// file in the target's folder with the target's owner and mode, rename it over the target, sync
// the folder.
// [SECTION] Symbolic links
// [SECTION] The temporary file
// [SECTION] Replacing
#include "preset/atomic_file.h"

#include <atomic>
#include <cerrno>
#include <system_error>

#include <fcntl.h>     // open
#include <sys/stat.h>  // stat, fstat, fchmod
#include <unistd.h>    // getpid, write, fsync, fchown, close

namespace motionlab {

namespace fs = std::filesystem;

namespace {

// How many temporary names a save tries when one is already taken.
constexpr int kTemporaryNameAttempts = 8;
// How many symbolic links a save follows in a row before it gives up (Linux's own limit for a
// path).
constexpr int kMaxSymbolicLinks = 40;
// Bytes of the target's file name kept in the temporary name, so that it stays within the
// usual 255-byte limit of a file name.
constexpr std::size_t kTemporaryNameStemBytes = 200;

std::string errnoMessage(int error) {
    return std::error_code(error, std::generic_category()).message();
}

// errno after a failed call, or EIO should the call not have set it (so it is never 0).
int lastError() {
    return errno != 0 ? errno : EIO;
}

// [SECTION] Symbolic links

// The file a save of file writes to: file itself, or the end of the chain of symbolic links that
// starts there (which need not exist). Nothing, with the reason in reason, for a chain longer
// than kMaxSymbolicLinks (a loop) or a link that cannot be read.
std::optional<fs::path> resolveSymbolicLinks(const fs::path& file, std::string& reason) {
    fs::path path = file;
    for (int links = 0;; ++links) {
        std::error_code ec;
        const fs::file_status status = fs::symlink_status(path, ec);
        // A missing file is the end of the chain (a dangling link names it); a status that
        // cannot be read (a folder on the way without search permission) is reported by the
        // steps that use the path.
        if (ec || !fs::is_symlink(status)) return path;
        if (links == kMaxSymbolicLinks) {
            reason = "more than " + std::to_string(kMaxSymbolicLinks) +
                     " symbolic links in a row (a loop?)";
            return std::nullopt;
        }
        const fs::path target = fs::read_symlink(path, ec);
        if (ec) {
            reason = "cannot read the symbolic link " + path.string() + ": " + ec.message();
            return std::nullopt;
        }
        // Not normalised: ".." in a link means the parent of the folder the link is in as the
        // system finds it, which lexical normalisation gets wrong when that folder is a link.
        path = target.is_absolute() ? target : path.parent_path() / target;
    }
}

// [SECTION] The temporary file

std::atomic<unsigned> temporaryCounter{0};

// ".<name>.tmp-<pid>-<n>" next to file: hidden, and unique per process and call.
fs::path temporaryPath(const fs::path& file) {
    const std::string stem = file.filename().string().substr(0, kTemporaryNameStemBytes);
    const std::string name = "." + stem + ".tmp-" + std::to_string(::getpid()) + "-" +
                             std::to_string(temporaryCounter.fetch_add(1));
    return file.parent_path() / name;
}

// All of text to fd, through short writes and interruptions. 0, or the errno of the failure.
int writeAll(int fd, std::string_view text) {
    while (!text.empty()) {
        errno = 0;
        const ssize_t written = ::write(fd, text.data(), text.size());
        if (written < 0 && errno == EINTR) continue;
        if (written <= 0) return lastError();
        text.remove_prefix(static_cast<std::size_t>(written));
    }
    return 0;
}

// The replaced file's owner, group and permissions for the new file. Giving a file to another
// user needs root (CAP_CHOWN); a user may still give it a group they belong to. Best effort: a
// save that cannot keep the owner still saves, as editors do. chown comes first because it
// clears the set-user-ID and set-group-ID bits that the mode may hold.
void keepOwnerAndMode(int fd, const struct stat& previous) {
    struct stat now {};
    if (::fstat(fd, &now) == 0 &&
        (now.st_uid != previous.st_uid || now.st_gid != previous.st_gid)) {
        if (::fchown(fd, previous.st_uid, previous.st_gid) != 0) {
            const int groupOnly = ::fchown(fd, static_cast<uid_t>(-1), previous.st_gid);
            static_cast<void>(groupOnly);
        }
    }
    ::fchmod(fd, previous.st_mode & 07777);
}

// Creates a new file at path (never an existing one: that fails with EEXIST) holding text, with
// the owner and mode of previous when given, flushed to the disk. Returns 0, or the errno of the
// failure; created tells whether the file had been created. On a failure after creation the
// file is removed again.
int writeNewFile(const fs::path& path, std::string_view text, const struct stat* previous,
                 bool& created) {
    errno = 0;
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    created = fd >= 0;
    if (!created) return lastError();
    int error = writeAll(fd, text);
    if (error == 0 && previous != nullptr) keepOwnerAndMode(fd, *previous);
    if (error == 0 && ::fsync(fd) != 0) error = lastError();
    if (::close(fd) != 0 && error == 0) error = lastError();
    if (error != 0) {
        std::error_code ignored;
        fs::remove(path, ignored);
    }
    return error;
}

// Writes text to a fresh temporary file next to target, trying the next name while a name is
// taken. Returns its path, or nothing with the reason in reason.
std::optional<fs::path> writeTemporaryFile(const fs::path& target, std::string_view text,
                                           const struct stat* previous, std::string& reason) {
    for (int attempt = 0; attempt < kTemporaryNameAttempts; ++attempt) {
        const fs::path temporary = temporaryPath(target);
        bool created = false;
        const int error = writeNewFile(temporary, text, previous, created);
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

// [SECTION] Replacing

// Asks the system to write the folder's entries to disk, so that a rename into it survives a
// crash of the machine too. Best effort: the file is already in place, and a folder that cannot
// be opened or synced (some file systems refuse) does not undo the save.
void syncFolder(const fs::path& folder) {
    const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) return;
    ::fsync(fd);
    ::close(fd);
}

// replaceFileAtomically for a target that is not a symbolic link: the reason, or nothing.
std::optional<std::string> replaceTarget(const fs::path& target, std::string_view text) {
    const fs::path folder = target.parent_path().empty() ? fs::path(".") : target.parent_path();
    std::error_code ec;
    const fs::file_status folderStatus = fs::status(folder, ec);
    if (folderStatus.type() == fs::file_type::not_found)
        return "the folder " + folder.string() + " does not exist";
    if (!ec && !fs::is_directory(folderStatus)) return folder.string() + " is not a folder";
    // rename(2) replaces anything but a folder, so a device, FIFO or socket at the target would
    // silently become a regular file: only a regular file (or nothing) is replaced. A folder
    // needs no check here, since rename refuses to put a file in its place. When the target's
    // status cannot be read, the later steps report the failure.
    struct stat previous {};
    const bool exists = ::stat(target.c_str(), &previous) == 0;
    if (exists && !S_ISREG(previous.st_mode) && !S_ISDIR(previous.st_mode))
        return std::string("the file exists and is not a regular file");
    const bool keep = exists && S_ISREG(previous.st_mode);
    std::string reason;
    const std::optional<fs::path> temporary =
        writeTemporaryFile(target, text, keep ? &previous : nullptr, reason);
    if (!temporary) return reason;
    fs::rename(*temporary, target, ec);
    if (!ec) {
        syncFolder(folder);
        return std::nullopt;
    }
    std::error_code ignored;
    fs::remove(*temporary, ignored);
    return "cannot replace the file: " + ec.message();
}

}  // namespace

std::optional<std::string> replaceFileAtomically(const fs::path& file, std::string_view text) {
    std::string reason;
    const std::optional<fs::path> target = resolveSymbolicLinks(file, reason);
    if (!target) return reason;
    std::optional<std::string> failure = replaceTarget(*target, text);
    if (failure && *target != file)
        *failure += " (saving to the link's target " + target->string() + ")";
    return failure;
}

}  // namespace motionlab
