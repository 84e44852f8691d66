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
ReflectionModel reflection_model(const json::Node& node);   // "phong" | "blinn-phong"

}  // namespace valgus::scene_values
