// A parallel glass slab (thickness t, index 1.5) turned 30 degrees about y
// between a narrow camera and a plane z = 0 that emits white for x < 0 and
// nothing for x > 0. The slab shifts what each ray sees sideways; where the
// edge x = 0 appears is worked out here for every pixel of the middle row
// by following the ray through the two faces with Snell's law in angle form
// (sin theta_t = sin theta_i / n), in double precision. Pixels whose two
// sides' rays land on different sides of the edge are not judged. Without
// the slab the edge is at x = 0; the classic lateral offset
// t sin(theta_i - theta_t) / cos theta_t (~0.058 here) is checked as well.
#include "trace/trace_scene.h"

#include <valgus/trace.h>

#include <gtest/gtest.h>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

namespace valgus {
namespace {

constexpr int kSize = 256;
constexpr double kFovDeg = 4, kEyeZ = 10, kThick = 0.3, kTilt = glm::radians(30.0), kIor = 1.5, kSlabZ = 1;

// The plane x reached by the camera ray through image column x (middle row),
// in the (x, z) plane; slab or not.
double landing_x(double column, bool slab) {
  const double x_ndc = 2 * column / kSize - 1;
  double px = 0, pz = kEyeZ;
  double angle = std::atan2(-1.0, x_ndc * std::tan(glm::radians(kFovDeg / 2)));  // direction angle in (x, z)
  if (slab) {
    const double nx = std::sin(kTilt), nz = std::cos(kTilt);  // front face normal
    const auto to_face = [&](double offset) {  // along the ray to n.(p - c) = offset
      const double dx = std::cos(angle), dz = std::sin(angle);
      const double s = (offset - (nx * px + nz * (pz - kSlabZ))) / (nx * dx + nz * dz);
      px += s * dx, pz += s * dz;
    };
    const double normal_in = std::atan2(-nz, -nx);  // the direction of -n
    to_face(kThick / 2);
    // Entering: the angle from -n shrinks by Snell.
    const double theta_i = angle - normal_in, theta_t = std::asin(std::sin(theta_i) / kIor);
    angle = normal_in + theta_t;
    to_face(-kThick / 2);
    angle = normal_in + std::asin(std::sin(theta_t) * kIor);  // leaving: back to theta_i
  }
  const double dx = std::cos(angle), dz = std::sin(angle);
  return px + (0 - pz) / dz * dx;
}

Scene slab_scene(bool slab) {
  Scene s;
  s.width = s.height = kSize;
  s.camera.eye = {0, 0, float(kEyeZ)};
  s.camera.fov_y_deg = float(kFovDeg);
  s.camera.far = 100;
  Mesh half;
  half.positions = {{-5, -5, 0}, {0, -5, 0}, {0, 5, 0}, {-5, 5, 0}};
  half.normals.assign(4, {0, 0, 1});
  half.triangles = {{0, 1, 2}, {0, 2, 3}};
  testing::add_object(s, half, testing::add_material(s, testing::emitting(glm::vec3(1))));
  if (slab) {
    Material glass = testing::emitting(glm::vec3(0));
    glass.transmission = 1;
    glass.ior = float(kIor);
    const glm::mat4 m = glm::rotate(glm::translate(glm::mat4(1), glm::vec3(0, 0, float(kSlabZ))), float(kTilt),
                                    glm::vec3(0, 1, 0));
    const float h = float(kThick / 2);
    testing::add_object(s, testing::box({-3, -3, -h}, {3, 3, h}), testing::add_material(s, glass), m);
  }
  return s;
}

void expect_edge(bool slab) {
  Image image;
  RayTracer(TraceOptions{}).render(slab_scene(slab), image);
  const int row = kSize / 2;
  // White through the slab: both faces transmit 1 - R each (and a little
  // more from internal reflections); half of that separates the sides.
  const float white = image.at(0, row).x;
  EXPECT_GT(white, 0.85f);
  int judged = 0;
  for (int i = 0; i < kSize; ++i) {
    const bool left = landing_x(i, slab) < 0, right = landing_x(i + 1, slab) < 0;
    if (left != right) continue;
    ++judged;
    EXPECT_EQ(image.at(i, row).x > 0.5f * white, left) << "column " << i << (slab ? " with" : " without") << " the slab";
  }
  EXPECT_GE(judged, kSize - 1);
}

TEST(TraceGlass, SlabShiftsTheEdgeBySnellsOffset) {
  // Lateral offset of a parallel slab at normal-ish incidence theta_i = 30 deg.
  const double theta_t = std::asin(std::sin(kTilt) / kIor);
  const double offset = kThick * std::sin(kTilt - theta_t) / std::cos(theta_t);
  EXPECT_NEAR(offset, 0.0582, 1e-4);
  // The pixel-centre ray at the image centre lands offset to the -x side of where it would.
  EXPECT_NEAR(landing_x(kSize / 2, false) - landing_x(kSize / 2, true), offset, 2e-3);
  expect_edge(false);
  expect_edge(true);
}

}  // namespace
}  // namespace valgus
