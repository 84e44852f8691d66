#pragma once
// Scene-file values shared by the parsers: colours, directions, enumerations.
#include "scene/json_node.h"

#include <valgus/mesh.h>
#include <valgus/scene.h>

#include <glm/glm.hpp>

namespace valgus::scene_values {

// Shortest text that reads back as the same float: 0.1, not 0.100000001.
std::string format(float value);

glm::vec3 color(const json::Node& node);      // 3 numbers, each >= 0
glm::vec3 direction(const json::Node& node);  // 3 numbers, not all 0; returned unit length
float non_negative(const json::Node& node);
// A number in [lo, hi], or (lo, hi) when `open`.
float in_range(const json::Node& node, float lo, float hi, bool open);

ShadingMode shading_mode(const json::Node& node);           // "flat" | "gouraud" | "phong"
NormalWeighting normal_weighting(const json::Node& node);   // "unit" | "area" | "angle"
ShadowMethod shadow_method(const json::Node& node);         // "ray" | "map"
// "phong" | "blinn-phong" | "cook-torrance-1982" | "cook-torrance" | "gltf-pbr"
ReflectionModel reflection_model(const json::Node& node);
MicrofacetDistribution microfacet_distribution(const json::Node& node);  // "beckmann" | "ggx"
// "v-cavity" | "smith-separable" | "smith-height-correlated"
MaskingShadowing masking_shadowing(const json::Node& node);
FresnelModel fresnel_model(const json::Node& node);  // "schlick" | "dielectric" | "conductor"

}  // namespace valgus::scene_values
