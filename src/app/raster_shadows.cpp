#include "app/raster_shadows.h"

#include "io/input_file.h"

#include <valgus/error.h>

namespace valgus::app {

RasterShadows raster_shadows(const ShadowChoice& choice, const Scene& scene, const LoadOptions& options) {
  bool any = choice.all;
  for (const Light& l : scene.lights) any |= l.shadows;
  RasterShadows shadows;
  if (!any) return shadows;
  const bool map = choice.method.empty() ? scene.shadow_method == ShadowMethod::map : choice.method == "map";
  const int size = choice.map_size ? choice.map_size : scene.shadow_map_size;
  if (map) {
    // Float depths: 4 bytes a texel, each map held for the whole frame.
    const int count = raster::shadow_map_count(scene.lights, choice.all);
    const double bytes = 4.0 * size * size * count;
    if (bytes > static_cast<double>(options.memory_limit()))
      throw Error("--shadow-map-size: " + std::to_string(count) + " shadow maps of " + std::to_string(size) + " x " +
                  std::to_string(size) + " need about " + format_bytes(static_cast<std::uint64_t>(bytes)) +
                  ", more than the memory limit of " + format_bytes(options.memory_limit()) + " (--max-memory)");
    shadows.maps = std::make_unique<raster::ShadowMaps>(choice.all, size, choice.threads);
  } else {
    shadows.rays = std::make_unique<trace::EmbreeVisibility>(choice.all, choice.samples);
  }
  return shadows;
}

}  // namespace valgus::app
