// camera_at_frame: turntables and linearly interpolated camera keys.
#include <valgus/camera_path.h>
#include <valgus/error.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace valgus {
namespace {

Camera turntable(const Camera& base, const CameraAnimation& a, int frame) {
  // The angle in double, reduced mod 360, so that frame 10000 at 0.1 degrees
  // is as exact as frame 10.
  const double degrees = std::fmod(static_cast<double>(frame) * a.degrees_per_frame, 360.0);
  const glm::mat3 r(glm::rotate(glm::mat4(1.0f), glm::radians(static_cast<float>(degrees)), a.axis));
  Camera c = base;
  c.eye = a.center + r * (base.eye - a.center);
  c.target = a.center + r * (base.target - a.center);
  c.up = r * base.up;
  return c;
}

Camera between_keys(const std::vector<CameraKey>& keys, int frame) {
  if (frame <= keys.front().frame) return keys.front().camera;
  if (frame >= keys.back().frame) return keys.back().camera;
  const auto next = std::upper_bound(keys.begin(), keys.end(), frame,
                                     [](int f, const CameraKey& k) { return f < k.frame; });
  const CameraKey& k0 = *(next - 1);
  const CameraKey& k1 = *next;
  const float t = static_cast<float>(frame - k0.frame) / static_cast<float>(k1.frame - k0.frame);
  Camera c = k0.camera;
  c.eye = glm::mix(k0.camera.eye, k1.camera.eye, t);
  c.target = glm::mix(k0.camera.target, k1.camera.target, t);
  c.up = glm::mix(k0.camera.up, k1.camera.up, t);
  c.fov_y_deg = glm::mix(k0.camera.fov_y_deg, k1.camera.fov_y_deg, t);
  return c;
}

}  // namespace

Camera camera_at_frame(const Camera& camera, const CameraAnimation& a, int frame) {
  Camera c = camera;
  if (a.kind == CameraAnimation::Kind::turntable) c = turntable(camera, a, frame);
  if (a.kind == CameraAnimation::Kind::keys) c = between_keys(a.keys, frame);
  // Keys are each valid, but a mix of two can still look nowhere.
  const glm::vec3 view = c.target - c.eye;
  if (glm::length(view) == 0 || glm::length(glm::cross(glm::normalize(view), c.up)) < 1e-6f * glm::length(c.up)) {
    throw Error("frame " + std::to_string(frame) + ": the animated camera has no view direction " +
                "(eye = target, or up parallel to target - eye)");
  }
  return c;
}

}  // namespace valgus
