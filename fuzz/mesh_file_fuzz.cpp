// read_mesh_file on a file with the extension FUZZ_EXTENSION (one target
// each: .obj, .stl, .gltf): the checks that run before assimp (references,
// memory estimates, check_gltf's validation of buffers, accessors and node
// graphs), assimp itself, then check_mesh. A .gltf input that starts with
// "glTF" is written as .glb, so that one target covers both containers.
#include "fuzz_file.h"
#include "scene/mesh_file.h"

#include <valgus/error.h>

#include <cstring>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string name = std::string("input") + FUZZ_EXTENSION;
  if (name == "input.gltf" && size >= 4 && std::memcmp(data, "glTF", 4) == 0) name = "input.glb";
  const std::string path = valgus::fuzz::write_input(data, size, name);
  valgus::LoadOptions options;
  options.max_memory = valgus::fuzz::kFuzzMemory;
  try {
    valgus::read_mesh_file(path, options);
  } catch (const valgus::Error&) {
    // Refusing is the expected outcome for most inputs; crashing is not.
  }
  return 0;
}
