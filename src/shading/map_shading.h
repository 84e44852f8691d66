#pragma once
// Cartographic shading of height fields (docs/npr.md).
//  * Sun direction from azimuth (degrees clockwise from north, north = -z,
//    east = +x) and altitude (degrees above the horizon, up = +y).
//  * Hill shading is Lambert's cosine with that sun, max(n . sun, 0): the
//    same value as the GIS formula cos Z cos S + sin Z sin S cos(Az - A).
//  * Hypsometric colour: linear interpolation between height stops (linear
//    RGB), clamped to the end stops.
#include <valgus/npr.h>

#include <glm/glm.hpp>

namespace valgus::shading {

glm::vec3 sun_direction(float azimuth_deg, float altitude_deg);

inline float hillshade(const glm::vec3& n, const glm::vec3& sun) { return std::max(glm::dot(n, sun), 0.0f); }

glm::vec3 hypsometric(const std::vector<HeightStop>& ramp, float height);

// Colour of a map point: hypsometric(height) * ((1 - s) + s hillshade).
inline glm::vec3 shade_map(const MapStyle& style, const glm::vec3& sun, const glm::vec3& n, float height) {
  return hypsometric(style.ramp, height) * ((1.0f - style.hillshade) + style.hillshade * hillshade(n, sun));
}

// Ink coverage of contour lines at a point of the given height whose screen
// gradient has length `height_per_px`: the distance to the nearest contour
// (a multiple of the interval) in pixels is |h - k interval| / height_per_px,
// and a line of width w covers clamp(w/2 + 1/2 - distance, 0, 1) (a box
// filter of one pixel), so lines keep their width on screen at any slope.
// Every index_every-th contour (k a multiple of it) is drawn index_width_px wide.
float contour_coverage(const MapStyle& style, float height, float height_per_px);

}  // namespace valgus::shading
