#include "gl_shadow_maps.h"

#include <valgus/error.h>

#include <glm/gtc/type_ptr.hpp>

#include <string>

namespace valgus::bench {

namespace {

const char* const kDepthVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
uniform mat4 model;
uniform mat4 view_projection;
void main() { gl_Position = view_projection * (model * vec4(a_position, 1.0)); }
)";
const char* const kDepthFragment = "#version 330 core\nvoid main() {}\n";

}  // namespace

ShadowLayout shadow_layout(const Scene& scene, int size) {
  ShadowLayout layout;
  for (const Light& light : scene.lights) {
    const bool casts = size > 0 && light.shadows;
    layout.first.push_back(casts ? layout.layers : -1);
    layout.count.push_back(casts ? raster::maps_for(light) : 0);
    if (casts) layout.layers += raster::maps_for(light);
  }
  return layout;
}

GlShadowMaps::GlShadowMaps(const Scene& scene, const ShadowLayout& layout, int size) : size_(size) {
  const raster::Box bounds = raster::world_bounds(scene);
  const raster::Box visible = raster::visible_bounds(scene, bounds);
  for (std::size_t i = 0; i < scene.lights.size(); ++i) {
    if (layout.first[i] < 0) continue;
    for (const raster::LightProjection& p : raster::light_projections(scene.lights[i], visible, bounds, size)) {
      view_projection_.push_back(p.view_projection);
      texel_.push_back({p.texel_base, p.texel_per_w});
    }
  }
  glGenTextures(1, &texture_);
  glBindTexture(GL_TEXTURE_2D_ARRAY, texture_);
  glTexImage3D(GL_TEXTURE_2D_ARRAY, 0, GL_DEPTH_COMPONENT32F, size, size, layout.layers, 0, GL_DEPTH_COMPONENT,
               GL_FLOAT, nullptr);
  // Bilinear comparison (a 2 x 2 PCF tap, as valgus weighs each of its
  // nine); outside the map: depth 1, lit, as valgus treats texels off it.
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
  const float border[4] = {1, 1, 1, 1};
  glTexParameterfv(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_BORDER_COLOR, border);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);  // lit where the point's depth <= the map's
  glGenFramebuffers(1, &framebuffer_);
  program_ = link_program(kDepthVertex, kDepthFragment);
  view_projection_location_ = glGetUniformLocation(program_, "view_projection");
  model_location_ = glGetUniformLocation(program_, "model");
  if (glGetError() != GL_NO_ERROR)
    throw Error("OpenGL: " + std::to_string(layout.layers) + " shadow maps of " + std::to_string(size) + " x " +
                std::to_string(size) + " cannot be made (out of memory?)");
}

GlShadowMaps::~GlShadowMaps() {
  glDeleteProgram(program_);
  glDeleteFramebuffers(1, &framebuffer_);
  glDeleteTextures(1, &texture_);
}

void GlShadowMaps::render(const std::function<void(const glm::mat4&, GLint)>& draw) const {
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  glDrawBuffer(GL_NONE);
  glReadBuffer(GL_NONE);
  glViewport(0, 0, size_, size_);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glUseProgram(program_);
  for (std::size_t layer = 0; layer < view_projection_.size(); ++layer) {
    glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, texture_, 0, static_cast<GLint>(layer));
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw Error("OpenGL: the shadow-map framebuffer is incomplete");
    glClear(GL_DEPTH_BUFFER_BIT);
    glUniformMatrix4fv(view_projection_location_, 1, GL_FALSE, glm::value_ptr(view_projection_[layer]));
    draw(view_projection_[layer], model_location_);
  }
}

void GlShadowMaps::bind(int unit) const {
  glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(unit));
  glBindTexture(GL_TEXTURE_2D_ARRAY, texture_);
  glActiveTexture(GL_TEXTURE0);
}

}  // namespace valgus::bench
