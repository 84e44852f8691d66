#pragma once
// Reading scenes: the project's JSON scene file (docs/scene-format.md) and
// mesh files through assimp (glTF 2.0, OBJ+MTL, PLY, STL, ...).
#include <valgus/mesh.h>
#include <valgus/scene.h>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace valgus {

// What loading may do with files it did not choose itself (docs/robustness.md).
struct LoadOptions {
  // A glTF uri, an OBJ mtllib or a texture path that leaves the model's
  // folder (absolute, "../", percent-encoded, or a symlink out) is an error
  // unless this is set (--allow-outside-paths).
  bool allow_outside_paths = false;
  // Loading stops with an error naming what is too big when a file's
  // estimated memory exceeds this many bytes (--max-memory); 0 means
  // default_max_memory().
  std::uint64_t max_memory = 0;

  std::uint64_t memory_limit() const;

  // Computed vertex normals (for meshes whose file has none) stay hard at
  // edges sharper than this many degrees (--crease; an object's "crease"
  // key overrides it). 180: smooth everywhere, 0: flat faces.
  double crease_deg = kDefaultCreaseDeg;
  static constexpr double kDefaultCreaseDeg = 40;
};

// Half of the machine's physical memory: a bigger load would push the
// machine into swap (or the OOM killer) before any error could be printed.
std::uint64_t default_max_memory();

// Parses a JSON scene file; mesh paths are relative to the file.
// Throws valgus::Error with the file and JSON key (or line/column) at fault.
Scene load_scene(const std::string& path, const LoadOptions& options = {});

// Same, from text already in memory; `origin` names it in errors and its
// directory resolves mesh paths.
Scene parse_scene(const std::string& json_text, const std::string& origin, const LoadOptions& options = {});

// How a model file without a scene is viewed (docs/scene-format.md, "Model
// files"), and the command line's camera overrides for any scene.
struct ModelView {
  int width = 800, height = 600;  // the image, whose aspect the framing fits
  std::optional<int> camera;      // --camera N: the file's N-th camera (0-based)
  // --orbit AZ,EL: the default view turned to azimuth AZ (degrees about +Y,
  // 0 = looking from +Z, positive towards +X) and elevation EL above the
  // model's centre; also chosen over a camera of the file.
  std::optional<glm::vec2> orbit;
  std::optional<glm::vec3> eye, target, up;  // --eye --target --up
  std::optional<float> fov_y_deg;            // --fov
};

// The default view of a model: a three-quarter view from above.
inline constexpr float kModelAzimuthDeg = 35, kModelElevationDeg = 25;

// Builds a scene around one mesh file: its materials; its lights, or else a
// key, fill and rim light that follow the camera; the file's first (or N-th)
// glTF camera, or else the default view fitting the model's bounding sphere
// into the image for its aspect ratio; then the overrides of `view`.
Scene load_model_scene(const std::string& path, const LoadOptions& options = {}, const ModelView& view = {});

// The overrides of `view` (eye, target, up, fov) applied to a camera.
void apply_camera_overrides(Camera& camera, const ModelView& view);

// True for extensions valgus renders directly (gltf, glb, obj, ply, stl).
bool is_model_file(const std::string& path);

}  // namespace valgus
