#pragma once
// OBJ smoothing groups (`s 1`, `s off`), which assimp 5.2 reads and drops:
// a pre-scan of the OBJ text gives each triangle assimp delivers the group
// of the face it came from, so that crease_normals.cpp can smooth within
// groups only (docs/scene-format.md, "OBJ smoothing groups").
#include <valgus/mesh.h>

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace valgus {

struct ObjSmoothing {
  // Per triangle of the imported mesh: the smoothing group of its face
  // (0 = off). Empty when the file has no `s` statement or the faces could
  // not be matched to assimp's triangles.
  std::vector<std::uint32_t> groups;
  // The file has `s` statements but assimp's triangles are not the file's
  // faces in file order (a count or a corner position differs).
  bool unmatched = false;
};

// `text`: the OBJ file; `mesh`: what assimp made of it (positions in the
// file's space, triangles in import order). Faces are matched in file order
// (assimp keeps it: objects, then material runs, then faces, each polygon
// triangulated into consecutive triangles), checked by position: every
// corner of a triangle must be a corner of its face.
ObjSmoothing obj_smoothing_groups(std::string_view text, const Mesh& mesh);

}  // namespace valgus
