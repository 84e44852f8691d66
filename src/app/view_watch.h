#pragma once
// `valgus view` reloads when the scene file or one of its mesh files
// changes: their modification times and sizes are polled (no inotify: it is
// Linux-only and misses files replaced by rename on some editors' saves).
#include <filesystem>
#include <string>
#include <vector>

namespace valgus::app {

// The scene file and the mesh files it names (objects[i].mesh strings,
// relative to the scene's folder), read leniently from the JSON text: a
// file that does not parse yields only itself. A mesh file (`view
// model.obj`) is its own list; an OBJ's .mtl beside it is included.
std::vector<std::filesystem::path> watched_files(const std::string& input);

class FileWatch {
 public:
  explicit FileWatch(std::vector<std::filesystem::path> files);
  // True once after any file changed (time, size, appeared or vanished).
  bool changed();

 private:
  struct Stamp {
    bool exists = false;
    std::filesystem::file_time_type time{};
    std::uintmax_t size = 0;
    bool operator==(const Stamp&) const = default;
  };
  static Stamp stamp(const std::filesystem::path& file);
  std::vector<std::filesystem::path> files_;
  std::vector<Stamp> stamps_;
};

}  // namespace valgus::app
