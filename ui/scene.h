// What the viewport shows, as flat vertex arrays in world space: the renderer draws them and
// nothing else. Building them is the CPU half of a frame (the editor benchmark measures it).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "math/pose.h"
#include "motion/screw.h"

namespace motionlab::ui {

// Colours are packed RGBA8 in ImGui's IM_COL32 layout (R in the low byte).
constexpr std::uint32_t rgba(unsigned r, unsigned g, unsigned b, unsigned a = 255) {
    return (a << 24) | (b << 16) | (g << 8) | r;
}

struct LineVertex {
    glm::vec3 position;
    std::uint32_t color;
};

struct MeshVertex {
    glm::vec3 position;
    glm::vec3 normal;
    std::uint32_t color;  // alpha < 255 goes to the transparent list
};

// Line segments (pairs of vertices) and triangles (triples). Buffers keep their capacity
// between frames: clear() does not free.
struct SceneGeometry {
    std::vector<LineVertex> lines;
    std::vector<MeshVertex> triangles;    // opaque, depth-written
    std::vector<MeshVertex> transparent;  // drawn after, blended, without depth writes

    void clear() {
        lines.clear();
        triangles.clear();
        transparent.clear();
    }
};

// The moving object: a small dart, nose along local +Z, a fin along +Y on one side only and a
// red right wing, so that its rotation reads at a glance. About 1.6 units long.
struct ObjectModel {
    // Corners of its bounding box: the default points whose helices are traced.
    static std::vector<Vec3> corners();
    // Appends the object at pose, scaled by scale, with every colour's alpha replaced when
    // alpha < 255.
    static void append(SceneGeometry& scene, const Pose& pose, double scale = 1.0,
                       std::uint8_t alpha = 255);
};

// [SECTION] Builders: each appends to scene.

void addGrid(SceneGeometry& scene, double halfExtent, double step);
void addWorldAxes(SceneGeometry& scene, double length);
// A key pose's frame: I red, J green, K blue arrows of the given length.
void addFrame(SceneGeometry& scene, const Pose& pose, double length, bool highlighted);
void addPolyline(SceneGeometry& scene, std::span<const Vec3> points, std::uint32_t color,
                 bool closed = false);
// The screw axis as a line of the given half-length through the axis point closest to center,
// with an arrowhead in the axis direction.
void addScrewAxis(SceneGeometry& scene, const Screw& screw, const Vec3& center, double halfLength,
                  std::uint32_t color);
// A small cross at p (for helix points and the pivot).
void addMarker(SceneGeometry& scene, const Vec3& p, double size, std::uint32_t color);

// The point of the screw axis nearest to p.
Vec3 closestAxisPoint(const Screw& screw, const Vec3& p);

}  // namespace motionlab::ui
