// pov_scene SCENE OUT.pov [--max-depth N]: writes a valgus scene as a
// POV-Ray 3.7 scene with the same geometry (every object's triangles in
// world space, as mesh2 with the vertex normals transformed by the inverse
// transpose of M), camera, lights and shading, for the ray-tracing benchmark
// (bench/ray_run.sh). The mapping, term by term (POV-Ray 3.7 reference,
// "finish" and "light_source"):
//   k_a A          -> ambient_light A, finish ambient k_a / k_d (POV multiplies by the pigment)
//   E              -> finish emission E / k_d (likewise)
//   k_d max(n.l,0) -> pigment k_d, diffuse 1, brilliance 1
//   Phong k_s      -> phong k_s (grey), phong_size n: POV's k_s (r.v)^n, times the light colour
//   Blinn-Phong    -> specular k_s, roughness 1/n: POV's Blinn highlight (n.h)^(1/roughness)
//   k_r            -> reflection k_r
//   dielectric     -> pigment transmit = transmission, reflection {0, 1 fresnel on},
//                     conserve_energy, interior ior
//   directional    -> parallel light far along -direction; point -> light_source; shadows
//                     false -> shadowless. Attenuation and spot lights are not mapped (the
//                     benchmark scenes use neither).
//   background     -> background; linear colours: assumed_gamma 1, output gamma sRGB.
// POV-Ray is left to its own defaults otherwise (no anti-aliasing, no radiosity).
#include <valgus/scene.h>
#include <valgus/scene_io.h>

#include <glm/gtc/matrix_inverse.hpp>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

namespace {

using valgus::Scene;

std::string vec(const glm::vec3& v) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "<%.9g, %.9g, %.9g>", v.x, v.y, v.z);
  return buf;
}

// POV-Ray is left-handed with y up; mirroring z maps our right-handed world onto it.
glm::vec3 pov(const glm::vec3& v) { return {v.x, v.y, -v.z}; }

float safe_ratio(float a, float b) { return b > 0 ? a / b : 0; }

void write_finish(std::ofstream& out, const valgus::Material& m) {
  const glm::vec3 kd = m.diffuse;
  // POV multiplies ambient and emission by the pigment: divide it out.
  const glm::vec3 ambient(safe_ratio(m.ambient.x, kd.x), safe_ratio(m.ambient.y, kd.y), safe_ratio(m.ambient.z, kd.z));
  const glm::vec3 emission(safe_ratio(m.emission.x, kd.x), safe_ratio(m.emission.y, kd.y),
                           safe_ratio(m.emission.z, kd.z));
  out << "  texture { pigment { rgbt <" << kd.x << ", " << kd.y << ", " << kd.z << ", " << m.transmission << "> }\n";
  out << "    finish { ambient rgb " << vec(ambient) << " emission rgb " << vec(emission) << " diffuse 1";
  if (m.specular.x > 0) {
    if (m.model == valgus::ReflectionModel::phong)
      out << " phong " << m.specular.x << " phong_size " << m.shininess;
    else
      out << " specular " << m.specular.x << " roughness " << 1.0f / std::max(m.shininess, 1.0f);
  }
  if (m.transmission > 0)
    out << " reflection { " << m.mirror.x << ", 1 fresnel on } conserve_energy";
  else if (m.mirror != glm::vec3(0))
    out << " reflection { rgb " << vec(m.mirror) << " }";
  out << " } }\n";
  if (m.transmission > 0) out << "  interior { ior " << m.ior << " }\n";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: pov_scene SCENE.json OUT.pov [--max-depth N]\n");
    return 2;
  }
  int max_depth = 8;
  if (argc == 5 && std::string(argv[3]) == "--max-depth") max_depth = std::atoi(argv[4]);
  try {
    const Scene s = valgus::load_scene(argv[1]);
    std::ofstream out(argv[2]);
    // max_trace_level counts the primary ray as level 1.
    out << "#version 3.7;\n";
    out << "global_settings { assumed_gamma 1.0 max_trace_level " << max_depth + 1 << " ambient_light rgb "
        << vec(s.ambient) << " }\n";
    out << "background { rgb " << vec(s.background) << " }\n";
    const valgus::Camera& c = s.camera;
    const float aspect = float(s.width) / float(s.height);
    out << "camera { perspective location " << vec(pov(c.eye)) << " sky " << vec(pov(c.up)) << " up y right x * "
        << aspect << " angle " << glm::degrees(2 * std::atan(std::tan(glm::radians(c.fov_y_deg) / 2) * aspect))
        << " look_at " << vec(pov(c.target)) << " }\n";
    for (const valgus::Light& l : s.lights) {
      const std::string shadow = l.shadows ? "" : " shadowless";
      if (l.type == valgus::LightType::directional) {
        const glm::vec3 far = -1e5f * glm::normalize(l.direction);
        out << "light_source { " << vec(pov(far)) << " rgb " << vec(l.color) << " parallel point_at <0, 0, 0>" << shadow
            << " }\n";
      } else {
        out << "light_source { " << vec(pov(l.position)) << " rgb " << vec(l.color) << shadow << " }\n";
      }
    }
    for (const valgus::Object& o : s.objects) {
      const valgus::Mesh& mesh = s.meshes[o.mesh];
      const glm::mat3 nm = glm::inverseTranspose(glm::mat3(o.model));
      out << "mesh2 {\n  vertex_vectors { " << mesh.positions.size();
      for (const glm::vec3& p : mesh.positions) out << ", " << vec(pov(glm::vec3(o.model * glm::vec4(p, 1))));
      out << " }\n  normal_vectors { " << mesh.normals.size();
      for (const glm::vec3& n : mesh.normals) out << ", " << vec(pov(glm::normalize(nm * n)));
      out << " }\n  face_indices { " << mesh.triangles.size();
      for (const glm::uvec3& t : mesh.triangles) out << ", <" << t.x << ", " << t.y << ", " << t.z << ">";
      out << " }\n";
      const valgus::Material m = s.materials.empty() ? valgus::Material{} : s.materials[o.material];
      write_finish(out, m);
      out << "}\n";
    }
    if (!out) throw std::runtime_error(std::string("cannot write ") + argv[2]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pov_scene: %s\n", e.what());
    return 1;
  }
  return 0;
}
