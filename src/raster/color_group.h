#pragma once
// Gouraud and flat pixels sixteen at a time (issue 11): sixteen consecutive
// pixels of a tile row whose ids are empty or name plain-colour entries
// (Gouraud or lit flat, untextured: TileEntry::plain_color) are coloured
// together from the entries' colour planes (TileEntry::color; a flat
// entry's are constant), gathered lane by lane, with gouraud_color()'s
// operations in its order and nothing fused (-ffp-contract=off): the same
// bits as one gouraud_color() a pixel (for a flat entry, its colour). The scalar loop paid, per pixel, a
// chain of dependent loads (id, entry, material) and unpredictable branches
// on the entry's kind; here sixteen pixels take a few gathers.
// One copy per instruction set (color_group_kernel.h).
#include "raster/tile.h"

#include <cstdint>

namespace valgus::raster {

// Pixels lx .. lx + 15 of tile row ly (lx a multiple of 16), ids[0 .. 15]
// their ids: writes their colours to rgb[0 .. 47] (R G B a pixel; an empty
// pixel's three values are unspecified) and returns true, or returns false
// as soon as an id names an entry of another kind (rgb then partly written).
// all_plain: every entry is plain-colour, so the kinds need no check (the
// first gather of the check waited for the entries more than any other).
bool color_group(const TileEntry* entries, const std::uint32_t* ids, int lx, int ly, float* rgb, bool all_plain);

}  // namespace valgus::raster
