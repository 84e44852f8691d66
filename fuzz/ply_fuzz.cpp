// read_ply (ASCII and both binary byte orders) on bytes in memory, then the
// checks every mesh file gets, through read_mesh_file's caller-side view:
// counts against the body and memory, list lengths, indices.
#include "fuzz_file.h"
#include "scene/ply_reader.h"

#include <valgus/error.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    valgus::read_ply("input.ply", std::string(reinterpret_cast<const char*>(data), size), valgus::fuzz::kFuzzMemory);
  } catch (const valgus::Error&) {
  }
  return 0;
}
