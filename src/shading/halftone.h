#pragma once
// Amplitude-modulated halftone: round dots on a screen of cells `cell` pixels
// apart, turned 45 degrees (the printers' angle for black). A point is inked
// when its threshold, the area of the disc about the cell centre through it
// clipped to the cell, is below the darkness d; the inked area of every cell
// is then exactly d, for any d in [0, 1] (dots grow until they meet, then
// the paper left between them shrinks).
namespace valgus::shading {

// Area of a disc of radius r (cell units) about the centre of the unit
// square, clipped to the square.
float disc_in_square_area(float r);

// Ink coverage of pixel (x, y) (its centre at x + 1/2, y + 1/2) at darkness
// d, averaged over 4 x 4 samples in the pixel.
float halftone_coverage(float darkness, float x, float y, float cell);

}  // namespace valgus::shading
