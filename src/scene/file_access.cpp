#include "scene/file_access.h"

#include <valgus/error.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace valgus {

namespace fs = std::filesystem;

void check_readable_file(const std::string& path) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (status.type() == fs::file_type::not_found) throw Error(path + ": no such file");
  if (status.type() == fs::file_type::directory) throw Error(path + ": is a directory, not a file");
  // Devices and pipes could block or never end.
  if (status.type() != fs::file_type::regular) {
    throw Error(path + ": " + (ec ? "cannot be read: " + ec.message() : std::string("is not a regular file")));
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot be read: " + std::strerror(errno));
}

std::string read_file(const std::string& path) {
  check_readable_file(path);
  std::ifstream in(path, std::ios::binary);
  // Sized up front: a string grown by doubling would hold up to twice a
  // big mesh file at the peak of loading.
  std::string bytes;
  std::error_code ec;
  if (const auto size = fs::file_size(path, ec); !ec) bytes.reserve(size);
  bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  if (in.bad()) throw Error(path + ": cannot be read: " + std::strerror(errno));
  return bytes;
}

}  // namespace valgus
