// The OpenGL 3.3 core renderer of the viewport. The only file besides ImGui's backend that
// calls OpenGL. Create it with a current context; destroy it before the context goes.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "renderer.h"

namespace motionlab::ui {

class GlRenderer final : public Renderer {
  public:
    // Compiles the shaders and creates the buffers. On failure, error() says why and render()
    // draws nothing.
    GlRenderer();
    ~GlRenderer() override;
    GlRenderer(const GlRenderer&) = delete;
    GlRenderer& operator=(const GlRenderer&) = delete;

    const std::string& error() const { return error_; }
    void render(const SceneGeometry& scene, const RenderView& view) override;

    // Reads the framebuffer's back buffer (width x height RGBA8, top row first).
    static std::vector<std::uint8_t> readPixels(int width, int height);

  private:
    std::string error_;
    unsigned lineProgram_ = 0, meshProgram_ = 0;
    unsigned lineVao_ = 0, lineVbo_ = 0, meshVao_ = 0, meshVbo_ = 0;
    int lineViewProjection_ = -1, meshViewProjection_ = -1, meshEye_ = -1;
};

}  // namespace motionlab::ui
