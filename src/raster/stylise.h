#pragma once
// Screen-space styles applied after a tile is shaded (docs/npr.md): contour
// lines of map materials and the art styles (hatching, halftone), which need
// each pixel's world position and its change to the next pixel. Both come
// from the entry's own barycentric planes evaluated one pixel right and one
// down, so the derivative is exact for the triangle's plane (no neighbour
// needed, no seams at tile borders).
#include "raster/contour_labels.h"
#include "raster/frame.h"
#include "raster/tile_interpolate.h"
#include "shading/halftone.h"
#include "shading/map_shading.h"
#include "shading/tonal_art_map.h"
#include "shading/toon.h"

#include <cmath>

namespace valgus::raster {

// Hatching coordinates: the world position projected along the axis the
// triangle's normal is closest to (one plane per triangle, so strokes stick
// to the surface), in texture repeats.
inline glm::vec2 hatch_uv(const glm::vec3& p, int axis, float scale) {
  return axis == 0 ? glm::vec2(p.z, p.y) * scale : axis == 1 ? glm::vec2(p.x, p.z) * scale : glm::vec2(p.x, p.y) * scale;
}

template <typename Pixels>
void stylise_tile(const Frame& frame, const TileBuffers& buf, const TileRect& rect, Pixels& out) {
  for (int y = rect.y0; y < rect.y1; ++y)
    for (int x = rect.x0; x < rect.x1; ++x) {
      const std::uint32_t id = buf.id[(y - rect.y0) * kTileSize + (x - rect.x0)];
      if (id == TileBuffers::kEmpty) continue;
      const TileEntry& e = buf.entries[id];
      const NprStyle* style = frame.materials[e.material].npr;
      if (!style) continue;
      const bool contours = style->model == NprModel::map && style->map.contour_interval > 0;
      if (!contours && style->art.style == ArtStyle::none) continue;
      const int dx = x - rect.x0, dy = y - rect.y0;
      const glm::vec3 p = interpolate(frame.world_position, e.vertex, barycentrics(e, dx, dy));
      const glm::vec3 p_x = interpolate(frame.world_position, e.vertex, barycentrics(e, dx + 1, dy));
      const glm::vec3 p_y = interpolate(frame.world_position, e.vertex, barycentrics(e, dx, dy + 1));
      glm::vec3 c = out.get(x, y);
      const ArtParams& art = style->art;
      // The art styles turn a shaded colour into ink on paper.
      auto draw_art = [&](const glm::vec3& shaded) {
        if (art.style == ArtStyle::none) return shaded;
        const float darkness = 1.0f - std::clamp(shading::luminance(shaded), 0.0f, 1.0f);
        float ink;
        if (art.style == ArtStyle::halftone) {
          ink = shading::halftone_coverage(darkness, float(x), float(y), art.cell_px);
        } else {
          const glm::vec3 n = glm::abs(glm::cross(frame.world_position[e.vertex[1]] - frame.world_position[e.vertex[0]],
                                                  frame.world_position[e.vertex[2]] - frame.world_position[e.vertex[0]]));
          const int axis = n.x >= n.y && n.x >= n.z ? 0 : n.y >= n.z ? 1 : 2;
          const glm::vec2 uv = hatch_uv(p, axis, art.scale);
          // Texels of the finest level per pixel; the level whose texels
          // are a pixel keeps strokes a pixel wide.
          const float rho = float(shading::TonalArtMap::kFinestSize) *
                            std::max(glm::length(hatch_uv(p_x, axis, art.scale) - uv),
                                     glm::length(hatch_uv(p_y, axis, art.scale) - uv));
          const int level = std::clamp(int(std::lround(std::log2(std::max(rho, 1.0f)))), 0,
                                       shading::TonalArtMap::kLevels - 1);
          ink = shading::TonalArtMap::shared().coverage(darkness, uv.x, uv.y, level);
        }
        return glm::mix(art.paper, art.ink, ink);
      };
      if (contours) {
        const glm::vec2 gradient(p_x.y - p.y, p_y.y - p.y);
        // Labels need the colour without contour lines for the gap in the line.
        if (frame.contour_labels && style->map.labels && style->map.index_every > 0)
          frame.contour_labels->store(x, y, e.material, p.y, gradient, draw_art(c));
        c = glm::mix(c, style->map.contour_color, shading::contour_coverage(style->map, p.y, glm::length(gradient)));
      }
      out.put(x, y, draw_art(c));
    }
}

}  // namespace valgus::raster
