#include "raster/setup.h"

#include "raster/clip.h"
#include "raster/setup_block.h"
#include "raster/transform.h"

#include <algorithm>
#include <utility>

namespace valgus::raster {
namespace {

struct TriangleSource {
  const ObjectFrame* object;
  std::uint32_t object_index;
  std::uint32_t triangle;
  glm::uvec3 vertices;
  std::uint32_t material;
  bool double_sided;
};

// The tiles of a box over several, one bin entry each (bin's slow path,
// out of line so that the common one-tile case inlines into the loops).
[[gnu::noinline]] void bin_tiles(const TileGrid& grid, SetupChunk& chunk, int tx0, int ty0, int tx1, int ty1,
                                 std::uint32_t ref) {
  for (int ty = ty0; ty <= ty1; ++ty)
    for (int tx = tx0; tx <= tx1; ++tx) chunk.bins[ty * grid.tiles_x + tx].push_back(ref);
}

// Adds the bin entry `ref` to every tile the box touches.
inline void bin(const TileGrid& grid, SetupChunk& chunk, const PixelBox& box, std::uint32_t ref) {
  ++chunk.binned;
  // The box lies in the image: unsigned division by the tile size is a shift.
  const auto tile = [](int pixel) { return static_cast<int>(static_cast<unsigned>(pixel) / kTileSize); };
  const int tx0 = tile(box.min_x), tx1 = tile(box.max_x), ty0 = tile(box.min_y), ty1 = tile(box.max_y);
  if (tx0 == tx1 && ty0 == ty1)  // most triangles of a dense mesh
    chunk.bins[ty0 * grid.tiles_x + tx0].push_back(ref);
  else
    bin_tiles(grid, chunk, tx0, ty0, tx1, ty1, ref);
}

// Culls one projected triangle and bins it into the tiles its box touches
// under the bin entry `ref`. Returns false if culled.
bool emit(const Frame& f, const TileGrid& grid, SetupChunk& chunk, const TriangleSource& src,
          const ScreenVertex& v0, const ScreenVertex& v1, const ScreenVertex& v2, std::uint32_t ref,
          const ClipBary* bary) {
  const std::int64_t area2 = edge_function(v0.x, v0.y, v1.x, v1.y, v2.x, v2.y);
  if (area2 == 0) return false;
  const bool back = area2 < 0;
  if (back && !src.double_sided) return false;
  const bool multisample = f.samples > 1;
  const PixelBox box = multisample ? sample_box(v0, v1, v2, f.width, f.height) : pixel_box(v0, v1, v2, f.width, f.height);
  if (box.empty()) return false;  // covers no pixel centre (no sample)
  // A triangle less than 2 pixels across (most sub-pixel triangles) is
  // tested against its at most 2 x 2 pixel centres here, so that one covering none
  // never reaches a bin: cheaper than re-reading it in a tile's rasterizer.
  // (Multisampled, the rasterizer tests its samples.)
  constexpr std::int32_t small = 2 * kSubpixel;
  if (!multisample && std::max({v0.x, v1.x, v2.x}) - std::min({v0.x, v1.x, v2.x}) < small &&
      std::max({v0.y, v1.y, v2.y}) - std::min({v0.y, v1.y, v2.y}) < small &&
      !covers_any_centre(v0, back ? v2 : v1, back ? v1 : v2, box.min_x, box.min_y, box.max_x, box.max_y))
    return false;
  if (bary) {
    // Stored in raster order: a back face swaps vertices 1 and 2.
    ref = kClippedBit | static_cast<std::uint32_t>(chunk.clipped.size());
    chunk.clipped.push_back({{v0, back ? v2 : v1, back ? v1 : v2},
                             {(*bary)[0], (*bary)[back ? 2 : 1], (*bary)[back ? 1 : 2]},
                             src.object_index, src.triangle, back});
  }
  bin(grid, chunk, box, ref);
  return true;
}

// The slow path: a triangle with a vertex behind the near plane, beyond the
// far plane or outside the guard band is cut into a convex polygon and
// fanned into sub-triangles.
bool emit_clipped(const Frame& f, const TileGrid& grid, SetupChunk& chunk, const TriangleSource& src,
                  std::uint32_t planes) {
  // Clip coordinates are recomputed here, exactly as the vertex stage did,
  // rather than kept per vertex for the few triangles that need them.
  const std::vector<glm::vec3>& p = src.object->mesh->positions;
  const glm::mat4& mvp = src.object->mvp;
  ClipVertex poly[kMaxClipVertices];
  const int n = clip_triangle(mvp * glm::vec4(p[src.vertices.x], 1.0f), mvp * glm::vec4(p[src.vertices.y], 1.0f),
                              mvp * glm::vec4(p[src.vertices.z], 1.0f), planes, poly);
  if (n < 3) return false;
  // Corners of the original triangle that survive the cut take the vertex
  // stage's projection, bit for bit, so that the edges they share with
  // unclipped neighbours stay watertight.
  const std::uint32_t* original = &src.vertices.x;
  ScreenVertex screen[kMaxClipVertices];
  for (int i = 0; i < n; ++i) {
    const glm::vec3& b = poly[i].bary;
    const int corner = b == glm::vec3(1, 0, 0) ? 0 : b == glm::vec3(0, 1, 0) ? 1 : b == glm::vec3(0, 0, 1) ? 2 : -1;
    const ScreenVertex* kept = corner >= 0 ? &f.screen[src.object->vertex_base + original[corner]] : nullptr;
    screen[i] = kept && kept->outcode() == 0 ? *kept : project(poly[i].clip, f.width, f.height);
  }
  bool any = false;
  for (int i = 1; i + 1 < n; ++i) {
    const ClipBary bary = {poly[0].bary, poly[i].bary, poly[i + 1].bary};
    any |= emit(f, grid, chunk, src, screen[0], screen[i], screen[i + 1], 0, &bary);
  }
  return any;
}

}  // namespace

void setup_chunk(const Frame& frame, const TileGrid& grid, SetupChunk& chunk) {
  chunk.clipped.clear();
  chunk.bins.resize(grid.count());
  for (auto& bin : chunk.bins) bin.clear();
  chunk.culled = 0;
  chunk.binned = 0;

  // The objects overlapping the chunk's range, each walked with its
  // constants hoisted out of the triangle loop.
  auto object = std::upper_bound(frame.objects.begin(), frame.objects.end(), chunk.first,
                                 [](std::uint64_t t, const ObjectFrame& o) { return t < o.triangle_base; });
  for (std::size_t oi = static_cast<std::size_t>(object - frame.objects.begin()) - 1;
       oi < frame.objects.size() && frame.objects[oi].triangle_base < chunk.last; ++oi) {
    const ObjectFrame& o = frame.objects[oi];
    const Mesh& mesh = *o.mesh;
    const ScreenVertex* screen = frame.screen.data() + o.vertex_base;
    const std::uint64_t begin = std::max(chunk.first, o.triangle_base) - o.triangle_base;
    const std::uint64_t end = std::min<std::uint64_t>(chunk.last - o.triangle_base, mesh.triangles.size());
    const bool per_triangle_material = !mesh.triangle_material.empty();
    TriangleSource src{&o, static_cast<std::uint32_t>(oi), 0, {}, o.material,
                       frame.materials[o.material].double_sided};
    // The scalar path, for what the SIMD kernel leaves: per-triangle
    // materials, clipping, very large triangles, a block's last few.
    const auto one_triangle = [&](std::uint64_t local) {
      const glm::uvec3 tri = mesh.triangles[local];
      const ScreenVertex& v0 = screen[tri.x];
      const ScreenVertex& v1 = screen[tri.y];
      const ScreenVertex& v2 = screen[tri.z];
      if (v0.outcode() & v1.outcode() & v2.outcode()) {  // wholly outside one plane
        ++chunk.culled;
        return;
      }
      src.triangle = static_cast<std::uint32_t>(local);
      src.vertices = tri;
      if (per_triangle_material) {
        src.material = mesh.triangle_material[local];
        src.double_sided = frame.materials[src.material].double_sided;
      }
      const std::uint32_t crossing = v0.outcode() | v1.outcode() | v2.outcode();
      const bool kept = crossing ? emit_clipped(frame, grid, chunk, src, crossing)
                                 : emit(frame, grid, chunk, src, v0, v1, v2,
                                        static_cast<std::uint32_t>(o.triangle_base + local - chunk.first), nullptr);
      if (!kept) ++chunk.culled;
    };
    std::uint64_t local = begin;
    if (!per_triangle_material) {
      std::uint32_t offset[kSetupBlock];
      std::int32_t min_x[kSetupBlock], min_y[kSetupBlock], max_x[kSetupBlock], max_y[kSetupBlock];
      SetupBlock block{nullptr, 0, screen, frame.width, frame.height, !src.double_sided, frame.samples > 1,
                       offset, min_x, min_y, max_x, max_y, 0, 0};
      while (local < end) {
        block.triangles = mesh.triangles.data() + local;
        block.count = static_cast<int>(std::min<std::uint64_t>(kSetupBlock, end - local));
        setup_block(block);
        chunk.culled += static_cast<std::uint64_t>(block.processed - block.kept);
        for (int k = 0; k < block.kept; ++k) {
          const std::uint32_t j = offset[k];
          if (min_x[j] == kScalarPath)
            one_triangle(local + j);
          else
            bin(grid, chunk, {min_x[j], min_y[j], max_x[j], max_y[j]},
                static_cast<std::uint32_t>(o.triangle_base + local + j - chunk.first));
        }
        for (std::uint64_t t = local + block.processed; t < local + block.count; ++t) one_triangle(t);
        local += block.count;
      }
    }
    for (; local < end; ++local) one_triangle(local);
  }
}

}  // namespace valgus::raster
