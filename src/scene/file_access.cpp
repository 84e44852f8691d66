#include "scene/file_access.h"

#include <valgus/error.h>

#include <filesystem>
#include <unistd.h>

namespace valgus {

namespace fs = std::filesystem;

std::uint64_t default_max_memory() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || page <= 0) return 4ull << 30;  // unknown: a common laptop's half
  return static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page) / 2;
}

std::uint64_t LoadOptions::memory_limit() const { return max_memory ? max_memory : default_max_memory(); }

std::string read_file(const std::string& path, const LoadOptions& options) {
  return read_regular_file(path, options.memory_limit(),
                           "the memory limit of " + format_bytes(options.memory_limit()) + " (--max-memory)");
}

namespace {

// True when `inner` is `folder` or lies below it (both canonical).
bool is_within(const fs::path& folder, const fs::path& inner) {
  auto f = folder.begin(), i = inner.begin();
  for (; f != folder.end(); ++f, ++i) {
    if (i == inner.end() || *f != *i) return false;
  }
  return true;
}

}  // namespace

std::string resolve_reference(const std::string& model, const std::string& reference, const std::string& where,
                              const LoadOptions& options, const std::string& as_written) {
  // assimp turns backslashes into slashes on every system: so does the check.
  std::string written = reference;
  for (char& c : written) {
    if (c == '\\') c = '/';
  }
  const fs::path folder = fs::path(model).parent_path();
  const fs::path resolved = folder / written;
  if (options.allow_outside_paths) return resolved.string();
  const auto refuse = [&](const std::string& why) {
    throw Error(where + ": \"" + (as_written.empty() ? reference : as_written) + "\" " + why + " (--allow-outside-paths allows it)");
  };
  if (fs::path(written).is_absolute()) refuse("is an absolute path; model files may only name files in their folder");
  // Lexically first: "a/../../b" leaves even when a does not exist.
  const fs::path lexical = fs::path(written).lexically_normal();
  if (!lexical.empty() && *lexical.begin() == "..") refuse("leaves the folder of " + model);
  // Then through symlinks, on the files as they are.
  std::error_code ec;
  // Absolute first: weakly_canonical leaves a relative path with no
  // existing prefix relative.
  const fs::path real_folder = fs::weakly_canonical(fs::absolute(folder.empty() ? fs::path(".") : folder, ec), ec);
  const fs::path real_file = fs::weakly_canonical(fs::absolute(resolved, ec), ec);
  if (!ec && !is_within(real_folder, real_file)) refuse("leaves the folder of " + model + " through a symlink");
  return resolved.string();
}

}  // namespace valgus
