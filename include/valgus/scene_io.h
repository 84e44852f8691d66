#pragma once
// Reading scenes: the project's JSON scene file (docs/scene-format.md) and
// mesh files through assimp (glTF 2.0, OBJ+MTL, PLY, STL, ...).
#include <valgus/mesh.h>
#include <valgus/scene.h>

#include <cstdint>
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

// Builds a scene around one mesh file: its materials and lights when it has
// them (else a head light), a camera framing its bounds.
Scene load_model_scene(const std::string& path, const LoadOptions& options = {});

// True for extensions valgus renders directly (gltf, glb, obj, ply, stl).
bool is_model_file(const std::string& path);

}  // namespace valgus
