#pragma once
// What `valgus view` lets the user change, kept apart from the window so
// that it can be tested without one: the orbit camera (orbit, pan, zoom
// about the target), and overrides of the file's shading modes, reflection
// models and lights (docs/view.md).
#include <valgus/scene.h>

#include <optional>
#include <string>
#include <vector>

namespace valgus::app {

// Turns the eye about the target: `yaw_deg` right-handed about the camera's
// up vector, `pitch_deg` upwards (towards up), the angle between the view
// direction and up kept within [1, 179] degrees so the view never flips.
Camera orbit(const Camera& camera, float yaw_deg, float pitch_deg);
// Moves eye and target together along the image's right and up directions,
// by fractions of the view's height at the target's distance (a drag of the
// whole window height pans by one window height there).
Camera pan(const Camera& camera, float right, float up);
// Distance from eye to target times `factor` (> 0), at least 1e-4 of it.
Camera zoom(const Camera& camera, float factor);

// The user's overrides of the scene file; nullopt keeps the file's choice.
struct ViewSettings {
  std::optional<ShadingMode> shading;
  std::optional<ReflectionModel> model;
  std::vector<bool> light_off;  // by index into the file's lights; missing: on
  // Outlines of every object on (each object's own style, else the default
  // one) or off.
  std::optional<bool> outlines;
};

// file -> flat -> gouraud -> phong -> file.
std::optional<ShadingMode> next_shading(std::optional<ShadingMode> mode);
// file -> phong -> blinn-phong -> file.
std::optional<ReflectionModel> next_model(std::optional<ReflectionModel> model);
// file -> on -> off -> file.
std::optional<bool> next_outlines(std::optional<bool> outlines);

// Samples per pixel of the next progressive pass of the ray tracer after a
// pass of `shown` (0: none yet): 1, 4, 16, ... times 4, ending at `most`.
int next_pass_spp(int shown, int most);

// The scene as loaded, and the one shown: the shown scene shares nothing
// big with a copy (the meshes are moved in once); apply() rebuilds only the
// small parts the settings change.
class ViewScene {
 public:
  explicit ViewScene(Scene file);

  const Scene& shown() const { return shown_; }
  const Camera& file_camera() const { return file_camera_; }
  std::size_t light_count() const { return file_lights_.size(); }

  void apply(const ViewSettings& settings);
  void set_camera(const Camera& camera) { shown_.camera = camera; }
  void set_size(int width, int height) {
    shown_.width = width;
    shown_.height = height;
  }

 private:
  Scene shown_;
  Camera file_camera_;
  std::vector<Object> file_objects_;
  std::vector<Material> file_materials_;
  std::vector<Light> file_lights_;
};

// "flat", "blinn-phong", ...: the names the scene file uses.
std::string shading_name(ShadingMode mode);
std::string model_name(ReflectionModel model);

}  // namespace valgus::app
