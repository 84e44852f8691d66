// The named-space table behind `valgus color convert`.
#include <valgus/color/spaces.h>
#include <valgus/color/cielab.h>
#include <valgus/color/illuminant.h>
#include <valgus/color/lch.h>
#include <valgus/color/models.h>
#include <valgus/color/observer.h>
#include <valgus/color/oklab.h>
#include <valgus/color/tristimulus.h>
#include <valgus/error.h>

#include <array>
#include <cctype>
#include <cstdio>
#include <functional>
#include <limits>

namespace valgus {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

glm::dvec3 white_of(glm::dvec2 xy) { return xyy_to_xyz({xy.x, xy.y, 1.0}); }

// Linear RGB of `space` <-> XYZ relative to D65 at Y = 1.
glm::dmat3 rgb_to_d65(const RgbSpace& space) {
  if (space.primaries().white == kD65) return space.rgb_to_xyz();
  return adaptation_matrix(white_of(space.primaries().white), white_of(kD65)) * space.rgb_to_xyz();
}

using Map = std::function<glm::dvec3(const glm::dvec3&, const ConvertOptions&)>;

// The range of each component, and its name for messages.
struct Range {
  std::array<const char*, 3> names;
  glm::dvec3 lo, hi;
};

const Range kUnit{{"R", "G", "B"}, glm::dvec3(0), glm::dvec3(1)};

struct NamedSpace {
  std::string name;
  Range range;
  bool rgb = false;
  Map to_xyz, from_xyz;
  // Set for srgb, srgb-linear and the sRGB models: a direct route through
  // encoded sRGB, so that e.g. srgb -> hsv does not pick up matrix rounding.
  std::function<glm::dvec3(const glm::dvec3&)> to_srgb, from_srgb;
};

NamedSpace rgb_entry(const std::string& name, const RgbSpace& space, bool encoded) {
  const glm::dmat3 to = rgb_to_d65(space), from = glm::inverse(to);
  // Scene-linear ACEScg has no upper end; display RGB runs to its white.
  const Range range = &space == &acescg_space() ? Range{kUnit.names, glm::dvec3(0), glm::dvec3(kInf)} : kUnit;
  return {name, range, true,
          [&space, to, encoded](const glm::dvec3& v, const ConvertOptions&) {
            return 100.0 * (to * (encoded ? space.decode(v) : v));
          },
          [&space, from, encoded](const glm::dvec3& xyz, const ConvertOptions& o) {
            const glm::dvec3 rgb = map_to_gamut(from * (xyz / 100.0), space, o.mapping);
            return encoded ? space.encode(rgb) : rgb;
          },
          {},
          {}};
}

// A space defined on encoded sRGB (srgb itself, srgb-linear, cmy, yiq, hsv, hls).
NamedSpace srgb_family(const std::string& name, Range range, bool rgb,
                       std::function<glm::dvec3(const glm::dvec3&)> from_srgb,
                       std::function<glm::dvec3(const glm::dvec3&)> to_srgb) {
  const NamedSpace srgb = rgb_entry("srgb", srgb_space(), true);
  return {name, range, rgb,
          [srgb, to_srgb](const glm::dvec3& v, const ConvertOptions& o) { return srgb.to_xyz(to_srgb(v), o); },
          [srgb, from_srgb](const glm::dvec3& xyz, const ConvertOptions& o) {
            return from_srgb(srgb.from_xyz(xyz, o));
          },
          to_srgb, from_srgb};
}

// CIELAB or CIELUV (or a polar form) against options.white, reached from
// D65-relative XYZ by Bradford adaptation when that white is not D65.
NamedSpace opponent(const std::string& name, Range range,
                    glm::dvec3 (*to)(const glm::dvec3&, const glm::dvec3&),
                    glm::dvec3 (*from)(const glm::dvec3&, const glm::dvec3&), bool polar) {
  return {name, range, false,
          [=](const glm::dvec3& v, const ConvertOptions& o) {
            const glm::dvec3 xyz = to(polar ? polar_to_opponent(v) : v, o.white);
            return o.white == kD65White ? xyz : adaptation_matrix(o.white, kD65White) * xyz;
          },
          [=](const glm::dvec3& xyz, const ConvertOptions& o) {
            const glm::dvec3 seen = o.white == kD65White ? xyz : adaptation_matrix(kD65White, o.white) * xyz;
            const glm::dvec3 lab = from(seen, o.white);
            return polar ? opponent_to_polar(lab) : lab;
          },
          {},
          {}};
}

NamedSpace plain(const std::string& name, Range range, std::function<glm::dvec3(const glm::dvec3&)> to,
                 std::function<glm::dvec3(const glm::dvec3&)> from) {
  return {name, range, false, [to](const glm::dvec3& v, const ConvertOptions&) { return to(v); },
          [from](const glm::dvec3& xyz, const ConvertOptions&) { return from(xyz); }, {}, {}};
}

glm::dvec3 same(const glm::dvec3& v) { return v; }
glm::dvec3 srgb_encode3(const glm::dvec3& v) { return srgb_space().encode(v); }
glm::dvec3 srgb_decode3(const glm::dvec3& v) { return srgb_space().decode(v); }

// YIQ is linear in R'G'B', so its range is spanned by the RGB cube's corners.
Range yiq_range() {
  Range r{{"Y", "I", "Q"}, glm::dvec3(kInf), glm::dvec3(-kInf)};
  for (int corner = 0; corner < 8; ++corner) {
    const glm::dvec3 yiq = rgb_to_yiq({corner & 1, (corner >> 1) & 1, (corner >> 2) & 1});
    r.lo = glm::min(r.lo, yiq);
    r.hi = glm::max(r.hi, yiq);
  }
  return r;
}

const std::vector<NamedSpace>& table() {
  const Range lab_range{{"L*", "a*", "b*"}, {0, -kInf, -kInf}, {100, kInf, kInf}};
  const Range luv_range{{"L*", "u*", "v*"}, {0, -kInf, -kInf}, {100, kInf, kInf}};
  const Range lch_range{{"L*", "C*", "h"}, {0, 0, 0}, {100, kInf, 360}};
  static const std::vector<NamedSpace> spaces = {
      srgb_family("srgb", kUnit, true, same, same),
      srgb_family("srgb-linear", kUnit, true, srgb_decode3, srgb_encode3),
      rgb_entry("rec709", rec709_space(), true),
      rgb_entry("rec709-linear", rec709_space(), false),
      rgb_entry("rec2020", rec2020_space(), true),
      rgb_entry("rec2020-linear", rec2020_space(), false),
      rgb_entry("display-p3", display_p3_space(), true),
      rgb_entry("display-p3-linear", display_p3_space(), false),
      rgb_entry("adobe-rgb", adobe_rgb_space(), true),
      rgb_entry("adobe-rgb-linear", adobe_rgb_space(), false),
      rgb_entry("acescg", acescg_space(), false),
      plain("xyz", {{"X", "Y", "Z"}, glm::dvec3(0), glm::dvec3(kInf)}, same, same),
      plain("xyy", {{"x", "y", "Y"}, glm::dvec3(0), {1, 1, kInf}}, [](const glm::dvec3& v) { return xyy_to_xyz(v); },
            [](const glm::dvec3& v) { return xyz_to_xyy(v); }),
      opponent("lab", lab_range, lab_to_xyz, xyz_to_lab, false),
      opponent("luv", luv_range, luv_to_xyz, xyz_to_luv, false),
      opponent("lch", lch_range, lab_to_xyz, xyz_to_lab, true),
      opponent("lchuv", lch_range, luv_to_xyz, xyz_to_luv, true),
      plain("oklab", {{"L", "a", "b"}, {0, -kInf, -kInf}, {1, kInf, kInf}},
            [](const glm::dvec3& v) { return 100.0 * oklab_to_xyz(v); },
            [](const glm::dvec3& v) { return xyz_to_oklab(v / 100.0); }),
      plain("oklch", {{"L", "C", "h"}, {0, 0, 0}, {1, kInf, 360}},
            [](const glm::dvec3& v) { return 100.0 * oklab_to_xyz(polar_to_opponent(v)); },
            [](const glm::dvec3& v) { return opponent_to_polar(xyz_to_oklab(v / 100.0)); }),
      srgb_family("cmy", {{"C", "M", "Y"}, glm::dvec3(0), glm::dvec3(1)}, false, rgb_to_cmy, cmy_to_rgb),
      srgb_family("yiq", yiq_range(), false, rgb_to_yiq, yiq_to_rgb),
      srgb_family("hsv", {{"H", "S", "V"}, glm::dvec3(0), {360, 1, 1}}, false, rgb_to_hsv, hsv_to_rgb),
      srgb_family("hls", {{"H", "L", "S"}, glm::dvec3(0), {360, 1, 1}}, false, rgb_to_hls, hls_to_rgb),
  };
  return spaces;
}

const NamedSpace& find(const std::string& name) {
  std::string lower;
  for (char c : name) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (const NamedSpace& s : table())
    if (s.name == lower) return s;
  std::string valid;
  for (const std::string& n : color_space_names()) valid += (valid.empty() ? "" : ", ") + n;
  throw Error("unknown colour space '" + name + "' (valid: " + valid + ")");
}

std::string short_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

}  // namespace

const std::vector<std::string>& color_space_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const NamedSpace& s : table()) n.push_back(s.name);
    return n;
  }();
  return names;
}

void require_color_space(const std::string& space) { find(space); }

bool is_rgb_space(const std::string& space) { return find(space).rgb; }

std::string out_of_range(const std::string& space, const glm::dvec3& value) {
  const Range& r = find(space).range;
  // Rounding of exact ends (a white from a matrix, 360° from atan2) is not misuse.
  constexpr double kSlack = 1e-9;
  for (int i = 0; i < 3; ++i) {
    const double scale = std::max(1.0, std::abs(value[i]));
    if (value[i] < r.lo[i] - kSlack * scale)
      return std::string(r.names[i]) + " = " + short_number(value[i]) + " is below " + short_number(r.lo[i]);
    if (value[i] > r.hi[i] + kSlack * scale)
      return std::string(r.names[i]) + " = " + short_number(value[i]) + " is above " + short_number(r.hi[i]);
  }
  return {};
}

glm::dvec3 to_xyz(const std::string& space, const glm::dvec3& value, const ConvertOptions& options) {
  return find(space).to_xyz(value, options);
}

glm::dvec3 from_xyz(const std::string& space, const glm::dvec3& xyz, const ConvertOptions& options) {
  return find(space).from_xyz(xyz, options);
}

glm::dvec3 convert_color(const glm::dvec3& value, const std::string& from, const std::string& to,
                         const ConvertOptions& options) {
  const NamedSpace& source = find(from);
  const NamedSpace& target = find(to);
  // A space to itself is the value itself, not a round trip through XYZ.
  if (&source == &target && options.mapping == GamutMapping::none) return value;
  if (source.to_srgb && target.from_srgb) {
    glm::dvec3 rgb = source.to_srgb(value);
    if (options.mapping != GamutMapping::none)
      rgb = srgb_space().encode(map_to_gamut(srgb_space().decode(rgb), srgb_space(), options.mapping));
    return target.from_srgb(rgb);
  }
  return target.from_xyz(source.to_xyz(value, options), options);
}

glm::dvec3 white_by_name(const std::string& illuminant) {
  std::string upper;
  for (char c : illuminant) upper += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  if (upper == "D65") return kD65White;
  return white_point(illuminant_by_name(illuminant), cie1931_2deg());
}

glm::dvec3 xyz_to_linear_rgb(const glm::dvec3& xyz, const glm::dvec3& white, const RgbSpace& space,
                             Adaptation method) {
  const glm::dvec3 relative = xyz / white.y, source = white / white.y;
  const glm::dvec3 target = white_of(space.primaries().white);
  return space.from_xyz(adaptation_matrix(source, target, method) * relative);
}

}  // namespace valgus
