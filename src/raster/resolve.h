#pragma once
#include "raster/frame.h"
#include "raster/tile.h"

#include <valgus/image.h>

namespace valgus::raster {

// Writes the tile's pixels into the image: background where nothing is
// visible, else the visible triangle shaded in its object's mode; into an
// SrgbImage as 8-bit sRGB codes.
void resolve_tile(const Frame& frame, TileBuffers& buffers, const TileRect& rect, Image& image);
void resolve_tile(const Frame& frame, TileBuffers& buffers, const TileRect& rect, SrgbImage& image);
// Lights the tile's flat entries (their colour planes, flat_color()), for the triangles
// that won pixels. resolve_tile does it itself; a multisampled tile once,
// before shading its layers.
void light_flat_entries(const Frame& frame, TileBuffers& buffers);
// Shades the pixels buffers.id names into buffers.color (linear RGB, tile
// local), leaving the others as they are; the flat entries already lit
// (light_flat_entries).
void shade_tile(const Frame& frame, TileBuffers& buffers, const TileRect& rect);

}  // namespace valgus::raster
