#pragma once
// The rasterizer's shadows as `render` and `view` choose them: Embree
// occlusion rays or the rasterizer's own shadow maps (--shadow-method, else
// the scene's "shadow_method"), handed to the Renderer through
// RenderOptions (raster/ never includes trace/). update() before each frame:
// both rebuild only what the scene's changes need (a moving camera refits
// the maps of directional lights only).
#include "raster/shadow_maps.h"
#include "trace/embree_visibility.h"

#include <valgus/scene.h>
#include <valgus/scene_io.h>

#include <memory>
#include <string>

namespace valgus::app {

struct ShadowChoice {
  bool all = false;         // --shadows: every light casts them (else each light's "shadows")
  std::string method;       // "ray" or "map"; empty: the scene's
  int map_size = 0;         // 0: the scene's
  int samples = 16;         // shadow rays per light with a radius or angle
  int threads = 0;
};

struct RasterShadows {
  std::unique_ptr<trace::EmbreeVisibility> rays;
  std::unique_ptr<raster::ShadowMaps> maps;
  const shading::LightVisibility* get() const {
    return rays ? static_cast<const shading::LightVisibility*>(rays.get()) : maps.get();
  }
  // Brings them up to date with `scene`; returns (scene builds, maps rendered).
  std::pair<int, int> update(const Scene& scene) {
    return {rays && rays->update(scene) ? 1 : 0, maps ? maps->update(scene) : 0};
  }
};

// Nothing (both null) when no light casts shadows. Throws valgus::Error when
// the shadow maps would need more than options.memory_limit().
RasterShadows raster_shadows(const ShadowChoice& choice, const Scene& scene, const LoadOptions& options);

}  // namespace valgus::app
