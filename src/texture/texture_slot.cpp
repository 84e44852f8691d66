#include <valgus/texture.h>

namespace valgus {

const char* texture_slot_name(TextureSlot slot) {
  switch (slot) {
    case TextureSlot::base_color: return "baseColor";
    case TextureSlot::metallic_roughness: return "metallicRoughness";
    case TextureSlot::normal: return "normal";
    case TextureSlot::occlusion: return "occlusion";
    case TextureSlot::emissive: return "emissive";
    case TextureSlot::specular: return "specular";
    case TextureSlot::count: break;
  }
  return "unknown";
}

}  // namespace valgus
