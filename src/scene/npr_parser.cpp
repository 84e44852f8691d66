// The scene file's non-photorealistic keys (docs/scene-format.md, "Styles"):
// a material's "toon", "gooch", "map" and "art" objects and an object's
// "outline".
#include "image/formats.h"
#include "scene/scene_parts.h"
#include "scene/scene_values.h"
#include "shading/toon.h"

#include <valgus/error.h>
#include <valgus/image.h>

namespace valgus::scene_parts {
namespace {

using scene_values::color;
using scene_values::in_range;
using scene_values::non_negative;

float positive(const json::Node& n) {
  const float v = n.number();
  if (!(v > 0)) n.fail("must be > 0, got " + scene_values::format(v));
  return v;
}

int integer_in(const json::Node& n, int lo, int hi) {
  const std::int64_t v = n.integer();
  if (v < lo || v > hi) n.fail("must be an integer from " + std::to_string(lo) + " to " + std::to_string(hi) +
                               ", got " + std::to_string(v));
  return static_cast<int>(v);
}

std::vector<glm::vec3> colour_list(const json::Node& node) {
  std::vector<glm::vec3> list;
  for (const json::Node& c : node.elements()) list.push_back(color(c));
  if (list.empty()) node.fail("a ramp needs at least one colour");
  if (list.size() > 4096) node.fail("a ramp has at most 4096 colours, got " + std::to_string(list.size()));
  return list;
}

// A PNG ramp: the top row of the image, left (u = 0) to right, decoded to linear.
std::vector<glm::vec3> png_ramp(const json::Node& node, const std::filesystem::path& base_dir) {
  const std::string path = (base_dir / node.string()).string();
  Image image;
  try {
    // The width is refused from the header, before the rows are decoded.
    image = read_png(path, [&](const ImageHeader& header) {
      if (header.width > 4096) throw Error(path + ": a ramp image is at most 4096 pixels wide");
    });
  } catch (const Error& e) {
    node.fail(e.what());
  }
  return std::vector<glm::vec3>(image.pixels.begin(), image.pixels.begin() + image.width);
}

ToonStyle parse_toon(const json::Node& node, const std::filesystem::path& base_dir) {
  const json::Object obj(node, {"bands", "ramp", "specular_threshold", "rim_color", "rim_threshold"});
  ToonStyle t;
  const auto bands = obj.get("bands"), ramp = obj.get("ramp");
  if (bands && ramp) ramp->fail("give either bands or ramp, not both");
  if (bands) t.ramp = shading::toon_bands(integer_in(*bands, 1, 256));
  if (ramp) t.ramp = ramp->is_string() ? png_ramp(*ramp, base_dir) : colour_list(*ramp);
  if (auto n = obj.get("specular_threshold")) t.specular_threshold = in_range(*n, 0, 1, false);
  if (auto n = obj.get("rim_color")) t.rim_color = color(*n);
  if (auto n = obj.get("rim_threshold")) t.rim_threshold = in_range(*n, -1, 1, false);
  return t;
}

GoochStyle parse_gooch(const json::Node& node) {
  const json::Object obj(node, {"b", "y", "alpha", "beta"});
  GoochStyle g;
  if (auto n = obj.get("b")) g.b = in_range(*n, 0, 1, false);
  if (auto n = obj.get("y")) g.y = in_range(*n, 0, 1, false);
  if (auto n = obj.get("alpha")) g.alpha = in_range(*n, 0, 1, false);
  if (auto n = obj.get("beta")) g.beta = in_range(*n, 0, 1, false);
  return g;
}

MapStyle parse_map(const json::Node& node) {
  const json::Object obj(node, {"ramp", "sun_azimuth", "sun_altitude", "hillshade", "contour_interval",
                                "contour_width", "index_every", "index_width", "contour_color", "labels", "label_size",
                                "label_spacing", "label_scale"});
  MapStyle m;
  if (auto n = obj.get("ramp")) {
    m.ramp.clear();
    for (const json::Node& stop : n->elements()) {
      const std::vector<json::Node> e = stop.elements();
      if (e.size() != 2) stop.fail("expected [height, [r, g, b]], got " + std::to_string(e.size()) + " values");
      const HeightStop s{e[0].number(), color(e[1])};
      if (!m.ramp.empty() && !(s.height > m.ramp.back().height)) e[0].fail("heights must increase");
      m.ramp.push_back(s);
    }
    if (m.ramp.empty()) n->fail("a ramp needs at least one stop");
  }
  if (auto n = obj.get("sun_azimuth")) m.sun_azimuth_deg = in_range(*n, 0, 360, false);
  if (auto n = obj.get("sun_altitude")) m.sun_altitude_deg = in_range(*n, 0, 90, false);
  if (auto n = obj.get("hillshade")) m.hillshade = in_range(*n, 0, 1, false);
  if (auto n = obj.get("contour_interval")) m.contour_interval = positive(*n);
  if (auto n = obj.get("contour_width")) m.contour_width_px = in_range(*n, 0, 64, false);
  if (auto n = obj.get("index_every")) m.index_every = integer_in(*n, 0, 1000);
  if (auto n = obj.get("index_width")) m.index_width_px = in_range(*n, 0, 64, false);
  if (auto n = obj.get("contour_color")) m.contour_color = color(*n);
  if (auto n = obj.get("labels")) m.labels = n->boolean();
  if (auto n = obj.get("label_size")) m.label_size_px = in_range(*n, 4, 128, false);
  if (auto n = obj.get("label_spacing")) m.label_spacing_px = in_range(*n, 1, 100000, false);
  if (auto n = obj.get("label_scale")) m.label_scale = positive(*n);
  return m;
}

ArtParams parse_art(const json::Node& node) {
  const json::Object obj(node, {"style", "ink", "paper", "cell", "scale"});
  ArtParams a;
  const json::Node style = obj.required("style");
  const std::string s = style.string();
  if (s == "hatching") a.style = ArtStyle::hatching;
  else if (s == "halftone") a.style = ArtStyle::halftone;
  else style.fail("unknown art style \"" + s + "\" (allowed: hatching, halftone)");
  if (auto n = obj.get("ink")) a.ink = color(*n);
  if (auto n = obj.get("paper")) a.paper = color(*n);
  if (auto n = obj.get("cell")) a.cell_px = in_range(*n, 1, 256, false);
  if (auto n = obj.get("scale")) a.scale = positive(*n);
  return a;
}

}  // namespace

bool parse_npr_model(const json::Node& node, NprStyle& style) {
  const std::string s = node.string();
  if (s == "toon") style.model = NprModel::toon;
  else if (s == "gooch") style.model = NprModel::gooch;
  else if (s == "map") style.model = NprModel::map;
  else return false;
  return true;
}

void parse_npr_keys(const json::Node& obj, const std::filesystem::path& base_dir, NprStyle& style) {
  // A style's parameters only with its model, so that a misspelt model is not silently ignored.
  auto only_with = [&](std::string_view key, NprModel model, const char* name) -> std::optional<json::Node> {
    auto n = obj.member(key);
    if (n && style.model != model) n->fail(std::string("only for \"model\": \"") + name + "\"");
    return n;
  };
  if (auto n = only_with("toon", NprModel::toon, "toon")) style.toon = parse_toon(*n, base_dir);
  if (auto n = only_with("gooch", NprModel::gooch, "gooch")) style.gooch = parse_gooch(*n);
  if (auto n = only_with("map", NprModel::map, "map")) style.map = parse_map(*n);
  if (auto n = obj.member("art")) style.art = parse_art(*n);
}

OutlineStyle parse_outline(const json::Node& node) {
  OutlineStyle o;
  o.enabled = true;
  if (node.json().is_boolean()) {
    o.enabled = node.boolean();
    return o;
  }
  const json::Object obj(node, {"width", "color", "silhouette", "crease", "boundary", "crease_angle", "hidden",
                                "dash", "depth_tolerance", "method", "depth_jump"});
  if (auto n = obj.get("width")) o.width_px = in_range(*n, 0, 64, true);
  if (auto n = obj.get("color")) o.color = color(*n);
  if (auto n = obj.get("silhouette")) o.silhouette = n->boolean();
  if (auto n = obj.get("crease")) o.crease = n->boolean();
  if (auto n = obj.get("boundary")) o.boundary = n->boolean();
  if (auto n = obj.get("crease_angle")) o.crease_angle_deg = in_range(*n, 0, 180, false);
  if (auto n = obj.get("hidden")) {
    const std::string h = n->string();
    if (h == "dashed") o.hidden_dashed = true;
    else if (h != "none") n->fail("expected \"none\" or \"dashed\", got \"" + h + "\"");
  }
  if (auto n = obj.get("dash")) o.dash_px = in_range(*n, 1, 1000, false);
  if (auto n = obj.get("depth_tolerance")) o.depth_tolerance = in_range(*n, 0, 1, false);
  if (auto n = obj.get("method")) {
    const std::string m = n->string();
    if (m == "screen") o.method = OutlineMethod::screen;
    else if (m != "mesh") n->fail("expected \"mesh\" or \"screen\", got \"" + m + "\"");
  }
  if (auto n = obj.get("depth_jump")) o.depth_jump = in_range(*n, 0, 1, true);
  if (o.method == OutlineMethod::screen && o.hidden_dashed)
    obj.get("hidden")->fail("hidden lines need \"method\": \"mesh\" (the screen method finds visible edges only)");
  return o;
}

}  // namespace valgus::scene_parts
