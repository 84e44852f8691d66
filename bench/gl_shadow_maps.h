#pragma once
// Shadow maps on the GL reference, made as valgus's `--shadow-method map`
// makes them (src/raster/shadow_maps.h) so that llvmpipe does the same work:
// the same projections (raster::light_projections: a directional light's
// map fitted to the view, a narrow spot's perspective, a cube of six for a
// point light), the same size, each a depth-only pass of every object into
// one layer of a GL_DEPTH_COMPONENT32F texture array, back faces culled
// unless double-sided; the lighting programs read them through
// sampler2DArrayShadow (bench/gl_program.cpp, shadow_visibility).
#include "gl_api.h"
#include "gl_program.h"

#include "raster/light_projection.h"

#include <valgus/scene.h>

#include <glm/glm.hpp>

#include <functional>
#include <vector>

namespace valgus::bench {

// The lights with "shadows": true get maps; none if size is 0.
ShadowLayout shadow_layout(const Scene& scene, int size);

class GlShadowMaps {
 public:
  // Needs a current context; throws valgus::Error if the texture or its
  // framebuffer cannot be made.
  GlShadowMaps(const Scene& scene, const ShadowLayout& layout, int size);
  ~GlShadowMaps();
  GlShadowMaps(const GlShadowMaps&) = delete;
  GlShadowMaps& operator=(const GlShadowMaps&) = delete;

  // Renders every layer: draw(view_projection, model_location) must draw
  // every object with the depth program current.
  void render(const std::function<void(const glm::mat4&, GLint)>& draw) const;
  // Binds the array to texture unit `unit` with depth comparison on.
  void bind(int unit) const;

  const std::vector<glm::mat4>& view_projections() const { return view_projection_; }
  const std::vector<glm::vec2>& texels() const { return texel_; }
  int size() const { return size_; }

 private:
  int size_;
  std::vector<glm::mat4> view_projection_;
  std::vector<glm::vec2> texel_;
  GLuint texture_ = 0, framebuffer_ = 0, program_ = 0;
  GLint view_projection_location_ = -1, model_location_ = -1;
};

}  // namespace valgus::bench
