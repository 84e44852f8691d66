// A textured point's maps against each map sampled on its own: the point
// reads maps that share UV set, transform, sizes and sampler through one
// footprint (shading/textured_surface.cpp), and must give exactly what
// sample_texture gives for each map at its own uv and level of detail
// (texture_lod of its transformed derivatives), also when a map between two
// sharing ones differs in size, and when one differs only in its transform.
#include "shading/textured_surface.h"

#include <gtest/gtest.h>

namespace valgus {
namespace {

Texture codes(int w, int h, TextureEncoding encoding, int seed) {
  DecodedImage image;
  image.width = w;
  image.height = h;
  image.channels = 4;
  for (int k = 0; k < w * h * 4; ++k) image.samples.push_back(static_cast<std::uint8_t>((k * 53 + seed * 29) % 256));
  return make_texture(image, encoding, Sampler{}, "codes");
}

glm::vec4 sampled(const Texture& t, const TextureRef& r, const shading::TextureInputs& in) {
  const shading::SurfaceUV& s = in.set[r.texcoord];
  const float lambda = texture_lod(t, transform_texture_derivative(r.transform, s.duv_dx),
                                   transform_texture_derivative(r.transform, s.duv_dy));
  return sample_texture(t, apply_texture_transform(r.transform, s.uv), lambda);
}

TEST(TexturedSurface, SharedFootprintEqualsEachMapSampledAlone) {
  std::vector<Texture> textures;
  textures.push_back(codes(32, 16, TextureEncoding::srgb, 1));    // 0: base colour
  textures.push_back(codes(8, 8, TextureEncoding::linear, 2));    // 1: metallic-roughness, other size
  textures.push_back(codes(32, 16, TextureEncoding::linear, 3));  // 2: occlusion, shares with 0
  textures.push_back(codes(32, 16, TextureEncoding::srgb, 4));    // 3: emissive, other transform
  Material m;
  m.model = ReflectionModel::gltf_pbr;
  m.emission = glm::vec3(1);
  m.metallic = 1;
  m.roughness = 1;
  m.diffuse = glm::vec3(1);
  m.textures[TextureSlot::base_color].index = 0;
  m.textures[TextureSlot::metallic_roughness].index = 1;
  m.textures[TextureSlot::occlusion].index = 2;
  m.textures[TextureSlot::occlusion].scale = 1;
  m.textures[TextureSlot::emissive].index = 3;
  m.textures[TextureSlot::emissive].transform.offset = {0.25f, 0};
  const shading::SurfaceTerms terms = shading::surface_terms(m, glm::vec3(0));
  // ambient term 0: terms.base is the emission alone.
  const shading::TexturedMaterial tm{&terms, glm::vec3(0), &m, &textures};
  for (int k = 0; k < 50; ++k) {
    shading::TextureInputs in;
    in.set[0] = {{0.013f * k - 0.2f, 0.7f - 0.029f * k}, {0.004f * (k % 7), 0.001f}, {0.0005f, 0.006f * (k % 5)}};
    const shading::TexturedPoint p = shading::textured_point(tm, in, {0, 0, 1}, false);
    const glm::vec4 base = sampled(textures[0], m.textures[TextureSlot::base_color], in);
    const glm::vec4 mr = sampled(textures[1], m.textures[TextureSlot::metallic_roughness], in);
    const glm::vec4 emissive = sampled(textures[3], m.textures[TextureSlot::emissive], in);
    EXPECT_EQ(p.terms.k_d, glm::vec3(base)) << k;
    EXPECT_EQ(p.alpha, base.w) << k;
    EXPECT_EQ(p.terms.microfacet.metallic, mr.z) << k;
    EXPECT_EQ(p.terms.microfacet.alpha, mr.y * mr.y) << k;
    EXPECT_EQ(p.terms.base, glm::vec3(emissive)) << k;
  }
  // Occlusion, with an ambient term of 1: base = occlusion + emission.
  const shading::TexturedMaterial lit{&terms, glm::vec3(1), &m, &textures};
  for (int k = 0; k < 50; ++k) {
    shading::TextureInputs in;
    in.set[0] = {{0.017f * k, 0.011f * k}, {0.003f, 0}, {0, 0.002f * (k % 9)}};
    const shading::TexturedPoint p = shading::textured_point(lit, in, {0, 0, 1}, false);
    // glTF: 1 + strength (occlusion - 1), strength 1.
    const float occlusion = 1 + 1 * (sampled(textures[2], m.textures[TextureSlot::occlusion], in).x - 1);
    const glm::vec3 emission(sampled(textures[3], m.textures[TextureSlot::emissive], in));
    EXPECT_EQ(p.terms.base, glm::vec3(occlusion) + emission) << k;
  }
}

}  // namespace
}  // namespace valgus
