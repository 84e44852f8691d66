// Which files `valgus view` watches, and the polling (view_watch.h).
#include "app/view_watch.h"

#include <valgus/scene_io.h>

#include <nlohmann/json.hpp>

#include <fstream>
#include <iterator>

namespace valgus::app {

namespace fs = std::filesystem;

std::vector<fs::path> watched_files(const std::string& input) {
  std::vector<fs::path> files{input};
  if (is_model_file(input)) {
    fs::path mtl = input;
    mtl.replace_extension(".mtl");
    if (fs::exists(mtl)) files.push_back(mtl);
    return files;
  }
  std::ifstream in(input, std::ios::binary);
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  const nlohmann::json doc = nlohmann::json::parse(text, nullptr, false);
  if (!doc.is_object() || !doc.contains("objects") || !doc["objects"].is_array()) return files;
  const fs::path base = fs::path(input).parent_path();
  for (const nlohmann::json& object : doc["objects"]) {
    if (object.is_object() && object.contains("mesh") && object["mesh"].is_string()) {
      const fs::path mesh = object["mesh"].get<std::string>();
      files.push_back(mesh.is_absolute() ? mesh : base / mesh);
    }
  }
  return files;
}

FileWatch::FileWatch(std::vector<fs::path> files) : files_(std::move(files)) {
  for (const fs::path& f : files_) stamps_.push_back(stamp(f));
}

FileWatch::Stamp FileWatch::stamp(const fs::path& file) {
  std::error_code ec;
  Stamp s;
  s.time = fs::last_write_time(file, ec);
  if (ec) return {};
  s.size = fs::file_size(file, ec);
  s.exists = !ec;
  return s;
}

bool FileWatch::changed() {
  bool any = false;
  for (std::size_t i = 0; i < files_.size(); ++i) {
    const Stamp now = stamp(files_[i]);
    if (!(now == stamps_[i])) {
      stamps_[i] = now;
      any = true;
    }
  }
  return any;
}

}  // namespace valgus::app
