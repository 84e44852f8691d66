#include "image/atomic_file.h"

#include <valgus/error.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <new>
#include <sys/stat.h>
#include <unistd.h>

namespace valgus {
namespace {

namespace fs = std::filesystem;

// The file that writing `path` should replace: symlinks followed (also a
// dangling one, whose target is then created).
fs::path final_target(const std::string& path) {
  fs::path target = path;
  for (int hops = 0; hops < 40; ++hops) {  // 40: the kernel's own limit on links in a path
    std::error_code ec;
    if (!fs::is_symlink(fs::symlink_status(target, ec))) return target;
    const fs::path link = fs::read_symlink(target, ec);
    if (ec) throw Error(path + ": cannot follow the symlink: " + ec.message());
    target = link.is_absolute() ? link : target.parent_path() / link;
  }
  throw Error(path + ": too many levels of symlinks");
}

// The writers name the file they were given: the user asked for `path`.
std::string with_path(std::string message, const std::string& temp, const std::string& path) {
  for (std::size_t at = message.find(temp); at != std::string::npos; at = message.find(temp, at + path.size())) {
    message.replace(at, temp.size(), path);
  }
  return message;
}

}  // namespace

void write_atomically(const std::string& path, const std::function<void(const std::string&)>& write) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw Error(path + ": is a directory");
  const std::string target = final_target(path).string();
  // The temporary sits beside the target so that rename() stays on one
  // file system and is atomic.
  std::string temp = target + ".tmp-XXXXXX";
  const int fd = mkstemp(temp.data());
  if (fd < 0) throw Error(path + ": cannot create file: " + std::strerror(errno));
  // mkstemp makes the file private (0600): an existing file keeps its bits,
  // a new one gets the usual 0666 & ~umask.
  struct stat existing {};
  if (stat(target.c_str(), &existing) == 0 && S_ISREG(existing.st_mode)) {
    fchmod(fd, existing.st_mode & 07777);
  } else {
    const mode_t mask = umask(0);
    umask(mask);
    fchmod(fd, 0666 & ~mask);
  }
  close(fd);
  try {
    write(temp);
  } catch (const Error& e) {
    std::remove(temp.c_str());
    throw Error(with_path(e.what(), temp, path));
  } catch (const std::bad_alloc&) {
    std::remove(temp.c_str());
    throw Error(path + ": out of memory while writing");
  } catch (...) {
    std::remove(temp.c_str());
    throw;
  }
  if (std::rename(temp.c_str(), target.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    std::remove(temp.c_str());
    throw Error(path + ": cannot write: " + reason);
  }
}

}  // namespace valgus
