// A perfect mirror (k_r = 1, no local terms) filling the plane z = 0, seen
// from (0, 0, 1) with fov_y = 90 degrees, and an emitting sphere behind the
// camera at c = (cx, cy, cz), cz > 1, which the camera cannot see directly.
// The mirror shows it where the reflected sphere, centred at (cx, cy, -cz),
// would appear: pixel (i, j) must be the sphere's emission exactly when the
// straight ray from the eye through its centre meets the mirrored sphere,
// and the background exactly when it misses it (pixels whose four corners
// disagree are the boundary and are not judged).
#include "trace/trace_scene.h"

#include <valgus/trace.h>

#include <gtest/gtest.h>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace valgus {
namespace {

using glm::dvec3;

constexpr int kSize = 128;
const dvec3 kCentre(0.3, 0.2, 1.4);
constexpr double kRadius = 0.25;

bool sees_mirrored_sphere(double x, double y) {
  const dvec3 eye(0, 0, 1), d = glm::normalize(dvec3(2 * x / kSize - 1, 1 - 2 * y / kSize, -1));
  const dvec3 oc = eye - dvec3(kCentre.x, kCentre.y, -kCentre.z);
  const double b = glm::dot(oc, d), c = glm::dot(oc, oc) - kRadius * kRadius;
  return b * b - c >= 0 && -b > 0;
}

TEST(TraceMirror, ShowsTheSphereAtItsMirroredPosition) {
  Scene s;
  s.width = s.height = kSize;
  s.camera.eye = {0, 0, 1};
  s.camera.fov_y_deg = 90;
  s.background = {0, 0, 1};
  Material mirror = testing::emitting(glm::vec3(0));
  mirror.mirror = glm::vec3(1);
  Mesh quad;
  quad.positions = {{-3, -3, 0}, {3, -3, 0}, {3, 3, 0}, {-3, 3, 0}};
  quad.normals.assign(4, {0, 0, 1});
  quad.triangles = {{0, 1, 2}, {0, 2, 3}};
  testing::add_object(s, quad, testing::add_material(s, mirror));
  const glm::mat4 m = glm::scale(glm::translate(glm::mat4(1), glm::vec3(kCentre)), glm::vec3(float(kRadius)));
  testing::add_object(s, testing::uv_sphere(96), testing::add_material(s, testing::emitting({1, 0, 0})), m);
  Image image;
  RayTracer(TraceOptions{}).render(s, image);
  int red = 0, blue = 0;
  for (int j = 0; j < kSize; ++j)
    for (int i = 0; i < kSize; ++i) {
      const bool a = sees_mirrored_sphere(i, j), b = sees_mirrored_sphere(i + 1, j);
      const bool c = sees_mirrored_sphere(i, j + 1), d = sees_mirrored_sphere(i + 1, j + 1);
      if (a != b || a != c || a != d) continue;
      if (a) {
        ++red;
        EXPECT_EQ(image.at(i, j), glm::vec3(1, 0, 0)) << i << "," << j;
      } else {
        ++blue;
        EXPECT_EQ(image.at(i, j), glm::vec3(0, 0, 1)) << i << "," << j;
      }
    }
  EXPECT_GT(red, 80);  // the mirrored disc: radius ~ 0.25 / 2.4 * 64 = 6.7 pixels
  EXPECT_GT(blue, 10000);
}

}  // namespace
}  // namespace valgus
