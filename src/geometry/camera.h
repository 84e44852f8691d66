#pragma once
// The camera, as both renderers use it (docs/design.md, Conventions):
// OpenGL's. The view matrix is lookAt (right-handed, the camera looks down
// -Z), the projection maps the view frustum to clip space with -w <= z <= w,
// and pixel (i, j) has its centre at (i + 1/2, j + 1/2) with row 0 at the top.
#include <valgus/scene.h>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace valgus {

inline glm::mat4 view_matrix(const Camera& c) { return glm::lookAt(c.eye, c.target, c.up); }

inline glm::mat4 projection_matrix(const Camera& c, int width, int height) {
  if (c.orthographic) {
    const float half_h = 0.5f * c.ortho_height, half_w = half_h * float(width) / float(height);
    return glm::ortho(-half_w, half_w, -half_h, half_h, c.near, c.far);
  }
  return glm::perspective(glm::radians(c.fov_y_deg), float(width) / float(height), c.near, c.far);
}

}  // namespace valgus
