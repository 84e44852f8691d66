#pragma once
// Running the built `valgus` command from tests.
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

namespace valgus::testing {

struct CommandResult {
  int status;
  std::string output;  // stdout (run_valgus adds stderr to it)
};

// Runs one /bin/sh command line; `output` is what it wrote to stdout.
inline CommandResult run_shell(const std::string& command) {
  CommandResult result{-1, {}};
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return result;
  std::array<char, 4096> buffer;
  size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) result.output.append(buffer.data(), n);
  const int raw = pclose(pipe);
  result.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return result;
}

inline CommandResult run_valgus(const std::string& args) {
  return run_shell(std::string(VALGUS_BINARY) + " " + args + " 2>&1");
}

// `text` in single quotes for /bin/sh.
inline std::string shell_quote(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

inline std::string read_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline void write_bytes(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

// `valgus render ARGS` run from folder `cwd` after `setup` (a shell command
// such as "umask 022"), stopped after 20 s so that a hang fails the test
// (status 124) instead of blocking it. stderr is kept apart from stdout, in a
// file beside `cwd` so that `cwd` holds only what the command wrote.
struct RenderRun {
  int status;
  std::string out, err;
};

// `quiet` adds --quiet, so that a success leaves stderr empty (without it
// render prints one "wrote ..." line).
inline RenderRun run_render(const std::filesystem::path& cwd, const std::string& args,
                            const std::string& setup = "true", bool quiet = true) {
  const std::string err_file = cwd.string() + ".stderr";
  const CommandResult r = run_shell("cd " + shell_quote(cwd.string()) + " && " + setup + " && timeout 20 " +
                                    std::string(VALGUS_BINARY) + " render " + (quiet ? "--quiet " : "") + args +
                                    " 2>" + shell_quote(err_file));
  RenderRun run{r.status, r.output, read_bytes(err_file)};
  std::filesystem::remove(err_file);
  return run;
}

inline std::string source_path(const std::string& relative) { return std::string(VALGUS_SOURCE_DIR) + "/" + relative; }

// A fresh empty folder for one test's files, per process: test runs of
// several checkouts at once must not share it.
inline std::filesystem::path temp_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("valgus-test-" + name + "-" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace valgus::testing
