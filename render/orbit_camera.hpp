// Orbit camera as in common 3D tools: orbit around a target, pan in the view plane, dolly zoom.
// Pure math (no OpenGL); angles in radians, distances in model units. World +Y up, or +Z up
// (z_up): the presets then follow that convention (front looks along +Y from -Y, as for Z-up
// models; with Y up, front looks along -Z from +Z).
#pragma once
#include <glm/glm.hpp>

namespace cagekit::render {

enum class ViewPreset { Front, Side, Top, Back, OtherSide, Bottom };

class OrbitCamera {
 public:
  glm::vec3 target{0.0f};
  float yaw = 0.6f;       // around the world's up axis
  float pitch = 0.35f;    // elevation, clamped to (-pi/2, pi/2)
  float distance = 3.0f;  // from target
  float fov_y = 0.7f;     // vertical field of view
  float scene_radius = 1.0f;
  bool z_up = false;      // world +Z is up (yaw turns about Z)

  glm::vec3 eye() const;
  glm::mat4 view() const;
  glm::mat4 projection(float aspect) const;

  // Mouse deltas in pixels; viewport height in pixels for pan scaling.
  void orbit(float dx, float dy);
  void pan(float dx, float dy, float viewport_height);
  void zoom(float wheel_steps);
  // Centres the sphere (center, radius) in view at a distance that fits it.
  void frame(const glm::vec3& center, float radius);
  void set_view(ViewPreset v);
};

}  // namespace cagekit::render
