#include "gl_renderer.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>

#include <algorithm>
#include <cstddef>
#include <glm/gtc/type_ptr.hpp>

namespace motionlab::ui {

namespace {

const char* kLineVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec4 color;
uniform mat4 viewProjection;
out vec4 vColor;
void main() {
    vColor = color;
    gl_Position = viewProjection * vec4(position, 1.0);
}
)";

const char* kLineFragment = R"(#version 330 core
in vec4 vColor;
out vec4 fragColor;
void main() { fragColor = vColor; }
)";

const char* kMeshVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec4 color;
uniform mat4 viewProjection;
out vec3 vNormal;
out vec3 vPosition;
out vec4 vColor;
void main() {
    vNormal = normal;
    vPosition = position;
    vColor = color;
    gl_Position = viewProjection * vec4(position, 1.0);
}
)";

// Two-sided Lambert with a headlight and a sky light, so that every face reads.
const char* kMeshFragment = R"(#version 330 core
in vec3 vNormal;
in vec3 vPosition;
in vec4 vColor;
uniform vec3 eye;
out vec4 fragColor;
void main() {
    vec3 n = normalize(vNormal);
    vec3 toEye = normalize(eye - vPosition);
    float head = abs(dot(n, toEye));
    float sky = 0.5 + 0.5 * abs(n.y);
    float light = 0.25 + 0.55 * head + 0.2 * sky;
    fragColor = vec4(vColor.rgb * light, vColor.a);
}
)";

unsigned compile(GLenum type, const char* source, std::string& error) {
    const GLuint shader = glCreateShader(type);
    glShaderSource(shader, 1, &source, nullptr);
    glCompileShader(shader);
    GLint ok = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[1024] = {};
        glGetShaderInfoLog(shader, sizeof log, nullptr, log);
        error = std::string("shader compile failed: ") + log;
        glDeleteShader(shader);
        return 0;
    }
    return shader;
}

unsigned link(const char* vertex, const char* fragment, std::string& error) {
    const GLuint vs = compile(GL_VERTEX_SHADER, vertex, error);
    const GLuint fs = vs ? compile(GL_FRAGMENT_SHADER, fragment, error) : 0;
    if (!vs || !fs) {
        if (vs) glDeleteShader(vs);
        return 0;
    }
    const GLuint program = glCreateProgram();
    glAttachShader(program, vs);
    glAttachShader(program, fs);
    glLinkProgram(program);
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = 0;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) {
        char log[1024] = {};
        glGetProgramInfoLog(program, sizeof log, nullptr, log);
        error = std::string("shader link failed: ") + log;
        glDeleteProgram(program);
        return 0;
    }
    return program;
}

}  // namespace

GlRenderer::GlRenderer() {
    lineProgram_ = link(kLineVertex, kLineFragment, error_);
    meshProgram_ = lineProgram_ ? link(kMeshVertex, kMeshFragment, error_) : 0;
    if (!meshProgram_) return;
    lineViewProjection_ = glGetUniformLocation(lineProgram_, "viewProjection");
    meshViewProjection_ = glGetUniformLocation(meshProgram_, "viewProjection");
    meshEye_ = glGetUniformLocation(meshProgram_, "eye");

    glGenVertexArrays(1, &lineVao_);
    glGenBuffers(1, &lineVbo_);
    glBindVertexArray(lineVao_);
    glBindBuffer(GL_ARRAY_BUFFER, lineVbo_);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(LineVertex),
                          reinterpret_cast<void*>(offsetof(LineVertex, position)));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(LineVertex),
                          reinterpret_cast<void*>(offsetof(LineVertex, color)));

    glGenVertexArrays(1, &meshVao_);
    glGenBuffers(1, &meshVbo_);
    glBindVertexArray(meshVao_);
    glBindBuffer(GL_ARRAY_BUFFER, meshVbo_);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(MeshVertex),
                          reinterpret_cast<void*>(offsetof(MeshVertex, position)));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(MeshVertex),
                          reinterpret_cast<void*>(offsetof(MeshVertex, normal)));
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(MeshVertex),
                          reinterpret_cast<void*>(offsetof(MeshVertex, color)));
    glBindVertexArray(0);
}

GlRenderer::~GlRenderer() {
    if (lineVbo_) glDeleteBuffers(1, &lineVbo_);
    if (meshVbo_) glDeleteBuffers(1, &meshVbo_);
    if (lineVao_) glDeleteVertexArrays(1, &lineVao_);
    if (meshVao_) glDeleteVertexArrays(1, &meshVao_);
    if (lineProgram_) glDeleteProgram(lineProgram_);
    if (meshProgram_) glDeleteProgram(meshProgram_);
}

void GlRenderer::render(const SceneGeometry& scene, const RenderView& view) {
    if (!meshProgram_ || view.viewport.width <= 0 || view.viewport.height <= 0) return;
    // The viewport in framebuffer pixels, y up.
    const float sx = view.framebufferScale.x, sy = view.framebufferScale.y;
    const GLint x = static_cast<GLint>(view.viewport.x * sx);
    const GLint w = static_cast<GLint>(view.viewport.width * sx);
    const GLint h = static_cast<GLint>(view.viewport.height * sy);
    const GLint y =
        static_cast<GLint>((view.displaySize.y - view.viewport.y - view.viewport.height) * sy);
    glViewport(x, y, w, h);
    glEnable(GL_SCISSOR_TEST);
    glScissor(x, y, w, h);
    glClearColor(0.16f, 0.165f, 0.18f, 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glDisable(GL_CULL_FACE);

    if (!scene.triangles.empty() || !scene.transparent.empty()) {
        glUseProgram(meshProgram_);
        glUniformMatrix4fv(meshViewProjection_, 1, GL_FALSE, glm::value_ptr(view.viewProjection));
        glUniform3f(meshEye_, view.eye.x, view.eye.y, view.eye.z);
        glBindVertexArray(meshVao_);
        glBindBuffer(GL_ARRAY_BUFFER, meshVbo_);
        const std::size_t opaque = scene.triangles.size(), glass = scene.transparent.size();
        glBufferData(GL_ARRAY_BUFFER,
                     static_cast<GLsizeiptr>((opaque + glass) * sizeof(MeshVertex)), nullptr,
                     GL_STREAM_DRAW);
        glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(opaque * sizeof(MeshVertex)),
                        scene.triangles.data());
        glBufferSubData(GL_ARRAY_BUFFER, static_cast<GLintptr>(opaque * sizeof(MeshVertex)),
                        static_cast<GLsizeiptr>(glass * sizeof(MeshVertex)),
                        scene.transparent.data());
        glDisable(GL_BLEND);
        glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(opaque));
        if (glass > 0) {
            glEnable(GL_BLEND);
            glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
            glDepthMask(GL_FALSE);
            glDrawArrays(GL_TRIANGLES, static_cast<GLint>(opaque), static_cast<GLsizei>(glass));
            glDepthMask(GL_TRUE);
        }
    }
    if (!scene.lines.empty()) {
        glUseProgram(lineProgram_);
        glUniformMatrix4fv(lineViewProjection_, 1, GL_FALSE, glm::value_ptr(view.viewProjection));
        glBindVertexArray(lineVao_);
        glBindBuffer(GL_ARRAY_BUFFER, lineVbo_);
        glBufferData(GL_ARRAY_BUFFER,
                     static_cast<GLsizeiptr>(scene.lines.size() * sizeof(LineVertex)),
                     scene.lines.data(), GL_STREAM_DRAW);
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(scene.lines.size()));
    }
    glBindVertexArray(0);
    glUseProgram(0);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_SCISSOR_TEST);
}

std::vector<std::uint8_t> GlRenderer::readPixels(int width, int height) {
    std::vector<std::uint8_t> pixels(static_cast<std::size_t>(width) *
                                     static_cast<std::size_t>(height) * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadBuffer(GL_BACK);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
    // OpenGL's rows go bottom up; images go top down.
    const std::size_t row = static_cast<std::size_t>(width) * 4;
    for (int y = 0; y < height / 2; ++y) {
        std::swap_ranges(pixels.begin() + static_cast<std::ptrdiff_t>(y * row),
                         pixels.begin() + static_cast<std::ptrdiff_t>((y + 1) * row),
                         pixels.begin() + static_cast<std::ptrdiff_t>((height - 1 - y) * row));
    }
    return pixels;
}

}  // namespace motionlab::ui
