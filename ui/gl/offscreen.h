// An offscreen OpenGL framebuffer for the editor's captures (File > Export > Image sequence and
// Video): a framebuffer object with an RGBA8 colour and a 24-bit depth renderbuffer, of any size
// up to the driver's limit, independent of the window. Create and use it with a current context;
// destroy it before the context goes.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace motionlab::ui {

class OffscreenTarget {
  public:
    OffscreenTarget() = default;
    ~OffscreenTarget();
    OffscreenTarget(const OffscreenTarget&) = delete;
    OffscreenTarget& operator=(const OffscreenTarget&) = delete;

    // Makes the framebuffer width x height (kept while the size stays) and binds it for drawing
    // and reading. Returns false, error() saying why, when it cannot be made (a size beyond
    // GL_MAX_RENDERBUFFER_SIZE, an incomplete framebuffer); the window's framebuffer stays bound.
    bool bind(int width, int height);
    // Binds the window's framebuffer again.
    static void unbind();
    // The bound framebuffer's pixels: width x height RGBA8, top row first, alpha 255 (the
    // viewport's translucent surfaces leave alpha below 1 in the framebuffer; images are opaque).
    std::vector<std::uint8_t> readPixels() const;

    int width() const { return width_; }
    int height() const { return height_; }
    const std::string& error() const { return error_; }

  private:
    void release();

    unsigned framebuffer_ = 0, color_ = 0, depth_ = 0;
    int width_ = 0, height_ = 0;
    std::string error_;
};

}  // namespace motionlab::ui
