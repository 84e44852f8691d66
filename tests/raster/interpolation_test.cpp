// Perspective-correct interpolation and near-plane clipping, checked against
// an independent ray cast: for every pixel centre, a ray from the eye is
// intersected with the triangle in double precision; where it hits beyond the
// near plane and before the far plane, the pixel must be covered and show the vertex values
// interpolated with the hit point's barycentric coordinates (which is what
// perspective-correct interpolation means); where it misses, the background.
#include "pixel_scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>

namespace valgus {
namespace {

struct Hit {
  glm::dvec3 bary;
  double depth;  // view-space distance along -Z
  double edge_margin;  // smallest barycentric: distance from the boundary
};

std::optional<Hit> cast(const Scene& s, const glm::dvec3 (&v)[3], int px, int py) {
  const double t = std::tan(glm::radians(double(s.camera.fov_y_deg)) / 2);
  const double aspect = double(s.width) / s.height;
  const double nx = 2.0 * (px + 0.5) / s.width - 1.0, ny = 1.0 - 2.0 * (py + 0.5) / s.height;
  // Camera at eye looking down -Z with +Y up (the scenes below use that pose).
  const glm::dvec3 o(s.camera.eye);
  const glm::dvec3 d(nx * t * aspect, ny * t, -1.0);
  // Moller-Trumbore.
  const glm::dvec3 e1 = v[1] - v[0], e2 = v[2] - v[0];
  const glm::dvec3 p = glm::cross(d, e2);
  const double det = glm::dot(e1, p);
  if (std::abs(det) < 1e-15) return std::nullopt;
  const glm::dvec3 q = o - v[0];
  const double b1 = glm::dot(q, p) / det;
  const glm::dvec3 r = glm::cross(q, e1);
  const double b2 = glm::dot(d, r) / det;
  const double dist = glm::dot(e2, r) / det;  // ray parameter; d.z = -1 so it is the view depth
  const double b0 = 1 - b1 - b2;
  if (dist <= 0) return std::nullopt;
  return Hit{{b0, b1, b2}, dist, std::min({b0, b1, b2})};
}

// A Gouraud triangle whose vertex colours are cos(theta_i) through the
// normals (sin theta_i, 0, cos theta_i) under a light travelling along -Z.
Scene gouraud_triangle(const glm::dvec3 (&v)[3], const double (&theta)[3], glm::dvec3 eye) {
  Scene s = testing::pixel_scene(64);
  s.width = 96;  // non-square, to exercise the aspect ratio
  s.camera.eye = glm::vec3(eye);
  s.camera.target = glm::vec3(eye) - glm::vec3(0, 0, 1);
  s.camera.near = 0.5f;
  s.background = {-1, -1, -1};
  Light light;
  light.direction = {0, 0, -1};
  s.lights = {light};
  Material m;
  m.ambient = m.specular = glm::vec3(0);
  m.diffuse = glm::vec3(1);
  m.double_sided = true;
  s.materials = {m};
  Mesh mesh;
  for (int i = 0; i < 3; ++i) {
    mesh.positions.push_back(glm::vec3(v[i]));
    mesh.normals.push_back(glm::vec3(std::sin(theta[i]), 0, std::cos(theta[i])));
  }
  mesh.triangles = {{0, 1, 2}};
  s.meshes = {mesh};
  Object o;
  o.shading = ShadingMode::gouraud;
  s.objects = {o};
  return s;
}

void check_against_ray_cast(const Scene& s, const glm::dvec3 (&v)[3], const double (&theta)[3],
                            int* covered_out = nullptr) {
  const Image image = render(s);
  int covered = 0;
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      const std::optional<Hit> hit = cast(s, v, x, y);
      const float got = image.at(x, y).x;
      if (!hit || hit->edge_margin < -1e-3 || hit->depth < s.camera.near * 0.999 ||
          hit->depth > s.camera.far * 1.001) {
        EXPECT_EQ(got, -1.0f) << "pixel " << x << "," << y << " should be background";
        continue;
      }
      // On an edge or a clipping plane: either.
      if (hit->edge_margin < 1e-3 || hit->depth < s.camera.near * 1.001 || hit->depth > s.camera.far * 0.999) continue;
      ++covered;
      const double expected = hit->bary.x * std::cos(theta[0]) + hit->bary.y * std::cos(theta[1]) +
                              hit->bary.z * std::cos(theta[2]);
      // Vertices snap to 1/256 pixel, which moves barycentrics by up to about
      // 1/512 px times their gradient; affine interpolation would be ~1e-1 off.
      EXPECT_NEAR(got, expected, 6e-4) << "pixel " << x << "," << y;
    }
  if (covered_out) *covered_out = covered;
}

TEST(RasterInterpolation, PerspectiveCorrectOnATriangleReceedingInDepth) {
  // Depth from 1 to 7 units: screen-space (affine) interpolation would be off
  // by up to ~0.2 here; perspective-correct is exact to float precision.
  const glm::dvec3 v[3] = {{-1.5, -1, -1}, {1.5, -1, -7}, {0.2, 1.2, -3}};
  const double theta[3] = {0.0, 1.4, 0.7};
  int covered = 0;
  check_against_ray_cast(gouraud_triangle(v, theta, {0, 0, 0}), v, theta, &covered);
  EXPECT_GT(covered, 500);
}

TEST(RasterInterpolation, TriangleCrossingTheNearPlane) {
  // One vertex 3 units behind the eye: the triangle is cut at the near plane
  // and the remaining polygon must interpolate as the original triangle did.
  const glm::dvec3 v[3] = {{-2, -1, 3}, {2, -1, -6}, {-0.5, 1.5, -4}};
  const double theta[3] = {1.2, 0.1, 0.6};
  int covered = 0;
  check_against_ray_cast(gouraud_triangle(v, theta, {0, 0, 0}), v, theta, &covered);
  EXPECT_GT(covered, 1000);
}

TEST(RasterInterpolation, TriangleWhollyBehindTheCameraDrawsNothing) {
  const glm::dvec3 v[3] = {{-2, -1, 3}, {2, -1, 2}, {0, 1.5, 4}};
  const double theta[3] = {0, 0, 0};
  const Image image = render(gouraud_triangle(v, theta, {0, 0, 0}));
  for (const glm::vec3& p : image.pixels) ASSERT_EQ(p.x, -1.0f);
}

TEST(RasterInterpolation, TriangleSurroundingTheEye) {
  // The eye is inside the triangle's plane extent, vertices on both sides of
  // the camera plane and far outside the view: guard-band and near clipping.
  const glm::dvec3 v[3] = {{-40, -2, 30}, {40, -2, 30}, {0, -2, -60}};
  const double theta[3] = {0.3, 0.9, 0.0};
  int covered = 0;
  check_against_ray_cast(gouraud_triangle(v, theta, {0, 0, 0}), v, theta, &covered);
  EXPECT_GT(covered, 2000);
}

}  // namespace
}  // namespace valgus

namespace valgus {
namespace {

TEST(RasterInterpolation, DoubleSidedBackFaceInterpolatesItsOwnVertices) {
  // The same Gouraud triangle seen from behind (eye on the other side,
  // vertices mirrored so the geometry on screen is identical): every pixel
  // must show the same interpolated vertex colours, whichever face is seen.
  const glm::dvec3 v[3] = {{-1.5, -1, -2}, {1.5, -1.2, -3}, {0.2, 1.2, -2.5}};
  const double theta[3] = {0.0, 1.2, 0.6};
  Scene front = gouraud_triangle(v, theta, {0, 0, 0});
  Scene back = front;
  std::swap(back.meshes[0].triangles[0].y, back.meshes[0].triangles[0].z);  // now a back face
  // A back face is lit with -n: flip the stored normals so -n is the front's n.
  for (glm::vec3& n : back.meshes[0].normals) n = -n;
  const Image a = render(front), b = render(back);
  int covered = 0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) {
    EXPECT_NEAR(a.pixels[i].x, b.pixels[i].x, 1e-5f) << i;
    covered += a.pixels[i].x >= 0;
  }
  EXPECT_GT(covered, 500);
  int dummy = 0;
  check_against_ray_cast(back, v, theta, &dummy);
}

TEST(RasterInterpolation, SmallTrianglesFrontAndBack) {
  // Triangles a few pixels across take the rasterizer's small-triangle
  // batch, which sets the Gouraud colour planes lane-wise (including a
  // double-sided back face's, whose raster vertices 1 and 2 swap): the same
  // ray-cast check, every pixel of each, seen from the front and the back.
  int covered = 0;
  for (int i = 0; i < 8; ++i) {
    const double cx = -0.9 + 0.25 * i, cy = 0.5 - 0.13 * i, z = -2.0 - 0.1 * i, r = 0.14 + 0.03 * (i % 3);
    const glm::dvec3 v[3] = {{cx - r, cy - 0.7 * r, z}, {cx + r, cy - 0.9 * r, z - 0.3 * r}, {cx + 0.2 * r, cy + r, z + 0.2 * r}};
    const double theta[3] = {0.1 * i, 1.2 - 0.1 * i, 0.6};
    const Scene front = gouraud_triangle(v, theta, {0, 0, 0});
    int n = 0;
    check_against_ray_cast(front, v, theta, &n);
    covered += n;
    Scene back = front;
    std::swap(back.meshes[0].triangles[0].y, back.meshes[0].triangles[0].z);
    for (glm::vec3& normal : back.meshes[0].normals) normal = -normal;
    const glm::dvec3 w[3] = {v[0], v[2], v[1]};
    const double phi[3] = {theta[0], theta[2], theta[1]};
    check_against_ray_cast(back, w, phi, &n);
    covered += n;
  }
  EXPECT_GT(covered, 150);  // the checks saw pixels, not only edges
}

}  // namespace
}  // namespace valgus
