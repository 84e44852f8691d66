// parse_scene on arbitrary text: the depth scan, the duplicate-key checker,
// nlohmann's parser and every key's validation. Mesh files it names are
// looked up in a folder that does not exist (the mesh loaders have targets
// of their own).
#include "fuzz_file.h"

#include <valgus/error.h>
#include <valgus/scene_io.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  valgus::LoadOptions options;
  options.max_memory = valgus::fuzz::kFuzzMemory;
  try {
    valgus::parse_scene(std::string(reinterpret_cast<const char*>(data), size), "/nonexistent-valgus-fuzz/scene.json",
                        options);
  } catch (const valgus::Error&) {
  }
  return 0;
}
