#pragma once
// A map seen from straight above: an orthographic camera on +y looking down
// with north (-z) up, 2 world units tall, so window X = (x + W/(2k)) k and
// Y = (z + 1) k with k = H / 2 pixels per unit; and a map material of white
// paper (no hill shading) with black contours of the given interval.
#include <valgus/scene.h>

namespace valgus::testing {

inline Scene top_view_map(int width, int height, float contour_interval) {
  Scene s;
  s.width = width, s.height = height;
  s.camera.eye = {0, 5, 0};
  s.camera.target = {0, 0, 0};
  s.camera.up = {0, 0, -1};
  s.camera.orthographic = true;
  s.camera.ortho_height = 2;
  s.camera.near = 1;
  s.camera.far = 10;
  Material m;
  m.npr.model = NprModel::map;
  m.npr.map.ramp = {{0, glm::vec3(1)}};
  m.npr.map.hillshade = 0;
  m.npr.map.contour_interval = contour_interval;
  m.npr.map.contour_color = glm::vec3(0);
  s.materials.push_back(m);
  return s;
}

}  // namespace valgus::testing
