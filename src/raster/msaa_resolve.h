#pragma once
// The multisampled tile's resolve (docs/design.md, "Multisampling"): each
// distinct triangle among a pixel's samples is shaded once, at the pixel
// centre, and the pixel is the box-filtered mean over its samples in linear
// light (covered samples carry their triangle's colour, the others the
// background), encoded to sRGB only after.
#include "raster/frame.h"
#include "raster/tile.h"

#include <valgus/image.h>

namespace valgus::raster {

void resolve_multisampled(const Frame& frame, TileBuffers& buffers, const TileRect& rect, Image& image);
void resolve_multisampled(const Frame& frame, TileBuffers& buffers, const TileRect& rect, SrgbImage& image);

}  // namespace valgus::raster
