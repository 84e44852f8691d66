#pragma once
// Primary rays with exactly the rasterizer's camera (geometry/camera.h):
// the point (x, y) of the image, in pixels with row 0 at the top, is
// x_ndc = 2x / W - 1, y_ndc = 1 - 2y / H, which glm::perspective maps from
// the view direction (x_ndc tan(fov/2) aspect, y_ndc tan(fov/2), -1); the
// inverse of lookAt takes it to the world. Its view-space forward component
// is 1, so t is the view depth and t in [near, far] is the rasterizer's
// clipping by the near and far planes.
#include "geometry/camera.h"

#include <valgus/scene.h>

#include <glm/glm.hpp>

#include <cmath>

namespace valgus::trace {

class CameraRays {
 public:
  CameraRays(const Camera& c, int width, int height)
      : eye_(c.eye), near_(c.near), far_(c.far), width_(float(width)), height_(float(height)) {
    const glm::mat3 view_to_world = glm::transpose(glm::mat3(view_matrix(c)));  // a rotation
    const float tan_half = std::tan(glm::radians(c.fov_y_deg) * 0.5f);
    right_ = view_to_world[0] * (tan_half * width_ / height_);
    up_ = view_to_world[1] * tan_half;
    forward_ = -view_to_world[2];
  }
  // The ray through image point (x, y): direction, not unit.
  glm::vec3 direction(float x, float y) const {
    return forward_ + (2.0f * x / width_ - 1.0f) * right_ + (1.0f - 2.0f * y / height_) * up_;
  }
  const glm::vec3& eye() const { return eye_; }
  float near() const { return near_; }
  float far() const { return far_; }

 private:
  glm::vec3 eye_, right_, up_, forward_;
  float near_, far_, width_, height_;
};

}  // namespace valgus::trace
