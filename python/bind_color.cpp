// valgus.color: the colour-science module over NumPy arrays. Names and
// argument order follow the colour-science package where a function does
// the same thing (convert, delta_E, sd_to_XYZ-like spectrum_to_xyz); the
// scales are valgus's own (XYZ with the white at Y = 100, as `valgus color`).
#include "bindings.h"

#include "color/chromaticity_diagram.h"
#include "image/chromaticity_plot.h"

#include <valgus/color/cct.h>
#include <valgus/color/colorchecker.h>
#include <valgus/color/delta_e.h>
#include <valgus/color/illuminant.h>
#include <valgus/color/observer.h>
#include <valgus/color/spaces.h>
#include <valgus/color/spectral_csv.h>
#include <valgus/color/spectrum.h>
#include <valgus/color/tristimulus.h>
#include <valgus/image.h>

#include <pybind11/stl.h>

#include <functional>
#include <optional>

namespace valgus::python {
namespace {

// Any real numeric array whose last axis is `n`, as contiguous float64.
py::array_t<double, py::array::c_style> tuples(const py::handle& value, py::ssize_t n, const char* what) {
  const std::string axis = "a last axis of length " + std::to_string(n);
  if (!py::isinstance<py::array>(value)) {
    throw py::type_error(std::string(what) + " must be a NumPy array with " + axis + ", got " +
                         std::string(py::str(py::type::of(value).attr("__name__"))));
  }
  const py::array array = py::reinterpret_borrow<py::array>(value);
  const char kind = array.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u') {
    throw py::type_error(std::string(what) + " must hold real numbers (float or integer), got dtype " +
                         std::string(py::str(static_cast<const py::handle&>(array.dtype()))));
  }
  if (array.ndim() < 1 || array.shape(array.ndim() - 1) != n) {
    throw py::value_error(std::string(what) + " must have " + axis + ", got shape " +
                          std::string(py::str(py::module_::import("builtins").attr("tuple")(array.attr("shape")))));
  }
  return py::array_t<double, py::array::c_style>::ensure(array);
}

py::array_t<double, py::array::c_style> triples(const py::handle& value, const char* what) {
  return tuples(value, 3, what);
}

// The CIELAB difference `method` names, with colour-science's names.
std::function<double(const glm::dvec3&, const glm::dvec3&)> delta_e_method(const std::string& method,
                                                                          const ParametricFactors& k,
                                                                          bool textiles) {
  if (method == "CIE 1976" || method == "CIE76") return [](const glm::dvec3& a, const glm::dvec3& b) { return delta_e_76(a, b); };
  if (method == "CIE 1994" || method == "CIE94") {
    ParametricFactors k94 = k;
    Cie94Constants constants;
    if (textiles) k94.k_l = 2, constants = {0.048, 0.014};
    return [=](const glm::dvec3& a, const glm::dvec3& b) { return delta_e_94(a, b, k94, constants); };
  }
  if (method == "CIE 2000" || method == "CIEDE2000") {
    ParametricFactors k00 = k;
    if (textiles) k00.k_l = 2;
    return [=](const glm::dvec3& a, const glm::dvec3& b) { return delta_e_2000(a, b, k00); };
  }
  throw py::value_error("method must be \"CIE 1976\", \"CIE 1994\" or \"CIE 2000\", got \"" + method + "\"");
}

// f applied to every triple of `a`, GIL released; the result has a's shape.
py::array_t<double> map_triples(const py::array_t<double, py::array::c_style>& a,
                                const std::function<glm::dvec3(const glm::dvec3&)>& f) {
  std::vector<py::ssize_t> shape(a.shape(), a.shape() + a.ndim());
  py::array_t<double> out(shape);
  const double* in = a.data();
  double* o = out.mutable_data();
  const py::ssize_t n = a.size() / 3;
  {
    py::gil_scoped_release release;
    for (py::ssize_t i = 0; i < n; ++i) {
      const glm::dvec3 v = f({in[3 * i], in[3 * i + 1], in[3 * i + 2]});
      o[3 * i] = v.x;
      o[3 * i + 1] = v.y;
      o[3 * i + 2] = v.z;
    }
  }
  return out;
}

py::array_t<double> vector_array(const std::vector<double>& v) {
  py::array_t<double> out(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), out.mutable_data());
  return out;
}

std::vector<double> vector_of(const py::handle& value, const char* what) {
  if (!py::isinstance<py::array>(value) && !py::isinstance<py::sequence>(value))
    throw py::type_error(std::string(what) + " must be a 1-D array of numbers");
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(value);
  if (!a || a.ndim() != 1) throw py::value_error(std::string(what) + " must be 1-D");
  return {a.data(), a.data() + a.size()};
}

}  // namespace

void bind_color(py::module_& parent) {
  py::module_ m = parent.def_submodule("color", R"(Colour science on NumPy arrays (docs/python.md, docs/color.md).

Colour spaces meet in CIE XYZ relative to D65 with the white at Y = 100.)");

  m.def("spaces", &color_space_names, "The colour space names convert() knows, in a fixed order.");

  m.def(
      "convert",
      [](const py::handle& a, const std::string& source, const std::string& target, const std::string& gamut,
         const std::string& white) {
        require_color_space(source);
        require_color_space(target);
        ConvertOptions options;
        options.mapping = gamut_mapping_by_name(gamut);
        options.white = white_by_name(white);
        return map_triples(triples(a, "a"),
                           [&](const glm::dvec3& v) { return convert_color(v, source, target, options); });
      },
      py::arg("a"), py::arg("source"), py::arg("target"), py::arg("gamut") = "none", py::arg("white") = "D65",
      R"(Converts colours from space `source` to space `target`, like colour.convert(a, source, target).

a: any array whose last axis has length 3 (float or integer; computed in
float64). Returns a float64 array of the same shape. Spaces: see spaces()
("srgb" encoded 0..1, "srgb-linear", "xyz" (white Y = 100), "xyy", "lab",
"luv", "oklab", "hsv", ...). gamut: "none", "clip" or "desaturate" brings RGB
results into [0, 1] before encoding; white: the reference white of lab, luv
and their LCh forms, as an illuminant name ("D65", "D50", ...). Unknown names
raise valgus.Error.)");

  m.def(
      "delta_E",
      [](const py::handle& a, const py::handle& b, const std::string& method, double k_L, double k_C, double k_H,
         bool textiles) {
        if (!(k_L > 0 && k_C > 0 && k_H > 0)) throw py::value_error("k_L, k_C and k_H must be > 0");
        const auto difference = delta_e_method(method, {k_L, k_C, k_H}, textiles);
        py::module_ np = py::module_::import("numpy");
        const py::sequence both = np.attr("broadcast_arrays")(triples(a, "a"), triples(b, "b"));
        const auto x = py::array_t<double, py::array::c_style>::ensure(both[0]);
        const auto y = py::array_t<double, py::array::c_style>::ensure(both[1]);
        std::vector<py::ssize_t> shape(x.shape(), x.shape() + x.ndim() - 1);
        py::array_t<double> out(shape);
        const py::ssize_t n = x.size() / 3;
        const double *p = x.data(), *q = y.data();
        double* o = out.mutable_data();
        {
          py::gil_scoped_release release;
          for (py::ssize_t i = 0; i < n; ++i)
            o[i] = difference({p[3 * i], p[3 * i + 1], p[3 * i + 2]}, {q[3 * i], q[3 * i + 1], q[3 * i + 2]});
        }
        return out;
      },
      py::arg("a"), py::arg("b"), py::arg("method") = "CIE 2000", py::kw_only(), py::arg("k_L") = 1.0,
      py::arg("k_C") = 1.0, py::arg("k_H") = 1.0, py::arg("textiles") = false,
      R"(Colour difference between CIELAB colours, like colour.delta_E(a, b, method=...).

a, b: arrays with a last axis of 3 (L*, a*, b*), broadcast against each other.
Returns the differences, shape without the last axis (as `valgus color delta-e`).
method: "CIE 1976" (Euclidean), "CIE 1994" (a is the reference; graphic-arts
K1 = 0.045, K2 = 0.015) or "CIE 2000" (Sharma, Wu & Dalal 2005). k_L, k_C, k_H:
the parametric factors of 1994 and 2000; textiles=True: kL = 2 (and for 1994
K1 = 0.048, K2 = 0.014).)");

  m.def(
      "xy_to_CCT",
      [](const py::handle& xy, const std::string& method) {
        if (method != "Ohno 2013") throw py::value_error("method must be \"Ohno 2013\", got \"" + method + "\"");
        const auto a = tuples(xy, 2, "xy");
        std::vector<py::ssize_t> shape(a.shape(), a.shape() + a.ndim());
        py::array_t<double> out(shape);
        const double* in = a.data();
        double* o = out.mutable_data();
        const py::ssize_t n = a.size() / 2;
        {
          py::gil_scoped_release release;  // a valgus::Error unwinds through it, taking the GIL back
          for (py::ssize_t i = 0; i < n; ++i) {
            const Cct c = correlated_color_temperature({in[2 * i], in[2 * i + 1]});
            o[2 * i] = c.kelvin;
            o[2 * i + 1] = c.duv;
          }
        }
        return out;
      },
      py::arg("xy"), py::arg("method") = "Ohno 2013",
      R"(Correlated colour temperature and Duv of CIE 1931 chromaticities, like
colour.xy_to_CCT(xy, method="Ohno 2013").

xy: an array with a last axis of 2. Returns the same shape with (CCT in K,
Duv) in the last axis, as `valgus color cct` (Ohno 2013 on Planck's locus,
c2 = 1.4388e-2 m K, 1000-100000 K; Duv > 0 above the locus). A colour whose
nearest locus point is outside 1000-100000 K raises valgus.Error.)");

  m.def(
      "read_sds_from_csv_file",
      [](const std::string& path) {
        SpectralTable table;
        {
          py::gil_scoped_release release;
          table = load_spectral_csv(path);
        }
        py::dict out;
        for (std::size_t c = 0; c < table.columns.size(); ++c)
          out[py::str(table.columns[c])] = py::make_tuple(vector_array(table.wavelengths), vector_array(table.values[c]));
        return out;
      },
      py::arg("path"),
      R"(The spectra of a spectral CSV (the files `valgus color spectrum --column` and
`valgus color checker --chart` read), like colour.read_sds_from_csv_file(path).

Returns a dict, in column order: column name (the header's, or "column 2", ...)
-> (wavelengths_nm, values), both float64. Malformed files raise valgus.Error
naming the line.)");

  m.def(
      "illuminant",
      [](const std::string& name) {
        const Spectrum s = illuminant_by_name(name);
        return py::make_tuple(vector_array(s.wavelengths()), vector_array(s.values()));
      },
      py::arg("name"),
      R"(The relative spectral power of a CIE illuminant: (wavelengths_nm, values), both float64.

name: "D65", "D50", "A", "E" (CIE tables), "D55", "D75" (nominal daylights),
"D6000" (daylight at a CCT in K), "F1"-"F12" (CIE fluorescent), "LED-B1"-"LED-B5"
(CIE LED), "blackbody:T" (Planck at T kelvin).)");

  m.def(
      "observer",
      [](const std::string& name) {
        const Observer& o = observer_by_name(name);
        const std::vector<double>& w = o.x_bar.wavelengths();
        py::array_t<double> cmfs({static_cast<py::ssize_t>(w.size()), py::ssize_t(3)});
        auto c = cmfs.mutable_unchecked<2>();
        for (std::size_t i = 0; i < w.size(); ++i) {
          c(i, 0) = o.x_bar(w[i]);
          c(i, 1) = o.y_bar(w[i]);
          c(i, 2) = o.z_bar(w[i]);
        }
        return py::make_tuple(vector_array(w), cmfs);
      },
      py::arg("name") = "1931",
      R"(A CIE standard observer: (wavelengths_nm, cmfs) with cmfs of shape (N, 3) holding
x-bar, y-bar, z-bar at 1 nm from 360 to 830 nm. name: "1931" (or "2") or "1964" (or "10").)");

  m.def(
      "spectrum_to_xyz",
      [](const py::handle& wavelengths, const py::handle& values, const std::optional<std::string>& illuminant,
         const std::string& observer, double k) {
        if (!(k > 0)) throw py::value_error("k must be > 0");
        const std::vector<double> w = vector_of(wavelengths, "wavelengths"), v = vector_of(values, "values");
        const Spectrum s(w, v, recommended_interpolation(w));
        const Observer& o = observer_by_name(observer);
        const glm::dvec3 xyz = illuminant ? tristimulus_reflective(s, illuminant_by_name(*illuminant), o)
                                          : tristimulus_emissive(s, o, k);
        py::array_t<double> out(3);
        out.mutable_at(0) = xyz.x;
        out.mutable_at(1) = xyz.y;
        out.mutable_at(2) = xyz.z;
        return out;
      },
      py::arg("wavelengths"), py::arg("values"), py::arg("illuminant") = "D65", py::arg("observer") = "1931",
      py::arg("k") = kLuminousEfficacy,
      R"(CIE XYZ of a sampled spectrum by the CIE standard method (1 nm summation, 360-830 nm),
as colour.sd_to_XYZ does.

wavelengths (nm, increasing) and values: 1-D. With an illuminant name the
values are a reflectance (or transmittance) and XYZ is scaled so the perfect
reflector has Y = 100; illuminant=None treats them as an emitter's spectral
power in W/nm and returns XYZ in lumens (k = K_m = 683 lm/W by default; the
lecture's 680 as k=680). Percent data: pass values / 100. Sprague
interpolation on uniform grids of 6 or more samples, linear otherwise, ends
held. observer: "1931" or "1964".)");

  m.def(
      "colorchecker",
      [] {
        py::list patches;
        for (const ColorCheckerPatch& p : colorchecker_patches()) {
          py::dict d;
          d["number"] = p.number;
          d["name"] = p.name;
          d["wavelengths"] = vector_array(p.reflectance.wavelengths());
          d["reflectance"] = vector_array(p.reflectance.values());
          d["xyY_D50"] = py::make_tuple(p.xyy_d50.x, p.xyy_d50.y, p.xyy_d50.z);
          d["Lab_D50"] = py::make_tuple(p.lab_d50.x, p.lab_d50.y, p.lab_d50.z);
          d["sRGB_8bit"] = py::make_tuple(p.srgb_8bit.x, p.srgb_8bit.y, p.srgb_8bit.z);
          patches.append(d);
        }
        return patches;
      },
      R"(The 24 ColorChecker patches (BabelColor average, 2012): a list of dicts with
number, name, wavelengths, reflectance and the published xyY_D50, Lab_D50, sRGB_8bit.)");

  m.def(
      "chromaticity_diagram",
      [](const std::string& path, const std::vector<std::tuple<double, double, std::string>>& points,
         const std::vector<std::string>& gamuts, const std::string& legend, const std::string& observer, int width) {
        if (width < 200 || width > 8000) throw py::value_error("width must be from 200 to 8000");
        DiagramSpec spec;
        spec.observer = &observer_by_name(observer);
        for (const std::string& g : gamuts) spec.gamuts.push_back(&diagram_gamut_by_name(g));
        for (const auto& [x, y, label] : points) spec.points.push_back({{x, y}, label});
        spec.points_legend = legend;
        spec.width = width;
        py::gil_scoped_release release;
        write_image(path, draw_chromaticity_diagram(spec));
      },
      py::arg("path"), py::arg("points") = std::vector<std::tuple<double, double, std::string>>{},
      py::arg("gamuts") = std::vector<std::string>{"srgb"}, py::arg("legend") = "", py::arg("observer") = "1931",
      py::arg("width") = 900,
      R"(Draws the CIE xy chromaticity diagram (as `valgus color diagram`) to a PNG.

points: (x, y, label) tuples plotted as dots; gamuts: RGB space names outlined;
legend: the legend text for the points.)");
}

}  // namespace valgus::python
