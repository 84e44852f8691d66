#pragma once
// Outlines (docs/npr.md): after visibility, the feature edges of every
// outlined object (geometry/feature_edges.h: silhouettes for this view,
// creases, boundaries) are projected and drawn as anti-aliased lines of a
// width in pixels, depth-tested against the frame's depth buffer with a
// relative tolerance in eye depth, so that a line on the surface it belongs
// to survives while surfaces in front hide it (the surface depth is offset
// by its slope, as glPolygonOffset does, plus a small relative tolerance). Hidden parts are dropped or,
// with "hidden": "dashed", drawn dashed.
#include "raster/frame.h"
#include "raster/screen_edges.h"
#include "raster/tile.h"

#include <valgus/image.h>
#include <valgus/scene.h>

#include <vector>

namespace valgus::raster {

class OutlinePass {
 public:
  // Whether the scene has outlines; if so, sizes the depth buffer for a
  // width x height frame (supersampling: N times the image's, with line
  // widths and dashes scaled by N, so they keep their size in the image).
  bool begin(const Scene& scene, int width, int height);
  // Keeps a tile's resolved depths (called per tile, tiles in parallel).
  void store_depth(const TileBuffers& buffers, const TileRect& rect);
  // Keeps a tile's object ids and face normals when some object uses the
  // screen method (called beside store_depth).
  void store_ids(const Frame& frame, const TileBuffers& buffers, const TileRect& rect) {
    if (screen_on_) screen_.store(frame, buffers, rect);
  }
  // Draws every outlined object's lines into the shaded image.
  void draw(const Scene& scene, const Frame& frame, Image& image);
  void draw(const Scene& scene, const Frame& frame, SrgbImage& image);

 private:
  struct Ink {
    float visible = 0, hidden = 0;    // line coverage, the larger of overlapping lines
    std::uint32_t visible_object = 0, hidden_object = 0;
  };
  void draw_lines(const Scene& scene, const Frame& frame);
  // Clip-space ends of one edge to draw, and its object.
  struct Segment {
    glm::vec4 a, b;
    std::uint32_t object;
  };
  // Draws the rows [row0, row1) of a segment, listing new pixels in `touched`.
  void draw_segment(glm::vec4 a, glm::vec4 b, const OutlineStyle& style, std::uint32_t object, const Camera& camera,
                    int row0, int row1, std::vector<std::uint32_t>& touched);
  float eye_depth(float window_z, const Camera& camera) const;
  float offset_depth(int x, int y, float reach) const;
  void splat(float cx, float cy, const OutlineStyle& style, std::uint32_t object);

  int width_ = 0, height_ = 0;
  float pixel_scale_ = 1;  // frame pixels per image pixel
  std::vector<float> depth_;  // window depth of the whole frame
  std::vector<Ink> ink_;
  std::vector<std::uint32_t> touched_;  // pixels with ink, cleared after compositing
  std::vector<Segment> segments_;       // this frame's classified edges
  std::vector<std::vector<std::uint32_t>> band_touched_;
  std::vector<glm::vec3> normals_;
  std::vector<std::uint8_t> front_;
  std::vector<MeshEdge> scratch_edges_;
  ScreenEdges screen_;
  bool screen_on_ = false;
};

}  // namespace valgus::raster
