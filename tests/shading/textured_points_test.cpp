// Many textured points at once (shading::textured_points: maps sampled in
// lanes, the gltf-pbr combination in lanes) against textured_point, the
// scalar reference, point by point and bit for bit, over random UVs,
// derivatives, tangents (some unusable: along the normal), COLOR_0, back
// faces and materials with every map, with maps missing, with a map the
// lanes cannot read (a non-power-of-two size), with a shared footprint broken
// by a transform, and for a non-gltf model (whose whole terms are returned).
#include "shading/textured_surface.h"

#include "texture/sample_lanes.h"

#include <gtest/gtest.h>

#include <random>

namespace valgus {
namespace {

Texture random_codes(int w, int h, TextureEncoding encoding, std::mt19937& rng) {
  DecodedImage image;
  image.width = w, image.height = h, image.channels = 4;
  image.samples.resize(std::size_t(w) * h * 4);
  for (auto& c : image.samples) c = static_cast<std::uint8_t>(rng() & 0xff);
  return make_texture(image, encoding, Sampler{}, "random");
}

struct Case {
  const char* name;
  ReflectionModel model;
  bool normal_map, metallic_roughness, odd_size_occlusion, moved_emissive;
};

void check(const Case& c) {
  std::mt19937 rng(99);
  std::vector<Texture> textures;
  textures.push_back(random_codes(64, 32, TextureEncoding::srgb, rng));    // base colour
  textures.push_back(random_codes(64, 32, TextureEncoding::linear, rng));  // metallic-roughness
  textures.push_back(random_codes(64, 32, TextureEncoding::linear, rng));  // normal
  textures.push_back(c.odd_size_occlusion ? random_codes(48, 20, TextureEncoding::linear, rng)
                                          : random_codes(64, 32, TextureEncoding::linear, rng));  // occlusion
  textures.push_back(random_codes(64, 32, TextureEncoding::srgb, rng));    // emissive
  Material m;
  m.model = c.model;
  m.emission = {0.9f, 0.5f, 0.25f};
  m.metallic = 0.8f, m.roughness = 0.7f, m.alpha = 0.6f;
  m.diffuse = glm::vec3(0.7f, 0.8f, 0.9f);
  m.textures[TextureSlot::base_color].index = 0;
  if (c.metallic_roughness) m.textures[TextureSlot::metallic_roughness].index = 1;
  if (c.normal_map) m.textures[TextureSlot::normal] = {2, 0, 0.8f, {}};
  m.textures[TextureSlot::occlusion] = {3, 0, 0.6f, {}};
  m.textures[TextureSlot::emissive].index = 4;
  if (c.moved_emissive) m.textures[TextureSlot::emissive].transform = {{0.1f, 0.3f}, 0.4f, {2, 1}};
  const glm::vec3 ambient(0.1f, 0.2f, 0.3f);
  const shading::SurfaceTerms terms = shading::surface_terms(m, ambient);
  const shading::TexturedMaterial tm{&terms, m.ambient * ambient, &m, &textures};

  std::uniform_real_distribution<float> u(-1.0f, 2.0f), unit(0.0f, 1.0f), sym(-1.0f, 1.0f);
  const int count = 77;
  std::vector<shading::TextureInputs> in(static_cast<std::size_t>(count));
  std::vector<glm::vec3> n(static_cast<std::size_t>(count));
  bool back[count];
  for (int i = 0; i < count; ++i) {
    n[i] = glm::normalize(glm::vec3(sym(rng), sym(rng), sym(rng)) + glm::vec3(0, 0, 0.1f));
    const float scale = std::exp2(unit(rng) * 10 - 8);
    in[i].set[0] = {{u(rng), u(rng)}, {scale * sym(rng), scale * sym(rng)}, {scale * sym(rng), scale * sym(rng)}};
    in[i].vertex_color = {unit(rng), unit(rng), unit(rng), unit(rng)};
    in[i].tangent = i % 9 == 0 ? glm::vec4(2.0f * n[i], 1) : glm::vec4(sym(rng), sym(rng), sym(rng), i % 2 ? 1 : -1);
    back[i] = i % 3 == 0;
  }
  const std::size_t stride = round_up_lanes(count);
  std::vector<float> a[12];
  for (auto& v : a) v.assign(stride, -7.0f);
  std::vector<shading::SurfaceTerms> out_terms(stride);
  shading::textured_points(tm, {in.data(), n.data(), back, count},
                           {a[0].data(), a[1].data(), a[2].data(), a[3].data(),
                            {a[4].data(), a[5].data(), a[6].data(), a[7].data(), a[8].data(), a[9].data(),
                             a[10].data(), a[11].data()},
                            out_terms.data()});
  for (int i = 0; i < count; ++i) {
    const shading::TexturedPoint p = shading::textured_point(tm, in[i], n[i], back[i]);
    EXPECT_EQ(a[0][i], p.n.x) << c.name << " " << i;
    EXPECT_EQ(a[1][i], p.n.y) << c.name << " " << i;
    EXPECT_EQ(a[2][i], p.n.z) << c.name << " " << i;
    EXPECT_EQ(a[3][i], p.alpha) << c.name << " " << i;
    if (c.model != ReflectionModel::gltf_pbr) {
      EXPECT_EQ(out_terms[i].k_d, p.terms.k_d) << c.name << " " << i;
      EXPECT_EQ(out_terms[i].base, p.terms.base) << c.name << " " << i;
      continue;
    }
    const shading::MicrofacetTerms& f = p.terms.microfacet;
    const float want[8] = {f.base_color.x, f.base_color.y, f.base_color.z, f.metallic, f.alpha,
                           p.terms.base.x, p.terms.base.y, p.terms.base.z};
    for (int k = 0; k < 8; ++k) EXPECT_EQ(a[4 + k][i], want[k]) << c.name << " " << i << " field " << k;
  }
}

TEST(TexturedPoints, SameBitsAsTexturedPointForEachPoint) {
  const Case cases[] = {
      {"all maps", ReflectionModel::gltf_pbr, true, true, false, false},
      {"no normal map", ReflectionModel::gltf_pbr, false, true, false, false},
      {"no metallic-roughness", ReflectionModel::gltf_pbr, true, false, false, false},
      {"odd-size occlusion (scalar)", ReflectionModel::gltf_pbr, true, true, true, false},
      {"moved emissive", ReflectionModel::gltf_pbr, true, true, false, true},
      {"phong", ReflectionModel::phong, true, false, false, false},
  };
  for (const Case& c : cases) check(c);
}

}  // namespace
}  // namespace valgus
