#include "render/orbit_camera.hpp"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace cagekit::render {

glm::vec3 OrbitCamera::eye() const {
  const glm::vec3 dir(std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw));
  // Z up: the Y-up direction turned so that its up is +Z and its front (+Z) is -Y.
  return target + distance * (z_up ? glm::vec3(dir.x, -dir.z, dir.y) : dir);
}

glm::mat4 OrbitCamera::view() const { return glm::lookAt(eye(), target, z_up ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0)); }

glm::mat4 OrbitCamera::projection(float aspect) const {
  const float r = std::max(scene_radius, 1e-6f);
  const float near_plane = std::max(distance - 4.0f * r, distance * 1e-3f);
  const float far_plane = distance + 4.0f * r;
  return glm::perspective(fov_y, std::max(aspect, 1e-3f), near_plane, far_plane);
}

void OrbitCamera::orbit(float dx, float dy) {
  yaw -= dx * 0.008f;
  pitch = std::clamp(pitch + dy * 0.008f, -1.55f, 1.55f);
}

void OrbitCamera::pan(float dx, float dy, float viewport_height) {
  const glm::mat4 v = view();
  const glm::vec3 right(v[0][0], v[1][0], v[2][0]);
  const glm::vec3 up(v[0][1], v[1][1], v[2][1]);
  const float units_per_pixel = 2.0f * distance * std::tan(fov_y * 0.5f) / std::max(viewport_height, 1.0f);
  target += (-dx * right + dy * up) * units_per_pixel;
}

void OrbitCamera::zoom(float wheel_steps) {
  distance = std::clamp(distance * std::pow(0.88f, wheel_steps), scene_radius * 0.05f, scene_radius * 50.0f);
}

void OrbitCamera::frame(const glm::vec3& center, float radius) {
  target = center;
  scene_radius = std::max(radius, 1e-6f);
  distance = scene_radius / std::sin(fov_y * 0.5f) * 1.05f;
}

void OrbitCamera::set_view(ViewPreset v) {
  switch (v) {
    case ViewPreset::Front: yaw = 0.0f; pitch = 0.0f; break;
    case ViewPreset::Side: yaw = 1.5707963f; pitch = 0.0f; break;
    case ViewPreset::Top: yaw = 0.0f; pitch = 1.55f; break;
    case ViewPreset::Back: yaw = 3.1415927f; pitch = 0.0f; break;
    case ViewPreset::OtherSide: yaw = -1.5707963f; pitch = 0.0f; break;
    case ViewPreset::Bottom: yaw = 0.0f; pitch = -1.55f; break;
  }
}

}  // namespace cagekit::render
