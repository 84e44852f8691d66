// ΔE*ab, ΔE*94 and CIEDE2000; the last step by step as numbered in Sharma,
// Wu & Dalal (2005), eqs. 1-22.
#include <valgus/color/delta_e.h>

#include <algorithm>
#include <cmath>

namespace valgus {

namespace {

constexpr double kPi = 3.14159265358979323846;
double rad(double deg) { return deg * kPi / 180; }
double deg(double rad) { return rad * 180 / kPi; }
double pow7(double x) { const double x2 = x * x; return x2 * x2 * x2 * x; }

}  // namespace

double delta_e_76(const glm::dvec3& lab1, const glm::dvec3& lab2) {
  const glm::dvec3 d = lab1 - lab2;
  return std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
}

double delta_e_94(const glm::dvec3& reference, const glm::dvec3& sample, const ParametricFactors& k,
                  const Cie94Constants& constants) {
  const double c1 = std::hypot(reference.y, reference.z), c2 = std::hypot(sample.y, sample.z);
  const double dl = reference.x - sample.x, dc = c1 - c2;
  const double da = reference.y - sample.y, db = reference.z - sample.z;
  // ΔH² = Δa² + Δb² − ΔC², which rounding can take a hair below 0.
  const double dh2 = std::max(0.0, da * da + db * db - dc * dc);
  const double s_c = 1 + constants.k1 * c1, s_h = 1 + constants.k2 * c1;
  const double tl = dl / k.k_l, tc = dc / (k.k_c * s_c);
  return std::sqrt(tl * tl + tc * tc + dh2 / (k.k_h * k.k_h * s_h * s_h));
}

double delta_e_2000(const glm::dvec3& lab1, const glm::dvec3& lab2, const ParametricFactors& k) {
  const double k_l = k.k_l, k_c = k.k_c, k_h = k.k_h;
  // 1. C'i and h'i (a* stretched by G so that neutrals stay neutral).
  const double c1 = std::hypot(lab1.y, lab1.z), c2 = std::hypot(lab2.y, lab2.z);
  const double c_mean7 = pow7((c1 + c2) / 2);
  const double g = 0.5 * (1 - std::sqrt(c_mean7 / (c_mean7 + pow7(25))));
  const double a1 = (1 + g) * lab1.y, a2 = (1 + g) * lab2.y;
  const double cp1 = std::hypot(a1, lab1.z), cp2 = std::hypot(a2, lab2.z);
  auto hue = [](double b, double a) {
    if (a == 0 && b == 0) return 0.0;
    const double h = deg(std::atan2(b, a));
    return h < 0 ? h + 360 : h;
  };
  const double h1 = hue(lab1.z, a1), h2 = hue(lab2.z, a2);

  // 2. ΔL', ΔC', ΔH'.
  const double dl = lab2.x - lab1.x, dc = cp2 - cp1;
  double dh = 0;
  if (cp1 * cp2 != 0) {
    dh = h2 - h1;
    if (dh > 180) dh -= 360;
    else if (dh < -180) dh += 360;
  }
  const double d_big_h = 2 * std::sqrt(cp1 * cp2) * std::sin(rad(dh / 2));

  // 3. Weighting functions around the mean L', C', h'.
  const double l_mean = (lab1.x + lab2.x) / 2, cp_mean = (cp1 + cp2) / 2;
  double h_mean = h1 + h2;
  if (cp1 * cp2 != 0) {
    if (std::abs(h1 - h2) <= 180) h_mean = (h1 + h2) / 2;
    else if (h1 + h2 < 360) h_mean = (h1 + h2 + 360) / 2;
    else h_mean = (h1 + h2 - 360) / 2;
  }
  const double t = 1 - 0.17 * std::cos(rad(h_mean - 30)) + 0.24 * std::cos(rad(2 * h_mean)) +
                   0.32 * std::cos(rad(3 * h_mean + 6)) - 0.20 * std::cos(rad(4 * h_mean - 63));
  const double d_theta = 30 * std::exp(-std::pow((h_mean - 275) / 25, 2));
  const double cp_mean7 = pow7(cp_mean);
  const double r_c = 2 * std::sqrt(cp_mean7 / (cp_mean7 + pow7(25)));
  const double l50 = (l_mean - 50) * (l_mean - 50);
  const double s_l = 1 + 0.015 * l50 / std::sqrt(20 + l50);
  const double s_c = 1 + 0.045 * cp_mean;
  const double s_h = 1 + 0.015 * cp_mean * t;
  const double r_t = -std::sin(rad(2 * d_theta)) * r_c;

  const double tl = dl / (k_l * s_l), tc = dc / (k_c * s_c), th = d_big_h / (k_h * s_h);
  return std::sqrt(tl * tl + tc * tc + th * th + r_t * tc * th);
}

}  // namespace valgus
