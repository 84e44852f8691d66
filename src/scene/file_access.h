#pragma once
// Opening input files with one-line errors that say what is wrong with them,
// and the file-access policy for paths written inside model files
// (docs/robustness.md).
#include "io/input_file.h"

#include <valgus/scene_io.h>

#include <string>

namespace valgus {

// Throws valgus::Error "path: no such file", "path: is a directory, not a
// file", "path: is not a regular file" or "path: cannot be read: <reason>".
inline void check_readable_file(const std::string& path) { check_regular_file(path); }

// The whole file, after check_readable_file; a file bigger than the memory
// limit is an error before anything is allocated.
std::string read_file(const std::string& path, const LoadOptions& options = {});

// The file that `reference` (a path written inside the file `model`: a glTF
// uri, already percent-decoded, an OBJ mtllib, a texture) names, resolved
// against the model's folder. Unless options.allow_outside_paths, a reference
// that is absolute, climbs out with "..", or reaches outside through a
// symlink throws valgus::Error "<where>: "<reference>" leaves the folder of
// <model> ...", quoting `as_written` when given (the uri before decoding).
// The message never says whether the outside file exists.
std::string resolve_reference(const std::string& model, const std::string& reference, const std::string& where,
                              const LoadOptions& options, const std::string& as_written = "");

}  // namespace valgus
