#pragma once
// For the loaders that take a path (assimp reads files, not memory): the
// fuzz input written to a file in a private folder of this process, under
// /dev/shm when there is one, so that each execution costs no disk I/O.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

namespace valgus::fuzz {

inline std::string write_input(const std::uint8_t* data, std::size_t size, const std::string& name) {
  static const std::filesystem::path dir = [] {
    const std::filesystem::path base = std::filesystem::exists("/dev/shm") ? "/dev/shm" : "/tmp";
    std::filesystem::path d = base / ("valgus-fuzz-" + std::to_string(getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  const std::string path = (dir / name).string();
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data), size);
  return path;
}

// Generous for the small inputs fuzzing makes, small enough that the memory
// estimates (not libFuzzer's -rss_limit_mb) stop a file that asks for a lot.
inline constexpr std::uint64_t kFuzzMemory = 256ull << 20;

}  // namespace valgus::fuzz
