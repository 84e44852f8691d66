#include "scene/scene_values.h"

#include <array>
#include <charconv>
#include <string_view>
#include <utility>

namespace valgus::scene_values {
namespace {

// Maps a string to one of `choices`, or fails listing them.
template <typename T, std::size_t N>
T choose(const json::Node& node, std::string_view what,
         const std::array<std::pair<std::string_view, T>, N>& choices) {
  const std::string s = node.string();
  std::string list;
  for (const auto& [name, value] : choices) {
    if (name == s) return value;
    list += (list.empty() ? "" : ", ") + std::string(name);
  }
  node.fail("unknown " + std::string(what) + " \"" + s + "\" (expected one of: " + list + ")");
}

}  // namespace

std::string format(float value) {
  char buf[32];
  const auto end = std::to_chars(buf, buf + sizeof buf, value).ptr;
  return std::string(buf, end);
}

glm::vec3 color(const json::Node& node) {
  const glm::vec3 c = node.vec3("[r, g, b]");
  const std::vector<json::Node> e = node.elements();
  for (int i = 0; i < 3; ++i) {
    if (c[i] < 0) e[i].fail("colour components must be >= 0, got " + format(c[i]));
  }
  return c;
}

glm::vec3 direction(const json::Node& node) {
  // In double the squared length of any finite float vector neither
  // overflows nor underflows, so only the zero vector fails.
  const glm::dvec3 d(node.vec3());
  const double len = glm::length(d);
  if (len == 0) node.fail("zero-length direction vector");
  return glm::vec3(d / len);
}

float non_negative(const json::Node& node) {
  const float v = node.number();
  if (v < 0) node.fail("must be >= 0, got " + format(v));
  return v;
}

float in_range(const json::Node& node, float lo, float hi, bool open) {
  const float v = node.number();
  const bool inside = open ? (v > lo && v < hi) : (v >= lo && v <= hi);
  if (!inside) {
    node.fail("must be in " + std::string(open ? "(" : "[") + format(lo) + ", " + format(hi) +
              (open ? ")" : "]") + ", got " + format(v));
  }
  return v;
}

ShadingMode shading_mode(const json::Node& node) {
  static constexpr std::array<std::pair<std::string_view, ShadingMode>, 3> kChoices{{
      {"flat", ShadingMode::flat}, {"gouraud", ShadingMode::gouraud}, {"phong", ShadingMode::phong}}};
  return choose(node, "shading mode", kChoices);
}

NormalWeighting normal_weighting(const json::Node& node) {
  static constexpr std::array<std::pair<std::string_view, NormalWeighting>, 3> kChoices{{
      {"unit", NormalWeighting::unit}, {"area", NormalWeighting::area}, {"angle", NormalWeighting::angle}}};
  return choose(node, "normal weighting", kChoices);
}

ShadowMethod shadow_method(const json::Node& node) {
  static constexpr std::array<std::pair<std::string_view, ShadowMethod>, 2> kChoices{{
      {"ray", ShadowMethod::ray}, {"map", ShadowMethod::map}}};
  return choose(node, "shadow method", kChoices);
}

ReflectionModel reflection_model(const json::Node& node) {
  static constexpr std::array<std::pair<std::string_view, ReflectionModel>, 5> kChoices{{
      {"phong", ReflectionModel::phong},
      {"blinn-phong", ReflectionModel::blinn_phong},
      {"cook-torrance-1982", ReflectionModel::cook_torrance_1982},
      {"cook-torrance", ReflectionModel::cook_torrance},
      {"gltf-pbr", ReflectionModel::gltf_pbr}}};
  return choose(node, "reflection model", kChoices);
}

MicrofacetDistribution microfacet_distribution(const json::Node& node) {
  static constexpr std::array<std::pair<std::string_view, MicrofacetDistribution>, 2> kChoices{{
      {"beckmann", MicrofacetDistribution::beckmann}, {"ggx", MicrofacetDistribution::ggx}}};
  return choose(node, "microfacet distribution", kChoices);
}

MaskingShadowing masking_shadowing(const json::Node& node) {
  static constexpr std::array<std::pair<std::string_view, MaskingShadowing>, 3> kChoices{{
      {"v-cavity", MaskingShadowing::v_cavity},
      {"smith-separable", MaskingShadowing::smith_separable},
      {"smith-height-correlated", MaskingShadowing::smith_height_correlated}}};
  return choose(node, "masking-shadowing term", kChoices);
}

FresnelModel fresnel_model(const json::Node& node) {
  static constexpr std::array<std::pair<std::string_view, FresnelModel>, 3> kChoices{{
      {"schlick", FresnelModel::schlick}, {"dielectric", FresnelModel::dielectric},
      {"conductor", FresnelModel::conductor}}};
  return choose(node, "Fresnel term", kChoices);
}

}  // namespace valgus::scene_values
