// valgus.Scene and valgus.load_scene: scenes from files, from Python dicts in
// the scene-file schema (docs/scene-format.md), and meshes from NumPy arrays.
#include "bindings.h"

#include <valgus/camera_path.h>
#include <valgus/error.h>
#include <valgus/scene_io.h>

#include <pybind11/stl.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <optional>

namespace valgus::python {
namespace {

py::tuple vec(const glm::vec3& v) { return py::make_tuple(v.x, v.y, v.z); }

glm::vec3 to_vec(const py::handle& value, const char* key) {
  const auto seq = py::cast<std::vector<float>>(value);
  if (seq.size() != 3) throw py::value_error(std::string("camera ") + key + " must be 3 numbers");
  return {seq[0], seq[1], seq[2]};
}

py::dict camera_dict(const Camera& c) {
  py::dict d;
  d["eye"] = vec(c.eye);
  d["target"] = vec(c.target);
  d["up"] = vec(c.up);
  d["fov_y"] = c.fov_y_deg;
  d["near"] = c.near;
  d["far"] = c.far;
  return d;
}

// A dict as the scene file would hold it: the JSON parser then checks it
// key by key with the same messages as for files.
Scene scene_from_dict(const py::dict& dict, const std::string& base_dir) {
  const std::string text = py::str(py::module_::import("json").attr("dumps")(dict));
  const std::string origin = (std::filesystem::path(base_dir) / "<dict>").string();
  py::gil_scoped_release release;
  return parse_scene(text, origin);
}

std::uint32_t material_index(Scene& scene, const std::optional<std::string>& name) {
  if (!name) {
    for (std::uint32_t i = 0; i < scene.materials.size(); ++i)
      if (scene.materials[i].name == "default") return i;
    Material fallback;
    fallback.name = "default";
    scene.materials.push_back(fallback);
    return static_cast<std::uint32_t>(scene.materials.size() - 1);
  }
  std::string names;
  for (std::uint32_t i = 0; i < scene.materials.size(); ++i) {
    if (scene.materials[i].name == *name) return i;
    names += (names.empty() ? "" : ", ") + scene.materials[i].name;
  }
  throw py::value_error("unknown material \"" + *name + "\" (defined: " + (names.empty() ? "none" : names) + ")");
}

ShadingMode shading_by_name(const std::string& name) {
  if (name == "flat") return ShadingMode::flat;
  if (name == "gouraud") return ShadingMode::gouraud;
  if (name == "phong") return ShadingMode::phong;
  throw py::value_error("shading must be \"flat\", \"gouraud\" or \"phong\", got \"" + name + "\"");
}

// One float32 row of V's components per position, copied out of `value`.
template <typename V>
std::vector<V> per_vertex(const py::handle& value, const char* what, py::ssize_t n) {
  const auto a = table<float>(value, what, V::length(), "float32");
  if (a.shape(0) != n) {
    throw py::value_error(std::string(what) + ": " + std::to_string(a.shape(0)) + " rows for " + std::to_string(n) +
                          " positions (one per position)");
  }
  std::vector<V> out(n);
  std::memcpy(out.data(), a.data(), n * sizeof(V));
  return out;
}

void add_mesh(Scene& scene, const py::handle& positions, const py::handle& triangles, const py::handle& normals,
              const py::handle& uvs, const std::optional<std::string>& material, const std::string& shading) {
  const auto p = table<float>(positions, "positions", 3, "float32");
  const auto t = table<std::uint32_t>(triangles, "triangles", 3, "uint32");
  const py::ssize_t n = p.shape(0);
  if (t.shape(0) == 0) throw py::value_error("triangles: a mesh needs at least one triangle");
  Mesh mesh;
  mesh.positions.resize(n);
  std::memcpy(mesh.positions.data(), p.data(), n * sizeof(glm::vec3));
  for (const glm::vec3& v : mesh.positions)
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
      throw py::value_error("positions: not every coordinate is finite");
  mesh.triangles.resize(t.shape(0));
  std::memcpy(mesh.triangles.data(), t.data(), t.shape(0) * sizeof(glm::uvec3));
  for (py::ssize_t i = 0; i < t.shape(0); ++i)
    for (int k = 0; k < 3; ++k)
      if (mesh.triangles[i][k] >= static_cast<std::uint32_t>(n))
        throw py::value_error("triangles[" + std::to_string(i) + "][" + std::to_string(k) + "]: vertex index " +
                              std::to_string(mesh.triangles[i][k]) + " out of range (" + std::to_string(n) +
                              " positions)");
  if (!normals.is_none()) {
    mesh.normals = per_vertex<glm::vec3>(normals, "normals", n);
    for (glm::vec3& v : mesh.normals) {
      const float length = glm::length(v);
      if (!(length > 0) || !std::isfinite(length)) throw py::value_error("normals: a normal is zero or not finite");
      v /= length;
    }
  } else {
    compute_vertex_normals(mesh, NormalWeighting::unit);
  }
  if (!uvs.is_none()) mesh.uv0 = per_vertex<glm::vec2>(uvs, "uvs", n);
  Object object;
  object.shading = shading_by_name(shading);
  object.material = material_index(scene, material);
  object.mesh = static_cast<std::uint32_t>(scene.meshes.size());
  scene.meshes.push_back(std::move(mesh));
  scene.objects.push_back(object);
}

}  // namespace

void bind_scene(py::module_& m) {
  py::class_<Scene>(m, "Scene", R"(A scene: image size, camera, lights, materials, meshes and objects.

Scene(description=None, base_dir=".") builds one from a dict written in the
scene-file schema (docs/scene-format.md): the dict is dumped to JSON and read
by the same parser as scene files, so every key is checked with the same
one-line messages (raised as valgus.Error, naming "<dict>"). Mesh paths in it
are relative to base_dir. Scene() is the empty scene (640 x 480, black).)")
      .def(py::init([](const std::optional<py::dict>& description, const std::string& base_dir) {
             return description ? scene_from_dict(*description, base_dir) : Scene{};
           }),
           py::arg("description") = py::none(), py::arg("base_dir") = ".")
      .def_readwrite("width", &Scene::width, "image width in pixels")
      .def_readwrite("height", &Scene::height, "image height in pixels")
      .def_property(
          "camera", [](const Scene& s) { return camera_dict(s.camera); },
          [](Scene& s, const py::dict& d) {
            Camera c = s.camera;
            for (const auto& [key, value] : d) {
              const std::string k = py::str(key);
              if (k == "eye") c.eye = to_vec(value, "eye");
              else if (k == "target") c.target = to_vec(value, "target");
              else if (k == "up") c.up = to_vec(value, "up");
              else if (k == "fov_y") c.fov_y_deg = py::cast<float>(value);
              else if (k == "near") c.near = py::cast<float>(value);
              else if (k == "far") c.far = py::cast<float>(value);
              else throw py::value_error("camera: unknown key \"" + k + "\" (allowed: eye, target, up, fov_y, near, far)");
            }
            const glm::vec3 view = c.target - c.eye;
            if (!(glm::length(view) > 0) || !(glm::length(glm::cross(view, c.up)) > 0))
              throw py::value_error("camera: eye equals target, or up is zero or parallel to target - eye");
            if (!(c.fov_y_deg > 0 && c.fov_y_deg < 180)) throw py::value_error("camera: fov_y must be in (0, 180)");
            if (!(c.near > 0 && c.far > c.near)) throw py::value_error("camera: need 0 < near < far");
            s.camera = c;
          },
          "the camera as a dict: eye, target, up (3-tuples), fov_y (degrees), near, far; assign a dict "
          "with any of these keys to change them")
      .def(
          "camera_at_frame", [](const Scene& s, int frame) { return camera_dict(camera_at_frame(s.camera, s.camera_animation, frame)); },
          py::arg("frame"), "the camera of frame `frame` of the scene's animation (its camera if it has none)")
      .def_property_readonly(
          "triangle_count",
          [](const Scene& s) {
            std::size_t n = 0;
            for (const Object& o : s.objects) n += s.meshes[o.mesh].triangles.size();
            return n;
          },
          "triangles over all objects")
      .def_property_readonly("light_count", [](const Scene& s) { return s.lights.size(); })
      .def_property_readonly(
          "material_names",
          [](const Scene& s) {
            std::vector<std::string> names;
            for (const Material& mat : s.materials) names.push_back(mat.name);
            return names;
          })
      .def("add_mesh", &add_mesh, py::arg("positions"), py::arg("triangles"), py::arg("normals") = py::none(),
           py::arg("uvs") = py::none(), py::arg("material") = py::none(), py::arg("shading") = "gouraud",
           R"(Adds a mesh from NumPy arrays as one object with the identity transform.

positions: (N, 3) float32; triangles: (M, 3) uint32, counter-clockwise front
faces, M >= 1; normals: (N, 3) float32 (normalised here), computed from the
faces when None; uvs: (N, 2) float32 texture coordinates (glTF convention);
material: a name from the scene's materials, or None for the default
material; shading: "flat", "gouraud" or "phong". The arrays are copied.
Wrong dtypes raise TypeError, wrong shapes or indices ValueError.)")
      .def("__repr__", [](const Scene& s) {
        std::size_t n = 0;
        for (const Object& o : s.objects) n += s.meshes[o.mesh].triangles.size();
        return "<valgus.Scene " + std::to_string(s.width) + "x" + std::to_string(s.height) + ", " +
               std::to_string(s.objects.size()) + " objects, " + std::to_string(n) + " triangles, " +
               std::to_string(s.lights.size()) + " lights>";
      });

  m.def(
      "load_scene",
      [](const std::string& path) {
        py::gil_scoped_release release;
        return is_model_file(path) ? load_model_scene(path) : load_scene(path);
      },
      py::arg("path"),
      R"(Reads a JSON scene file, or a mesh file (.gltf .glb .obj .ply .stl) framed
as `valgus render model.obj` frames it. Raises valgus.Error with the file and
the key or line at fault.)");
}

}  // namespace valgus::python
