#pragma once
// Non-photorealistic styles (docs/npr.md): the toon and Gooch reflection
// models, map shading of height fields, screen-space art (hatching by tonal
// art maps, halftone) and outlines. Part of a Material (model, art) or an
// Object (outline).
#include <glm/glm.hpp>

#include <vector>

namespace valgus {

enum class NprModel { none, toon, gooch, map };

// Cel shading. The diffuse tone is looked up, nearest sample, in `ramp` at
// u = (1 + n.l) / 2: entry k of M covers u in [k/M, (k+1)/M). `bands: N`
// makes the ramp of N greys (k + 1)/N, thresholds at n.l = 2k/N - 1.
struct ToonStyle {
  std::vector<glm::vec3> ramp{glm::vec3(0.5f), glm::vec3(1.0f)};
  float specular_threshold = 0.5f;  // highlight k_s where (n.h)^shininess >= this
  glm::vec3 rim_color{0, 0, 0};     // added where n.v <= rim_threshold
  float rim_threshold = 0.3f;
};

// Gooch et al. 1998: k_blue = (0, 0, b), k_yellow = (y, y, 0),
// k_cool = k_blue + alpha k_d, k_warm = k_yellow + beta k_d. The paper's
// values are the defaults.
struct GoochStyle {
  float b = 0.4f, y = 0.4f, alpha = 0.2f, beta = 0.6f;
};

// A stop of a hypsometric ramp: colour at a height (world y).
struct HeightStop {
  float height;
  glm::vec3 color;
};

// Cartographic shading of height fields: hypsometric colour by height times
// hill shading from a sun at the cartographers' standard azimuth 315 deg
// (north-west, clockwise from north = -z) and altitude 45 deg; contour lines
// of constant screen width, every index_every-th an index contour.
struct MapStyle {
  std::vector<HeightStop> ramp{{0.0f, {0.06f, 0.30f, 0.10f}},
                               {0.35f, {0.45f, 0.55f, 0.20f}},
                               {0.7f, {0.42f, 0.25f, 0.12f}},
                               {1.0f, {0.95f, 0.95f, 0.95f}}};
  float sun_azimuth_deg = 315, sun_altitude_deg = 45;
  float hillshade = 1;               // 0: flat colour, 1: full hill shading
  float contour_interval = 0;        // 0: no contours
  float contour_width_px = 1;
  int index_every = 5;               // 0: no index contours
  float index_width_px = 2;
  glm::vec3 contour_color{0.15f, 0.08f, 0.03f};
  // Index contours carry their height as a label, upright, along the line,
  // which has a gap under it (raster/contour_labels.h).
  bool labels = true;
  float label_size_px = 12;     // em size of the label text
  float label_spacing_px = 300; // least distance between labels of one contour
  float label_scale = 1;        // label text = height times this (map units)
};

enum class ArtStyle { none, hatching, halftone };

// Screen-space art applied to the shaded colour: ink covers a fraction
// 1 - Y of the pixel's neighbourhood, Y the shaded luminance in [0, 1].
struct ArtParams {
  ArtStyle style = ArtStyle::none;
  glm::vec3 ink{0, 0, 0};
  glm::vec3 paper{1, 1, 1};
  float cell_px = 6;  // halftone: dot spacing in pixels
  float scale = 4;    // hatching: texture repeats per world unit
};

struct NprStyle {
  NprModel model = NprModel::none;
  ToonStyle toon;
  GoochStyle gooch;
  MapStyle map;
  ArtParams art;
};

// mesh: the mesh's feature edges drawn as lines (hidden lines possible);
// screen: discontinuities of the frame's depth, normal and object-id
// buffers (faster, visible edges only).
enum class OutlineMethod { mesh, screen };

// Outlines drawn after visibility.
struct OutlineStyle {
  bool enabled = false;
  OutlineMethod method = OutlineMethod::mesh;
  float width_px = 1.5f;
  glm::vec3 color{0, 0, 0};
  bool silhouette = true, crease = true, boundary = true;
  float crease_angle_deg = 30;  // crease where the face normals differ by more
  bool hidden_dashed = false;   // hidden edges as dashes (technical drawing)
  float dash_px = 6;            // dash and gap length on screen
  // A line survives the depth test when its eye depth is at most the
  // surface's (pushed back by its depth slope over the line's reach) times
  // (1 + depth_tolerance).
  float depth_tolerance = 0.002f;
  // Screen method: a depth discontinuity where each pixel's tangent plane
  // misses its neighbour's point by more than this fraction of its distance.
  float depth_jump = 0.02f;
};

}  // namespace valgus
