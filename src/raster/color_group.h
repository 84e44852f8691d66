#pragma once
// Gouraud and flat pixels sixteen at a time (issue 11): sixteen consecutive
// pixels of a tile row whose ids are empty or name plain-colour entries
// (Gouraud or lit flat, untextured: TileEntry::plain_color) are coloured
// together from the entries' colour planes (TileEntry::color; a flat
// entry's are constant), with gouraud_color()'s operations in its order and
// nothing fused (-ffp-contract=off): the same bits as one gouraud_color() a
// pixel (for a flat entry, its colour). The scalar loop paid, per pixel, a
// chain of dependent loads (id, entry, material) and unpredictable branches
// on the entry's kind; here each pixel loads its planes as three vectors,
// and eight pixels share one division.
// One copy per instruction set (color_group_kernel.h).
#include "raster/tile.h"

#include <cstdint>

namespace valgus::raster {

// The groups of sixteen pixels of tile row ly, ids[0 .. width) its ids:
// group g (pixels 16 g .. 16 g + 15) is coloured when every id of it is
// empty or names a plain-colour entry, its colours written to
// rgb[48 g .. 48 g + 47] (R G B a pixel; an empty pixel's three values are
// unspecified). Returns the coloured groups, bit g for group g; the other
// groups' rgb may be partly written. ids is read up to the last group's
// end. all_plain: every entry is plain-colour, so the kinds need no check
// (the check waited for the entries more than anything else). One call a
// row, not a group: the call through the instruction-set dispatch was a
// sixth of a group's cost.
std::uint32_t color_groups(const TileEntry* entries, const std::uint32_t* ids, int width, int ly, float* rgb,
                           bool all_plain);

}  // namespace valgus::raster
