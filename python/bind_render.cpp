// valgus.render and the PNG helpers: images handed to NumPy without a copy
// (the array owns the C++ image through a capsule).
#include "bindings.h"

#include <valgus/camera_path.h>
#include <valgus/error.h>
#include <valgus/render.h>
#include <valgus/trace.h>

#include <pybind11/stl.h>

#include <cstring>
#include <optional>

namespace valgus::python {
namespace {

// The image moves to the heap; the capsule deletes it when the last array
// (or view of it) is gone.
template <typename T, typename ImageT, typename Data>
py::array owned_array(ImageT* image, Data* data) {
  const py::capsule owner(image, [](void* p) { delete static_cast<ImageT*>(p); });
  const py::ssize_t h = image->height, w = image->width;
  return py::array_t<T>({h, w, py::ssize_t(3)},
                        {py::ssize_t(w * 3 * sizeof(T)), py::ssize_t(3 * sizeof(T)), py::ssize_t(sizeof(T))},
                        reinterpret_cast<T*>(data), owner);
}

py::array linear_array(Image&& image) {
  auto* heap = new Image(std::move(image));
  return owned_array<float>(heap, heap->pixels.data());
}

py::array srgb_array(SrgbImage&& image) {
  auto* heap = new SrgbImage(std::move(image));
  return owned_array<std::uint8_t>(heap, heap->rgb.data());
}

bool wants_uint8(const py::object& dtype) {
  const py::dtype d = py::dtype::from_args(dtype);
  if (d.is(py::dtype::of<std::uint8_t>())) return true;
  if (d.is(py::dtype::of<float>())) return false;
  throw py::type_error("dtype must be numpy.float32 (linear RGB) or numpy.uint8 (sRGB codes), got " +
                       std::string(py::str(static_cast<const py::handle&>(d))));
}

py::array render(Scene& scene, std::optional<int> width, std::optional<int> height, const std::string& renderer,
                 int threads, const py::object& dtype, std::optional<int> frame, int samples_per_pixel) {
  const bool uint8 = wants_uint8(dtype);
  if (renderer != "raster" && renderer != "ray")
    throw py::value_error("renderer must be \"raster\" or \"ray\", got \"" + renderer + "\"");
  for (const auto& [value, name] : {std::pair{width, "width"}, std::pair{height, "height"}})
    if (value && (*value < 1 || *value > 16384)) throw py::value_error(std::string(name) + " must be from 1 to 16384");
  if (threads < 0 || threads > 1024) throw py::value_error("threads must be from 0 (all cores) to 1024");
  if (frame && *frame < 0) throw py::value_error("frame must be >= 0");
  if (samples_per_pixel < 1 || samples_per_pixel > kMaxSamplesPerPixel)
    throw py::value_error("samples_per_pixel must be from 1 to " + std::to_string(kMaxSamplesPerPixel));
  // The size and camera of this call only: the scene is left as it was.
  const int w0 = scene.width, h0 = scene.height;
  const Camera camera = scene.camera;
  struct Restore {
    Scene& s;
    int w, h;
    Camera c;
    ~Restore() {
      s.width = w;
      s.height = h;
      s.camera = c;
    }
  } restore{scene, w0, h0, camera};
  if (width) scene.width = *width;
  if (height) scene.height = *height;
  if (frame) scene.camera = camera_at_frame(camera, scene.camera_animation, *frame);
  if (renderer == "ray") {
    Image image;
    {
      py::gil_scoped_release release;
      TraceOptions options;
      options.threads = threads;
      options.samples_per_pixel = samples_per_pixel;
      RayTracer(options).render(scene, image);
    }
    if (!uint8) return linear_array(std::move(image));
    SrgbImage codes;
    {
      py::gil_scoped_release release;
      codes = to_srgb(image);
    }
    return srgb_array(std::move(codes));
  }
  py::gil_scoped_release release;
  Renderer r({threads});
  if (uint8) {
    SrgbImage codes;
    r.render(scene, codes);
    py::gil_scoped_acquire acquire;
    return srgb_array(std::move(codes));
  }
  Image image;
  r.render(scene, image);
  py::gil_scoped_acquire acquire;
  return linear_array(std::move(image));
}

// A (H, W, 3) array as an image: uint8 sRGB codes or float32 linear RGB.
void write_png(const std::string& path, const py::handle& value) {
  if (!py::isinstance<py::array>(value)) throw py::type_error("image must be a NumPy array");
  const py::array array = py::reinterpret_borrow<py::array>(value);
  if (array.ndim() != 3 || array.shape(2) != 3) throw py::value_error("image must have shape (H, W, 3)");
  const int h = static_cast<int>(array.shape(0)), w = static_cast<int>(array.shape(1));
  if (h < 1 || w < 1) throw py::value_error("image must not be empty");
  if (array.dtype().is(py::dtype::of<std::uint8_t>())) {
    const auto a = py::array_t<std::uint8_t, py::array::c_style>::ensure(array);
    SrgbImage image(w, h);
    std::memcpy(image.rgb.data(), a.data(), image.rgb.size());
    py::gil_scoped_release release;
    write_image(path, image);
  } else if (array.dtype().is(py::dtype::of<float>())) {
    const auto a = py::array_t<float, py::array::c_style>::ensure(array);
    Image image(w, h);
    std::memcpy(image.pixels.data(), a.data(), image.pixels.size() * sizeof(glm::vec3));
    py::gil_scoped_release release;
    write_image(path, image);
  } else {
    throw py::type_error("image must have dtype uint8 (sRGB codes) or float32 (linear RGB), got " +
                         std::string(py::str(static_cast<const py::handle&>(array.dtype()))));
  }
}

}  // namespace

void bind_render(py::module_& m) {
  m.def("render", &render, py::arg("scene"), py::kw_only(), py::arg("width") = py::none(),
        py::arg("height") = py::none(), py::arg("renderer") = "raster", py::arg("threads") = 0,
        py::arg("dtype") = py::module_::import("numpy").attr("float32"), py::arg("frame") = py::none(),
        py::arg("samples_per_pixel") = 1,
        R"(Renders `scene` and returns the image as a NumPy array of shape (H, W, 3).

width, height: override the scene's size for this call; renderer: "raster"
(the rasterizer) or "ray" (the Whitted ray tracer); threads: 0 for all cores;
dtype: numpy.float32 for linear RGB (unclamped), numpy.uint8 for 8-bit sRGB
codes, exactly the pixels `valgus render` writes to PNG; frame: render the
camera of that frame of the scene's animation; samples_per_pixel: for "ray".
The array owns the rendered buffer (no copy); the GIL is released while
rendering, so other Python threads run meanwhile.)");
  m.def("write_png", &write_png, py::arg("path"), py::arg("image"),
        R"(Writes a (H, W, 3) array to a PNG (or .ppm, .exr) file, atomically: uint8 as
sRGB codes, float32 as linear RGB (encoded to sRGB for PNG, as `render` does).)");
  m.def(
      "read_png",
      [](const std::string& path) {
        Image image;
        {
          py::gil_scoped_release release;
          image = valgus::read_png(path);
        }
        return linear_array(std::move(image));
      },
      py::arg("path"), "Reads an 8-bit PNG as a (H, W, 3) float32 array of linear RGB.");
}

}  // namespace valgus::python
