// Basic double-precision types shared by all of core/.
#pragma once

#include <glm/gtc/quaternion.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace motionlab {

using Vec2 = glm::dvec2;
using Vec3 = glm::dvec3;
// GLM quaternion: the constructor takes (w, x, y, z); members are .x .y .z .w.
// Presets and the command-line tool use glTF order [x, y, z, w].
using Quat = glm::dquat;

inline constexpr double kPi = 3.141592653589793238462643383279502884;

}  // namespace motionlab
