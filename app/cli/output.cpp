// The commands' output helpers (output.h).
// [SECTION] Values
// [SECTION] Writing
#include "output.h"

#include <unistd.h>

#include <iostream>
#include <ostream>

#include "text/format.h"

namespace motionlab::cli {

using text::appendNumber;

// [SECTION] Values

void appendVec3(std::string& s, const Vec3& v) {
    s += '[';
    appendNumber(s, v.x);
    s += ',';
    appendNumber(s, v.y);
    s += ',';
    appendNumber(s, v.z);
    s += ']';
}

void appendQuat(std::string& s, const Quat& q) {
    s += '[';
    appendNumber(s, q.x);
    s += ',';
    appendNumber(s, q.y);
    s += ',';
    appendNumber(s, q.z);
    s += ',';
    appendNumber(s, q.w);
    s += ']';
}

void appendString(std::string& s, std::string_view text) {
    s += '"';
    s += text;
    s += '"';
}

// [SECTION] Writing

bool write(std::ostream& out, std::ostream& err, const std::string& text) {
    out << text;
    out.flush();
    if (!out) {
        err << "error: could not write the output\n";
        return false;
    }
    return true;
}

ChunkedOutput::ChunkedOutput(std::ostream& out) : out_(out) {
    text.reserve(2 * kChunk);
}

bool ChunkedOutput::finish(std::ostream& err) {
    out_ << text;
    out_.flush();
    text.clear();
    if (!out_) {
        err << "error: could not write the output\n";
        return false;
    }
    return true;
}

ProgressBar::ProgressBar(std::ostream& err, std::string_view label)
    : err_(err), label_(label), terminal_(&err == &std::cerr && isatty(STDERR_FILENO) == 1) {}

ProgressBar::~ProgressBar() {
    if (drawn_) err_ << '\n' << std::flush;
}

bool ProgressBar::operator()(double fraction) {
    if (!terminal_) return true;
    const auto now = std::chrono::steady_clock::now();
    if (now - start_ < std::chrono::seconds(1)) return true;
    const int percent = static_cast<int>(fraction * 100.0);
    if (drawn_ && percent == percent_) return true;
    constexpr int kWidth = 40;
    const int filled = percent * kWidth / 100;
    err_ << '\r' << label_ << " [" << std::string(static_cast<std::size_t>(filled), '#')
         << std::string(static_cast<std::size_t>(kWidth - filled), ' ') << "] " << percent << "%"
         << std::flush;
    drawn_ = true;
    percent_ = percent;
    return true;
}

}  // namespace motionlab::cli
