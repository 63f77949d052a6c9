// What the commands print with: the JSON and CSV writers of vectors, quaternions and names, the
// hemisphere of consecutive rotations, the writing of the output to the stream, and the progress
// bar of long commands. Numbers go through text::appendNumber (text/format.h), the one
// shortest-round-trip writer.
// [SECTION] Values
// [SECTION] Writing
#pragma once

#include <chrono>
#include <cstddef>
#include <ostream>
#include <string>
#include <string_view>

#include "math/pose.h"
#include "math/types.h"

namespace motionlab::cli {

// [SECTION] Values

// Appends [x,y,z].
void appendVec3(std::string& s, const Vec3& v);
// Appends [x,y,z,w], glTF order.
void appendQuat(std::string& s, const Quat& q);
// Appends "text" as a JSON string. Only for names from fixed tables: nothing is escaped.
void appendString(std::string& s, std::string_view text);

// [SECTION] Writing

// Writes the whole output at once; false (with a message on err) when it could not be written.
bool write(std::ostream& out, std::ostream& err, const std::string& text);

// Output built in a string and written in chunks, so that a million samples need a megabyte
// of buffer, not a gigabyte. Commands print nothing before their input has been checked.
class ChunkedOutput {
  public:
    explicit ChunkedOutput(std::ostream& out);

    // Writes the buffer once it holds a chunk. False once the stream has failed. Inline: the
    // commands call it once a sample.
    bool pass() {
        if (text.size() >= kChunk) {
            out_ << text;
            text.clear();
        }
        return static_cast<bool>(out_);
    }
    // Writes the rest; false (with a message on err) when any write failed.
    bool finish(std::ostream& err);

    std::string text;  // the output not yet written: append to it, then call pass()

  private:
    static constexpr std::size_t kChunk = std::size_t{1} << 20;
    std::ostream& out_;
};

// A progress bar on standard error, drawn once the work has run a second and only when
// standard error is a terminal (logs and pipes stay clean): "\r" updates, a newline at the end.
// Its call operator is a progress callback (fraction 0 to 1) that never cancels.
class ProgressBar {
  public:
    // label: the word before the bar ("sweep", "export"), of static storage.
    ProgressBar(std::ostream& err, std::string_view label);
    ~ProgressBar();
    ProgressBar(const ProgressBar&) = delete;
    ProgressBar& operator=(const ProgressBar&) = delete;
    bool operator()(double fraction);

  private:
    std::ostream& err_;
    std::string_view label_;
    bool terminal_;
    bool drawn_ = false;
    int percent_ = -1;
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace motionlab::cli
