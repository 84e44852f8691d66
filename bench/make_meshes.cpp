// make_meshes: writes the benchmark's meshes as binary little-endian PLY at
// `make bench` time, so the repository never carries multi-megabyte files,
// and prints the many-objects scene (committed as bench/scenes/many-objects.json).
//
//   make_meshes torus TRIANGLES OUT.ply   bumpy torus, about TRIANGLES triangles
//   make_meshes grid TRIANGLES OUT.ply    displaced 2:1 grid facing +z
//   make_meshes sphere TRIANGLES OUT.ply  unit UV sphere, about TRIANGLES triangles
//   make_meshes quad OUT.ply              flat square [-1,1]^2 facing +z
//   make_meshes many-objects-scene        the 1000-object scene on stdout
//
// Only positions and faces are written: both renderers then use the vertex
// normals valgus::load_scene computes, so the normals cannot disagree.
#include <glm/glm.hpp>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

constexpr float kPi = 3.14159265358979f;

struct Triangles {
  std::vector<glm::vec3> positions;
  std::vector<glm::uvec3> faces;  // counter-clockwise seen from outside
};

// Appends the two CCW triangles of every cell of a (nu x nv) vertex lattice;
// `wrap_u`/`wrap_v` join the last row/column to the first (closed surfaces).
void add_lattice_faces(Triangles& mesh, int nu, int nv, bool wrap_u, bool wrap_v) {
  const int cells_u = wrap_u ? nu : nu - 1;
  const int cells_v = wrap_v ? nv : nv - 1;
  auto index = [&](int i, int j) { return static_cast<std::uint32_t>((j % nv) * nu + (i % nu)); };
  for (int j = 0; j < cells_v; ++j) {
    for (int i = 0; i < cells_u; ++i) {
      const std::uint32_t a = index(i, j), b = index(i + 1, j), c = index(i + 1, j + 1), d = index(i, j + 1);
      mesh.faces.push_back({a, b, c});
      mesh.faces.push_back({a, c, d});
    }
  }
}

// Torus around the z axis (major radius 1, minor 0.35) with a gentle bump
// pattern so that per-vertex lighting varies across the whole surface.
// 2*nu*nv triangles with nu = 2*nv.
Triangles make_torus(long triangles) {
  const int nv = std::max(3, static_cast<int>(std::lround(std::sqrt(triangles / 4.0))));
  const int nu = std::max(3, static_cast<int>(std::lround(triangles / (2.0 * nv))));
  Triangles mesh;
  mesh.positions.reserve(static_cast<size_t>(nu) * nv);
  for (int j = 0; j < nv; ++j) {
    const float phi = 2 * kPi * j / nv;  // around the tube
    for (int i = 0; i < nu; ++i) {
      const float theta = 2 * kPi * i / nu;  // around the ring
      const float r = 0.35f * (1 + 0.08f * std::sin(12 * theta) * std::sin(5 * phi));
      const float ring = 1 + r * std::cos(phi);
      mesh.positions.push_back({ring * std::cos(theta), ring * std::sin(theta), r * std::sin(phi)});
    }
  }
  // d/dtheta x d/dphi points outwards, so (i,j),(i+1,j),(i+1,j+1) is CCW outside.
  add_lattice_faces(mesh, nu, nv, true, true);
  return mesh;
}

// Unit UV sphere about the origin, poles on the z axis: nu meridians and nv
// rings of vertices from pole to pole (nu copies of each pole, so the cells
// touching a pole are a triangle and a degenerate one that setup culls);
// 2*nu*(nv-1) triangles with nu = 2*(nv-1) (cells about square at the equator).
Triangles make_sphere(long triangles) {
  const int rings = std::max(2, static_cast<int>(std::lround(std::sqrt(triangles / 4.0))));
  const int nv = rings + 1, nu = 2 * rings;
  Triangles mesh;
  mesh.positions.reserve(static_cast<size_t>(nu) * nv);
  for (int j = 0; j < nv; ++j) {
    const float theta = kPi * j / rings;  // from the -z pole
    for (int i = 0; i < nu; ++i) {
      const float phi = 2 * kPi * i / nu;
      mesh.positions.push_back({std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), -std::cos(theta)});
    }
  }
  // d/dphi x d/dtheta = sin(theta) p points outwards: (i,j),(i+1,j),(i+1,j+1) is CCW outside.
  add_lattice_faces(mesh, nu, nv, true, false);
  return mesh;
}

// Height field over [-half_width, half_width] x [-half_height, half_height]
// facing +z: 2*nx*ny triangles with nx = 2*ny (cells square for a 2:1 grid).
Triangles make_grid(long triangles, float amplitude, float half_width, float half_height) {
  const int ny = std::max(1, static_cast<int>(std::lround(std::sqrt(triangles / 4.0))));
  const int nx = std::max(1, static_cast<int>(std::lround(triangles / (2.0 * ny))));
  Triangles mesh;
  mesh.positions.reserve(static_cast<size_t>(nx + 1) * (ny + 1));
  for (int j = 0; j <= ny; ++j) {
    const float y = half_height * (2.0f * j / ny - 1);
    for (int i = 0; i <= nx; ++i) {
      const float x = half_width * (2.0f * i / nx - 1);
      mesh.positions.push_back({x, y, amplitude * std::sin(9 * x) * std::cos(7 * y)});
    }
  }
  add_lattice_faces(mesh, nx + 1, ny + 1, false, false);
  return mesh;
}

// Binary PLY through a temporary file and a rename: a killed run never
// leaves a truncated mesh that a later run would trust.
void write_ply(const std::string& path, const Triangles& mesh) {
  const std::string temp = path + ".tmp";
  {
    std::ofstream out(temp, std::ios::binary);
    if (!out) throw std::runtime_error(path + ": cannot create file");
    out << "ply\nformat binary_little_endian 1.0\ncomment written by valgus bench/make_meshes\n"
        << "element vertex " << mesh.positions.size() << "\n"
        << "property float x\nproperty float y\nproperty float z\n"
        << "element face " << mesh.faces.size() << "\n"
        << "property list uchar int vertex_indices\nend_header\n";
    static_assert(sizeof(glm::vec3) == 12);
    out.write(reinterpret_cast<const char*>(mesh.positions.data()),
              static_cast<std::streamsize>(mesh.positions.size() * sizeof(glm::vec3)));
    for (const glm::uvec3& f : mesh.faces) {
      const std::uint8_t n = 3;
      const std::int32_t idx[3] = {static_cast<std::int32_t>(f.x), static_cast<std::int32_t>(f.y),
                                   static_cast<std::int32_t>(f.z)};
      out.write(reinterpret_cast<const char*>(&n), 1);
      out.write(reinterpret_cast<const char*>(idx), sizeof idx);
    }
    if (!out.flush()) throw std::runtime_error(path + ": write failed");
  }
  std::filesystem::rename(temp, path);
  std::printf("%s: %zu vertices, %zu triangles\n", path.c_str(), mesh.positions.size(), mesh.faces.size());
}

// A fixed linear congruential generator: the scene must be the same on every
// machine and every run, which std::uniform_real_distribution does not promise.
struct Lcg {
  std::uint32_t state = 12345;
  float next() {  // [0, 1)
    state = state * 1664525u + 1013904223u;
    return (state >> 8) / 16777216.0f;
  }
  float range(float lo, float hi) { return lo + (hi - lo) * next(); }
};

// 1000 small tori (196, 484 and 784 triangles) on a 40 x 25 grid filling the frame,
// each with its own rotation, scale, depth and one of 64 materials; both
// reflection models and all three shading modes appear.
void print_many_objects_scene() {
  Lcg rng;
  std::printf("{\n  \"image\": {\"width\": 1920, \"height\": 1080, \"background\": [0.02, 0.02, 0.03]},\n");
  std::printf("  \"camera\": {\"eye\": [0, 0, 12], \"target\": [0, 0, 0], \"up\": [0, 1, 0], "
              "\"fov_y\": 45, \"near\": 0.5, \"far\": 50},\n");
  std::printf("  \"ambient\": [0.1, 0.1, 0.1],\n  \"shading\": \"gouraud\",\n");
  std::printf("  \"lights\": [\n"
              "    {\"type\": \"directional\", \"direction\": [-0.3, -0.5, -1], \"color\": [0.7, 0.7, 0.7]},\n"
              "    {\"type\": \"point\", \"position\": [4, 3, 8], \"color\": [0.8, 0.8, 0.8], "
              "\"attenuation\": [1, 0.02, 0.005]}\n  ],\n");
  std::printf("  \"materials\": {\n");
  const int materials = 64;
  for (int m = 0; m < materials; ++m) {
    const float r = rng.range(0.2f, 0.9f), g = rng.range(0.2f, 0.9f), b = rng.range(0.2f, 0.9f);
    const float ks = rng.range(0.1f, 0.6f);
    const int shininess = 4 << (m % 6);
    std::printf("    \"m%02d\": {\"model\": \"%s\", \"ambient\": [%.3f, %.3f, %.3f], "
                "\"diffuse\": [%.3f, %.3f, %.3f], \"specular\": [%.3f, %.3f, %.3f], \"shininess\": %d}%s\n",
                m, m % 2 ? "blinn-phong" : "phong", r, g, b, r, g, b, ks, ks, ks, shininess,
                m + 1 < materials ? "," : "");
  }
  std::printf("  },\n  \"objects\": [\n");
  const char* meshes[] = {"generated/torus-196.ply", "generated/torus-484.ply", "generated/torus-784.ply"};
  const char* shading[] = {"gouraud", "phong", "flat"};
  const int columns = 40, rows = 25;
  // At distance 12 with fov_y 45 the view is 9.94 high and 17.7 wide.
  const float cell = 17.0f / columns;
  for (int k = 0; k < columns * rows; ++k) {
    const int col = k % columns, row = k / columns;
    const float x = (col - (columns - 1) / 2.0f) * cell;
    const float y = (row - (rows - 1) / 2.0f) * cell * 0.92f;
    std::printf("    {\"mesh\": \"%s\", \"material\": \"m%02d\", \"shading\": \"%s\", "
                "\"translate\": [%.3f, %.3f, %.3f], \"rotate\": [%.1f, %.1f, %.1f], \"scale\": %.3f}%s\n",
                meshes[k % 3], static_cast<int>(rng.next() * materials), shading[(k / 3) % 3], x, y,
                rng.range(-1.0f, 1.0f), rng.range(0, 360), rng.range(0, 360), rng.range(0, 360),
                rng.range(0.12f, 0.2f), k + 1 < columns * rows ? "," : "");
  }
  std::printf("  ]\n}\n");
}

int usage() {
  std::fprintf(stderr,
               "usage: make_meshes torus TRIANGLES OUT.ply | grid TRIANGLES OUT.ply | sphere TRIANGLES OUT.ply"
               " | quad OUT.ply"
               " | many-objects-scene\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  try {
    if (args.size() == 3 && (args[0] == "torus" || args[0] == "grid" || args[0] == "sphere")) {
      const long triangles = std::atol(args[1].c_str());
      if (triangles < 2 || triangles > 100'000'000) return usage();
      write_ply(args[2], args[0] == "torus"    ? make_torus(triangles)
                         : args[0] == "sphere" ? make_sphere(triangles)
                                               : make_grid(triangles, 0.03f, 1.0f, 0.5f));
    } else if (args.size() == 2 && args[0] == "quad") {
      write_ply(args[1], make_grid(2, 0, 1, 1));
    } else if (args.size() == 1 && args[0] == "many-objects-scene") {
      print_many_objects_scene();
    } else {
      return usage();
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "make_meshes: %s\n", e.what());
    return 1;
  }
  return 0;
}
