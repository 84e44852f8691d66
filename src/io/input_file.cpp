#include "io/input_file.h"

#include <valgus/error.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace valgus {
namespace {

// Closes the descriptor on every path out, errors included.
struct Descriptor {
  int fd;
  explicit Descriptor(int f) : fd(f) {}
  Descriptor(Descriptor&& other) noexcept : fd(other.fd) { other.fd = -1; }
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  ~Descriptor() {
    if (fd >= 0) close(fd);
  }
};

std::string reason() { return std::strerror(errno); }

// Opens without blocking (a FIFO would wait for a writer) and checks, with
// fstat on the opened descriptor, that the file checked is the file read.
Descriptor open_regular(const std::string& path, struct stat& st) {
  Descriptor file{open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC)};
  if (file.fd < 0) {
    if (errno == ENOENT || errno == ENOTDIR) throw Error(path + ": no such file");
    throw Error(path + ": cannot be read: " + reason());
  }
  if (fstat(file.fd, &st) != 0) throw Error(path + ": cannot be read: " + reason());
  if (S_ISDIR(st.st_mode)) throw Error(path + ": is a directory, not a file");
  if (!S_ISREG(st.st_mode)) throw Error(path + ": is not a regular file");
  return file;
}

}  // namespace

void check_regular_file(const std::string& path) {
  struct stat st {};
  open_regular(path, st);  // opening (not only stat) also finds missing read permission
}

std::string read_regular_file(const std::string& path, std::uint64_t max_bytes, const std::string& limit) {
  struct stat st {};
  const Descriptor file = open_regular(path, st);
  const auto size = static_cast<std::uint64_t>(st.st_size);
  if (size > max_bytes) {
    throw Error(path + ": is " + format_bytes(size) + ", more than " +
                (limit.empty() ? "the " + format_bytes(max_bytes) + " allowed" : limit));
  }
  std::string bytes(size, '\0');
  std::size_t done = 0;
  while (done < size) {
    const ssize_t n = read(file.fd, bytes.data() + done, size - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw Error(path + ": cannot be read: " + reason());
    if (n == 0) break;  // shrank while we read: keep what is there
    done += static_cast<std::size_t>(n);
  }
  bytes.resize(done);
  return bytes;
}

std::optional<std::string> read_line(std::istream& in, std::size_t max_chars, const std::string& where) {
  std::string line;
  std::istream::sentry ok(in, true);
  if (!ok) return std::nullopt;
  std::streambuf& buf = *in.rdbuf();
  for (int c = buf.sbumpc();; c = buf.sbumpc()) {
    if (c == std::char_traits<char>::eof()) {
      in.setstate(std::ios::eofbit);
      if (line.empty()) {
        in.setstate(std::ios::failbit);
        return std::nullopt;
      }
      return line;
    }
    if (c == '\n') return line;
    if (line.size() == max_chars) throw Error(where + ": longer than " + std::to_string(max_chars) + " characters");
    line.push_back(static_cast<char>(c));
  }
}

std::string format_bytes(std::uint64_t bytes) {
  char text[32];
  if (bytes < 1024) {
    std::snprintf(text, sizeof text, "%llu bytes", static_cast<unsigned long long>(bytes));
  } else if (bytes < (1ull << 20)) {
    std::snprintf(text, sizeof text, "%.1f KiB", bytes / 1024.0);
  } else if (bytes < (1ull << 30)) {
    std::snprintf(text, sizeof text, "%.1f MiB", bytes / 1048576.0);
  } else {
    std::snprintf(text, sizeof text, "%.1f GiB", bytes / 1073741824.0);
  }
  return text;
}

}  // namespace valgus
