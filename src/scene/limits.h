#pragma once
// The limits on what a scene or model file may ask for, checked before the
// memory is allocated (docs/robustness.md lists them with their reasons).
#include <cstddef>

namespace valgus::limits {

// Every pixel loops over the lights; far beyond any real scene.
inline constexpr std::size_t kMaxLights = 1024;
inline constexpr std::size_t kMaxMaterials = 65536;
// JSON nesting (scene files, glTF): real files use under 20 levels; a deeper
// document would reach recursive code (tree copies, assimp's glTF reader).
inline constexpr std::size_t kMaxJsonDepth = 256;

}  // namespace valgus::limits
