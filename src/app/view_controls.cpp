// The viewer's camera moves and overrides (view_controls.h).
#include "app/view_controls.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace valgus::app {
namespace {

glm::vec3 rotated(const glm::vec3& v, float degrees, const glm::vec3& axis) {
  return glm::mat3(glm::rotate(glm::mat4(1.0f), glm::radians(degrees), glm::normalize(axis))) * v;
}

}  // namespace

Camera orbit(const Camera& camera, float yaw_deg, float pitch_deg) {
  Camera c = camera;
  const glm::vec3 up = glm::normalize(camera.up);
  glm::vec3 offset = rotated(camera.eye - camera.target, yaw_deg, up);
  // Pitch: the angle from up to the offset is what looking down or up
  // changes; clamp it so that the view direction never reaches up.
  const float distance = glm::length(offset);
  const float from_up = glm::degrees(std::acos(std::clamp(glm::dot(offset / distance, up), -1.0f, 1.0f)));
  const float wanted = std::clamp(from_up - pitch_deg, 1.0f, 179.0f);
  const glm::vec3 right = glm::cross(up, offset);  // the eye moves up by turning about -right
  if (glm::length(right) > 0) offset = rotated(offset, wanted - from_up, right);
  c.eye = camera.target + offset;
  return c;
}

Camera pan(const Camera& camera, float right, float up) {
  const glm::vec3 view = camera.target - camera.eye;
  const glm::vec3 r = glm::normalize(glm::cross(view, camera.up));
  const glm::vec3 u = glm::normalize(glm::cross(r, view));
  const float height = 2 * glm::length(view) * std::tan(glm::radians(camera.fov_y_deg) / 2);
  const glm::vec3 move = height * (right * r + up * u);
  Camera c = camera;
  c.eye += move;
  c.target += move;
  return c;
}

Camera zoom(const Camera& camera, float factor) {
  Camera c = camera;
  c.eye = camera.target + (camera.eye - camera.target) * std::max(factor, 1e-4f);
  return c;
}

std::optional<ShadingMode> next_shading(std::optional<ShadingMode> mode) {
  if (!mode) return ShadingMode::flat;
  if (*mode == ShadingMode::flat) return ShadingMode::gouraud;
  if (*mode == ShadingMode::gouraud) return ShadingMode::phong;
  return std::nullopt;
}

std::optional<ReflectionModel> next_model(std::optional<ReflectionModel> model) {
  if (!model) return ReflectionModel::phong;
  if (*model == ReflectionModel::phong) return ReflectionModel::blinn_phong;
  return std::nullopt;
}

std::optional<bool> next_outlines(std::optional<bool> outlines) {
  if (!outlines) return true;
  if (*outlines) return false;
  return std::nullopt;
}

int next_pass_spp(int shown, int most) { return shown <= 0 ? 1 : std::min(shown * 4, most); }

ViewScene::ViewScene(Scene file)
    : shown_(std::move(file)),
      file_camera_(shown_.camera),
      file_objects_(shown_.objects),
      file_materials_(shown_.materials),
      file_lights_(shown_.lights) {}

void ViewScene::apply(const ViewSettings& settings) {
  shown_.objects = file_objects_;
  if (settings.shading)
    for (Object& o : shown_.objects) o.shading = *settings.shading;
  if (settings.outlines) {
    for (Object& o : shown_.objects) {
      o.outline.enabled = *settings.outlines;
      // The outline pass needs the mesh's edges: built once, kept.
      Mesh& mesh = shown_.meshes[o.mesh];
      if (o.outline.enabled && mesh.edges.empty()) compute_edge_adjacency(mesh);
    }
  }
  shown_.materials = file_materials_;
  if (settings.model)
    for (Material& m : shown_.materials) m.model = *settings.model;
  shown_.lights.clear();
  for (std::size_t i = 0; i < file_lights_.size(); ++i) {
    if (i >= settings.light_off.size() || !settings.light_off[i]) shown_.lights.push_back(file_lights_[i]);
  }
}

std::string shading_name(ShadingMode mode) {
  return mode == ShadingMode::flat ? "flat" : mode == ShadingMode::gouraud ? "gouraud" : "phong";
}

std::string model_name(ReflectionModel model) { return model == ReflectionModel::phong ? "phong" : "blinn-phong"; }

}  // namespace valgus::app
