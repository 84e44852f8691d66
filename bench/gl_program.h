#pragma once
// The GLSL programs that evaluate valgus' illumination formula (issue 2):
//   I = k_a A + E + sum_i f_att,i spot_i L_i (k_d max(n.l_i, 0) + k_s spec_i)
// One program per (shading mode, reflection model, sidedness), with the scene's
// light count and light types compiled in as constants, so that llvmpipe's JIT
// specialises as much as valgus does at compile time (a fair, strong reference).
#include "gl_api.h"

#include <valgus/scene.h>

#include <glm/glm.hpp>

#include <compare>
#include <string>
#include <vector>

namespace valgus::bench {

// Vertex attribute slots shared by every program.
enum Attribute : GLuint {
  a_position = 0,  // object space
  a_normal = 1,    // object space; for flat shading the triangle's geometric normal
  a_centroid = 2,  // flat shading only: the triangle's centroid, object space
};

// Which lights have shadow maps, and where in the depth-texture array
// (bench/gl_shadow_maps.h): first[i] the first layer of light i (-1: none),
// count[i] 1 or 6 (a cube, in OpenGL's face order).
struct ShadowLayout {
  std::vector<int> first, count;
  int layers = 0;
};

// Compiles and links a vertex and a fragment shader; throws valgus::Error
// with the compiler's log if GLSL does not compile or link.
GLuint link_program(const std::string& vertex, const std::string& fragment);

struct ProgramKey {
  ShadingMode shading = ShadingMode::gouraud;
  ReflectionModel model = ReflectionModel::phong;
  bool double_sided = false;
  auto operator<=>(const ProgramKey&) const = default;
};

class Program {
 public:
  // Throws valgus::Error with the compiler's log if GLSL does not compile.
  Program(const ProgramKey& key, const std::vector<Light>& lights, const ShadowLayout& shadows);
  ~Program();
  Program(const Program&) = delete;
  Program& operator=(const Program&) = delete;

  void use() const { glUseProgram(id_); }
  // The following expect use() first.
  void set_scene(const Scene& scene, const glm::mat4& view_projection) const;
  void set_object(const glm::mat4& model) const;
  void set_material(const Material& material) const;
  // Layer k's view-projection and texel width (texel_base, texel_per_w),
  // the maps' size, and the texture unit the depth array is bound to.
  void set_shadow_maps(const std::vector<glm::mat4>& view_projection, const std::vector<glm::vec2>& texel, int size,
                       int unit) const;

 private:
  GLint location(const char* name) const;

  bool flat_;
  GLuint id_ = 0;
  GLint view_projection_, model_, normal_matrix_, eye_, ambient_;
  GLint k_a_, k_d_, k_s_, shininess_, emission_;
  GLint light_color_, light_position_, light_direction_, light_attenuation_, light_exponent_, light_cos_cutoff_;
  GLint shadow_maps_, map_view_projection_, map_texel_, map_size_;
};

}  // namespace valgus::bench
