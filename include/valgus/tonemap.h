#pragma once
// Display of HDR values (docs/shading.md, "Output of HDR values"): exposure
// then a tone-mapping operator, applied to linear sRGB before encoding.
#include <valgus/image.h>

#include <glm/glm.hpp>

#include <string>

namespace valgus {

enum class Tonemap {
  none,             // clamp at encoding, as before
  aces,             // ACES filmic, Stephen Hill's fit of the RRT + ODT (as the Khronos Sample Viewer's "ACES Hill")
  agx,              // AgX (Troy Sobotka), Benjamin Wrensch's polynomial fit, no look
  khronos_neutral,  // Khronos PBR Neutral (2024)
};

// "none" | "aces" | "agx" | "khronos-neutral"; throws valgus::Error listing them.
Tonemap tonemap_by_name(const std::string& name);

// One linear colour, multiplied by 2^exposure_ev, then mapped; linear out.
glm::vec3 tonemap(const glm::vec3& linear, Tonemap op, float exposure_ev);
void tonemap_image(Image& image, Tonemap op, float exposure_ev);

}  // namespace valgus
