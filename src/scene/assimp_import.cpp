#include "scene/assimp_import.h"

#include "geometry/weld.h"
#include "scene/file_access.h"
#include "scene/spot_cone.h"
#include "scene/texture_files.h"

#include <valgus/error.h>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace valgus {
namespace {

glm::dmat4 to_glm(const aiMatrix4x4& m) {
  // assimp stores rows (a1 a2 a3 a4 is the first row); glm stores columns.
  return glm::transpose(glm::dmat4(m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4,
                                   m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3, m.d4));
}

glm::dmat4 world_transform(const aiNode* node) {
  glm::dmat4 m(1.0);
  for (; node; node = node->mParent) m = to_glm(node->mTransformation) * m;
  return m;
}

bool finite_non_negative(const glm::vec3& v) {
  // NaN fails every comparison, infinity fails the finiteness check.
  return v.x >= 0 && v.y >= 0 && v.z >= 0 && std::isfinite(v.x + v.y + v.z);
}

std::string one_line(std::string s) {
  std::replace(s.begin(), s.end(), '\n', ' ');
  while (!s.empty() && (s.back() == ' ' || s.back() == '\r')) s.pop_back();
  return s;
}

glm::vec3 color_or(const aiMaterial& m, const char* key, unsigned type, unsigned index, glm::vec3 fallback) {
  aiColor4D c;
  if (m.Get(key, type, index, c) != AI_SUCCESS) return fallback;
  return {c.r, c.g, c.b};
}

class Flattener {
 public:
  Flattener(const aiScene& scene, const std::string& path, const AssimpOptions& options)
      : scene_(scene), path_(path), options_(options), texture_budget_(options.load, options.geometry_bytes) {}

  MeshFile run() {
    add_node(*scene_.mRootNode, glm::dmat4(1.0));
    finish_attributes();
    check_texcoords();
    if (missing_normals_) {
      out_.mesh.normals.clear();
      // Without normals (nor UVs or colours) nothing distinguishes the
      // copies of a corner that assimp makes where materials meet: join them
      // again. With UVs the copies at UV seams must stay apart (scene_mesh
      // computes their normals over the faces at each position).
      if (out_.mesh.uv0.empty() && out_.mesh.uv1.empty() && out_.mesh.colors.empty()) {
        weld_identical_positions(out_.mesh);
      }
    }
    const auto& tm = out_.mesh.triangle_material;
    if (std::all_of(tm.begin(), tm.end(), [](std::uint32_t m) { return m == kNoFileMaterial; })) {
      out_.mesh.triangle_material.clear();
      out_.materials.clear();
    }
    for (unsigned i = 0; i < scene_.mNumLights; ++i) add_light(*scene_.mLights[i], i);
    if (std::all_of(out_.material_textures.begin(), out_.material_textures.end(), [](const MaterialTextures& m) {
          return std::none_of(m.slots.begin(), m.slots.end(), [](const TextureRef& r) { return r.present(); });
        })) {
      out_.material_textures.clear();
    }
    out_.textures = options_.gltf_textures ? std::move(options_.gltf_textures->textures) : mtl_textures_.take();
    for (unsigned i = 0; i < scene_.mNumCameras; ++i) add_camera(*scene_.mCameras[i]);
    return std::move(out_);
  }

 private:
  void add_node(const aiNode& node, const glm::dmat4& parent) {
    const glm::dmat4 world = parent * to_glm(node.mTransformation);
    const glm::dmat3 linear(world);
    const glm::dmat3 normal_matrix = glm::transpose(glm::inverse(linear));
    // A mirroring transform turns counter-clockwise faces clockwise.
    const bool mirrored = glm::determinant(linear) < 0;
    Mesh& out = out_.mesh;
    for (unsigned k = 0; k < node.mNumMeshes; ++k) {
      const aiMesh& mesh = *scene_.mMeshes[node.mMeshes[k]];
      if (!(mesh.mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;  // points or lines only
      const auto base = static_cast<std::uint32_t>(out.positions.size());
      for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
        const aiVector3D& p = mesh.mVertices[v];
        out.positions.emplace_back(world * glm::dvec4(p.x, p.y, p.z, 1.0));
        if (mesh.HasNormals()) {
          const aiVector3D& n = mesh.mNormals[v];
          out.normals.emplace_back(glm::normalize(normal_matrix * glm::dvec3(n.x, n.y, n.z)));
        } else {
          out.normals.emplace_back(0.0f);
        }
      }
      missing_normals_ = missing_normals_ || !mesh.HasNormals();
      add_vertex_attributes(mesh, glm::mat3(linear), mirrored);
      const std::uint32_t material = file_material(mesh.mMaterialIndex);
      for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
        const aiFace& face = mesh.mFaces[f];
        if (face.mNumIndices != 3) continue;  // points and lines draw nothing
        glm::uvec3 t(base + face.mIndices[0], base + face.mIndices[1], base + face.mIndices[2]);
        if (mirrored) std::swap(t[1], t[2]);
        out.triangles.push_back(t);
        out.triangle_material.push_back(material);
      }
    }
    for (unsigned c = 0; c < node.mNumChildren; ++c) add_node(*node.mChildren[c], world);
  }

  // UV sets, colours and tangents, one per vertex of every sub-mesh; a
  // sub-mesh without one gets a placeholder (UV (0, 0), colour white), and
  // finish_attributes drops an attribute no sub-mesh has. Tangents are kept
  // only when every sub-mesh has them (else they are generated for all).
  void add_vertex_attributes(const aiMesh& mesh, const glm::mat3& linear, bool mirrored) {
    Mesh& out = out_.mesh;
    for (unsigned set = 0; set < 2; ++set) {
      std::vector<glm::vec2>& uv = set == 0 ? out.uv0 : out.uv1;
      const bool has = mesh.HasTextureCoords(set);
      has_uv_[set] = has_uv_[set] || has;
      for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
        // assimp turns every format's v upwards (OpenGL's convention); glTF's
        // runs down the image, which is ours.
        uv.push_back(has ? glm::vec2(mesh.mTextureCoords[set][v].x, 1.0f - mesh.mTextureCoords[set][v].y)
                         : glm::vec2(0.0f));
      }
    }
    const bool colours = mesh.HasVertexColors(0);
    has_colors_ = has_colors_ || colours;
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiColor4D c = colours ? mesh.mColors[0][v] : aiColor4D(1, 1, 1, 1);
      out.colors.emplace_back(c.r, c.g, c.b, c.a);
    }
    const bool tangents = mesh.HasTangentsAndBitangents() && mesh.HasNormals();
    all_tangents_ = all_tangents_ && tangents;
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      if (!tangents) {
        out.tangents.emplace_back(0.0f);
        continue;
      }
      // assimp keeps glTF's TANGENT xyz and turns its w into the bitangent
      // w * (n x t); the sign comes back from that bitangent. A mirroring
      // node flips the handedness.
      const glm::vec3 n(mesh.mNormals[v].x, mesh.mNormals[v].y, mesh.mNormals[v].z);
      const glm::vec3 t(mesh.mTangents[v].x, mesh.mTangents[v].y, mesh.mTangents[v].z);
      const glm::vec3 b(mesh.mBitangents[v].x, mesh.mBitangents[v].y, mesh.mBitangents[v].z);
      float w = glm::dot(glm::cross(n, t), b) < 0 ? -1.0f : 1.0f;
      if (mirrored) w = -w;
      const glm::vec3 world = linear * t;
      const float length = glm::length(world);
      if (!(length > 0) || !std::isfinite(length)) {
        all_tangents_ = false;  // unusable: generate them all instead
        out.tangents.emplace_back(0.0f);
        continue;
      }
      out.tangents.emplace_back(world / length, w);
    }
  }

  void finish_attributes() {
    Mesh& out = out_.mesh;
    if (!has_uv_[0]) out.uv0.clear();
    if (!has_uv_[1]) out.uv1.clear();
    if (!has_colors_) out.colors.clear();
    if (!all_tangents_ || missing_normals_) out.tangents.clear();
  }

  bool is_importer_default(unsigned index) const {
    if (options_.gltf) return index + 1 == scene_.mNumMaterials;
    aiString name;
    scene_.mMaterials[index]->Get(AI_MATKEY_NAME, name);
    return std::string(name.C_Str()) == AI_DEFAULT_MATERIAL_NAME;
  }

  // The glTF file's index of assimp's material `index` (assimp renumbers them).
  unsigned gltf_index(unsigned index) const {
    const GltfExtras* extras = options_.gltf_extras;
    return extras && index < extras->assimp_material.size() ? extras->assimp_material[index] : index;
  }

  std::uint32_t file_material(unsigned index) {
    if (index >= scene_.mNumMaterials || is_importer_default(index)) return kNoFileMaterial;
    if (auto it = material_index_.find(index); it != material_index_.end()) return it->second;
    const auto slot = static_cast<std::uint32_t>(out_.materials.size());
    const unsigned file_index = gltf_index(index);
    out_.materials.push_back(convert_material(*scene_.mMaterials[index], file_index));
    if (options_.gltf_textures) {
      const auto& refs = options_.gltf_textures->materials;
      out_.material_textures.push_back(file_index < refs.size() ? refs[file_index] : MaterialTextures{});
    } else {
      out_.material_textures.push_back(mtl_textures(*scene_.mMaterials[index], out_.materials.back().name));
    }
    material_index_.emplace(index, slot);
    return slot;
  }

  // index: the glTF file's material index (for glTF files).
  Material convert_material(const aiMaterial& m, unsigned index) const {
    Material out;
    aiString name;
    if (m.Get(AI_MATKEY_NAME, name) == AI_SUCCESS) out.name = name.C_Str();
    if (options_.gltf) {
      // pbrMetallicRoughness (docs/shading.md): the gltf-pbr model. The base
      // colour is also k_a (so that an ambient term shows the same colour)
      // and k_d (read if a viewer switches the material to Phong).
      out.model = ReflectionModel::gltf_pbr;
      aiColor4D base(1, 1, 1, 1);
      if (m.Get(AI_MATKEY_BASE_COLOR, base) != AI_SUCCESS) m.Get(AI_MATKEY_COLOR_DIFFUSE, base);
      out.base_color = {base.r, base.g, base.b};
      out.alpha = base.a;
      out.diffuse = out.ambient = out.base_color;
      out.specular = glm::vec3(0);
      out.metallic = 1, out.roughness = 1;  // glTF's defaults
      m.Get(AI_MATKEY_METALLIC_FACTOR, out.metallic);
      m.Get(AI_MATKEY_ROUGHNESS_FACTOR, out.roughness);
    } else {
      // MTL: Ka, Kd, Ks, Ns, Ke.
      out.ambient = color_or(m, AI_MATKEY_COLOR_AMBIENT, out.ambient);
      out.diffuse = color_or(m, AI_MATKEY_COLOR_DIFFUSE, out.diffuse);
      out.specular = color_or(m, AI_MATKEY_COLOR_SPECULAR, out.specular);
      float ns = 0;
      if (m.Get(AI_MATKEY_SHININESS, ns) == AI_SUCCESS) out.shininess = ns;
    }
    out.emission = color_or(m, AI_MATKEY_COLOR_EMISSIVE, out.emission);
    // KHR_materials_emissive_strength, which assimp 5.2 does not read.
    const GltfExtras* extras = options_.gltf_extras;
    if (extras && index < extras->emissive_strength.size()) out.emission *= extras->emissive_strength[index];
    if (extras && index < extras->alpha_mode.size()) {
      out.alpha_mode = extras->alpha_mode[index];
      out.alpha_cutoff = extras->alpha_cutoff[index];
    }
    int two_sided = 0;
    if (m.Get(AI_MATKEY_TWOSIDED, two_sided) == AI_SUCCESS) out.double_sided = two_sided != 0;
    check_material(out);
    return out;
  }

  // A texture read through a UV set no part of the mesh has is an error in
  // the file. A sub-mesh without the set (while others have it) reads UV
  // (0, 0), as the Khronos Sample Viewer does with a missing attribute: the
  // Khronos TextureSettingsTest's background is such a mesh.
  void check_texcoords() const {
    const auto& tm = out_.mesh.triangle_material;
    std::vector<bool> used(out_.materials.size(), false);
    for (std::uint32_t m : tm) {
      if (m != kNoFileMaterial) used[m] = true;
    }
    for (std::size_t material = 0; material < out_.material_textures.size(); ++material) {
      const MaterialTextures& refs = out_.material_textures[material];
      for (std::size_t slot = 0; used[material] && slot < refs.slots.size(); ++slot) {
        const TextureRef& r = refs.slots[slot];
        const auto& uv = r.texcoord == 0 ? out_.mesh.uv0 : out_.mesh.uv1;
        if (r.present() && uv.empty()) {
          throw Error(path_ + ": material \"" + out_.materials[material].name + "\": its " +
                      texture_slot_name(static_cast<TextureSlot>(slot)) + " texture reads TEXCOORD_" +
                      std::to_string(r.texcoord) + ", which the mesh does not have");
        }
      }
    }
  }

  // MTL maps through assimp: map_Kd (base colour), map_Ks, map_Ke (sRGB),
  // norm and map_Bump (taken as a tangent-space normal map, as exporters
  // write them). Paths are relative to the OBJ file.
  MaterialTextures mtl_textures(const aiMaterial& m, const std::string& name) {
    MaterialTextures out;
    const struct {
      aiTextureType type;
      TextureSlot slot;
      TextureEncoding encoding;
      const char* key;
    } maps[] = {{aiTextureType_DIFFUSE, TextureSlot::base_color, TextureEncoding::srgb, "map_Kd"},
                {aiTextureType_SPECULAR, TextureSlot::specular, TextureEncoding::srgb, "map_Ks"},
                {aiTextureType_EMISSIVE, TextureSlot::emissive, TextureEncoding::srgb, "map_Ke"},
                {aiTextureType_NORMALS, TextureSlot::normal, TextureEncoding::linear, "norm"},
                {aiTextureType_HEIGHT, TextureSlot::normal, TextureEncoding::linear, "map_Bump"}};
    for (const auto& map : maps) {
      aiString file;
      aiTextureMapMode mode[3] = {aiTextureMapMode_Wrap, aiTextureMapMode_Wrap, aiTextureMapMode_Wrap};
      if (out[map.slot].present() || m.GetTexture(map.type, 0, &file, nullptr, nullptr, nullptr, nullptr, mode) != AI_SUCCESS) {
        continue;
      }
      Sampler sampler;
      sampler.wrap_s = mode[0] == aiTextureMapMode_Clamp ? TextureWrap::clamp_to_edge : TextureWrap::repeat;
      sampler.wrap_t = mode[1] == aiTextureMapMode_Clamp ? TextureWrap::clamp_to_edge : TextureWrap::repeat;
      const std::string relative = file.C_Str();  // resolve_reference reads '\\' as '/', as assimp does
      const std::string where = path_ + ": material \"" + name + "\": " + map.key;
      // check_assimp_input refused what the MTL's text names outside the
      // folder; this checks the path assimp itself read from it.
      const std::string full = resolve_reference(path_, relative, where, options_.load);
      out[map.slot].index = mtl_textures_.index(full, map.encoding, [&] {
        return load_texture(full, nullptr, map.encoding, sampler, where + ": ", texture_budget_);
      });
    }
    return out;
  }

  void check_material(const Material& m) const {
    if (!finite_non_negative(m.ambient) || !finite_non_negative(m.diffuse) || !finite_non_negative(m.specular) ||
        !finite_non_negative(m.emission) || !(m.shininess >= 0 && std::isfinite(m.shininess))) {
      throw Error(path_ + ": material \"" + m.name + "\": colours and shininess must be finite and >= 0");
    }
    if (!(m.metallic >= 0 && m.metallic <= 1) || !(m.roughness >= 0 && m.roughness <= 1)) {
      throw Error(path_ + ": material \"" + m.name + "\": metallicFactor and roughnessFactor must be in [0, 1]");
    }
  }

  // A glTF camera looks along its node's -Z with +Y up (assimp's mLookAt,
  // mUp), from the node's origin. assimp stores the horizontal field of view
  // 2·atan(tan(yfov/2)·aspect) (aspect 1 when the file gives none); yfov is
  // recovered from it. Orthographic cameras are left out.
  void add_camera(const aiCamera& c) {
    if (c.mOrthographicWidth > 0) return;
    const glm::dmat4 world = world_transform(scene_.mRootNode->FindNode(c.mName));
    Camera out;
    out.eye = glm::vec3(world * glm::dvec4(c.mPosition.x, c.mPosition.y, c.mPosition.z, 1.0));
    const glm::dvec3 look = glm::dmat3(world) * glm::dvec3(c.mLookAt.x, c.mLookAt.y, c.mLookAt.z);
    const glm::dvec3 up = glm::dmat3(world) * glm::dvec3(c.mUp.x, c.mUp.y, c.mUp.z);
    if (!(glm::length(look) > 0) || !(glm::length(up) > 0) || !std::isfinite(out.eye.x + out.eye.y + out.eye.z))
      throw Error(path_ + ": camera \"" + c.mName.C_Str() + "\": degenerate transform");
    out.target = out.eye + glm::vec3(glm::normalize(look));
    out.up = glm::vec3(glm::normalize(up));
    const double aspect = c.mAspect > 0 ? c.mAspect : 1.0;
    out.fov_y_deg = static_cast<float>(glm::degrees(2 * std::atan(std::tan(c.mHorizontalFOV / 2.0) / aspect)));
    if (c.mClipPlaneNear > 0) out.near = c.mClipPlaneNear;
    if (c.mClipPlaneFar > out.near) out.far = c.mClipPlaneFar;
    else out.far = out.near * 1e5f;  // glTF: no zfar is an infinite projection
    if (!(out.fov_y_deg > 0 && out.fov_y_deg < 180))
      throw Error(path_ + ": camera \"" + c.mName.C_Str() + "\": field of view is not within (0, 180) degrees");
    out_.cameras.push_back(out);
  }

  void add_light(const aiLight& l, unsigned index) {
    Light light;
    switch (l.mType) {
      case aiLightSource_DIRECTIONAL: light.type = LightType::directional; break;
      case aiLightSource_POINT: light.type = LightType::point; break;
      case aiLightSource_SPOT: light.type = LightType::spot; break;
      default: return;  // ambient and area lights have no counterpart here
    }
    // glTF lights sit at their node's origin and shine along its -Z.
    const glm::dmat4 world = world_transform(scene_.mRootNode->FindNode(l.mName));
    light.position = glm::vec3(world * glm::dvec4(l.mPosition.x, l.mPosition.y, l.mPosition.z, 1.0));
    const glm::dvec3 d = glm::dmat3(world) * glm::dvec3(l.mDirection.x, l.mDirection.y, l.mDirection.z);
    if (light.type != LightType::point) {
      if (!(glm::length(d) > 0)) throw Error(path_ + ": light \"" + l.mName.C_Str() + "\": zero direction");
      light.direction = glm::vec3(glm::normalize(d));
    }
    // assimp gives colour x intensity: lux for directional lights, candela
    // for point and spot lights.
    light.color = glm::vec3(l.mColorDiffuse.r, l.mColorDiffuse.g, l.mColorDiffuse.b);
    const glm::vec3 att(l.mAttenuationConstant, l.mAttenuationLinear, l.mAttenuationQuadratic);
    if (options_.gltf) {
      // KHR_lights_punctual's own falloff: inverse square with the range
      // window, the smooth cone between innerConeAngle and outerConeAngle.
      light.falloff = LightFalloff::gltf;
      const GltfExtras* extras = options_.gltf_extras;
      if (extras && index < extras->light_range.size()) light.range = extras->light_range[index];
      light.inner_cone_deg = float(glm::degrees(double(l.mAngleInnerCone)));
      light.cutoff_deg = float(glm::degrees(double(l.mAngleOuterCone)));
    } else {
      if (att != glm::vec3(0)) light.attenuation = att;
      if (light.type == LightType::spot) {
        const SpotCone cone = spot_cone_from_gltf(l.mAngleInnerCone, l.mAngleOuterCone);
        light.exponent = cone.exponent;
        light.cutoff_deg = cone.cutoff_deg;
      }
    }
    const glm::vec3& p = light.position;
    if (!finite_non_negative(light.color) || !finite_non_negative(att) || !std::isfinite(p.x + p.y + p.z)) {
      throw Error(path_ + ": light \"" + l.mName.C_Str() + "\": colour, position and attenuation must be finite and >= 0");
    }
    out_.lights.push_back(light);
  }

  const aiScene& scene_;
  const std::string& path_;
  const AssimpOptions& options_;
  MeshFile out_;
  bool missing_normals_ = false;
  bool has_uv_[2] = {false, false};
  bool has_colors_ = false;
  bool all_tangents_ = true;
  TextureTable mtl_textures_;
  TextureBudget texture_budget_;
  std::map<unsigned, std::uint32_t> material_index_;
};

}  // namespace

MeshFile import_with_assimp(const std::string& path, const AssimpOptions& options) {
  Assimp::Importer importer;
  // UVs, vertex colours, tangents and cameras are kept; what we do not draw
  // (bones, animation, embedded textures: glTF images are read from the file
  // itself, gltf_textures.cpp) is dropped before JoinIdenticalVertices.
  int remove = aiComponent_BONEWEIGHTS | aiComponent_ANIMATIONS | aiComponent_TEXTURES;
  if (!options.keep_normals) remove |= aiComponent_NORMALS;
  importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS, remove);
  // No aiProcess_GenNormals / GenSmoothNormals: normals are ours to compute.
  const unsigned flags = aiProcess_ValidateDataStructure | aiProcess_RemoveComponent | aiProcess_Triangulate |
                         aiProcess_JoinIdenticalVertices;
  const aiScene* scene = importer.ReadFile(path, flags);
  if (!scene) {
    const std::string reason = one_line(importer.GetErrorString());
    // assimp's validator words "nothing to draw" in its own terms.
    if (reason.find("no faces") != std::string::npos || reason.find("mNumMeshes is 0") != std::string::npos) {
      throw Error(path + ": contains no triangles");
    }
    throw Error(path + ": cannot import: " + reason);
  }
  if ((scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) || !scene->mRootNode) {
    throw Error(path + ": contains no triangles");
  }
  return Flattener(*scene, path, options).run();
}

}  // namespace valgus
