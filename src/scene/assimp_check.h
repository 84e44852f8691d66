#pragma once
// Checks a mesh file that assimp will read (OBJ+MTL, STL, others) before
// assimp runs, for what assimp would do unasked: follow an OBJ's mtllib and
// an MTL's texture paths anywhere on the machine (and quote the lines of
// what it read there in its errors), and allocate several hundred bytes per
// face with no limit.
#include <valgus/scene_io.h>

#include <string>

namespace valgus {

// `ext`: the lower-case extension with its dot. Throws valgus::Error
// "path: ..." for a reference leaving the file's folder (file_access.h) or
// when importing would need more than options.memory_limit(). Returns the
// file's bytes (the OBJ smoothing-group scan reads them again).
std::string check_assimp_input(const std::string& path, const std::string& ext, const LoadOptions& options);

}  // namespace valgus
