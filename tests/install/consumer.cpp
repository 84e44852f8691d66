// A program outside the tree using the installed libvalgus: sRGB white in
// CIELAB (D65) is exactly L* = 100, a* = b* = 0, and the compiled-in CIE
// tables are there: illuminant A's white is CIE 15's (109.850, 100, 35.585).
#include <valgus/color/illuminant.h>
#include <valgus/color/observer.h>
#include <valgus/color/spaces.h>
#include <valgus/color/tristimulus.h>

#include <cmath>
#include <cstdio>

int main() {
  const glm::dvec3 lab = valgus::convert_color({1, 1, 1}, "srgb", "lab");
  const glm::dvec3 a = valgus::white_point(valgus::illuminant_a(), valgus::cie1931_2deg());
  std::printf("%.4f %.4f %.4f %.3f %.3f\n", lab.x, lab.y, lab.z, a.x, a.z);
  const bool ok = std::abs(lab.x - 100) < 1e-9 && std::abs(a.x - 109.850) < 0.005 && std::abs(a.z - 35.585) < 0.005;
  return ok ? 0 : 1;
}
