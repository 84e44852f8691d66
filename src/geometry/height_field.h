#pragma once
// A height field as a grid mesh: sample (i, j) of a W x H map becomes the
// vertex (x, h, z) with x from -a/2 to a/2 left to right and z from -b/2 to
// b/2 top row to bottom row (north, -z, at the top of the image), where the
// longer side spans 1 (a = (W-1)/max(W-1, H-1), b likewise) and h is the
// sample. Object scale sets the real size and the vertical exaggeration.
// Two triangles per grid cell, counter-clockwise seen from above (+y).
#include <valgus/mesh.h>

#include <vector>

namespace valgus {

Mesh height_field_mesh(int width, int height, const std::vector<float>& samples);

}  // namespace valgus
