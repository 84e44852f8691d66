#pragma once
// The files of data/ compiled into the library (generated at build time by
// cmake/embed_data.cmake): path relative to data/, and the file's text.
#include <span>
#include <string_view>

namespace valgus::detail {

struct EmbeddedFile {
  std::string_view path;  // e.g. "spectra/cie1931_2deg_xyz_1nm.csv"
  std::string_view text;
};

const std::span<const EmbeddedFile> embedded_files();

}  // namespace valgus::detail
