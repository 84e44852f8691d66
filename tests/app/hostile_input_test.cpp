// Issue 9: hostile input run through the command, for the findings that
// crashed, hung or grew without bound (a crash in a subprocess fails the
// test instead of taking the test binary down). Every file is generated here.
#include "app/cli.h"

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <filesystem>
#include <string>

namespace valgus {
namespace {

namespace fs = std::filesystem;
using testing::run_render;
using testing::run_shell;
using testing::shell_quote;

std::string listing(const fs::path& dir) {
  std::string names;
  for (const auto& entry : fs::directory_iterator(dir)) names += entry.path().filename().string() + " ";
  return names;
}

// A cap on the command's address space, so that a regression fails instead
// of eating the machine's memory; not under AddressSanitizer, whose shadow
// memory needs terabytes of address space.
#if defined(__SANITIZE_ADDRESS__)
#define VALGUS_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define VALGUS_ASAN 1
#endif
#endif
#ifdef VALGUS_ASAN
const std::string kMemoryCap = "";
#else
const std::string kMemoryCap = "ulimit -v 2000000; ";
#endif

// Status 1, one line on stderr starting with `message`, no image left.
void expect_one_line_error(const testing::RenderRun& r, const std::string& message, const fs::path& dir) {
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_EQ(r.err.rfind(message, 0), 0u) << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out.png")) << listing(dir);
  EXPECT_EQ(listing(dir).find(".tmp"), std::string::npos) << listing(dir);
}

// Finding 2: 150000 levels, then a sibling key (~300 KB): a stack overflow
// in the JSON tree. The depth scan stops it at level 257: the document's
// "{" is depth 1, the k-th "[" (column 10 + k) depth k + 1.
TEST(HostileJson, DeepSceneIsAnErrorNotACrash) {
  const fs::path dir = testing::temp_dir("hostile-deep-scene");
  const std::size_t depth = 150000;
  testing::write_bytes(dir / "scene.json",
                       "{\"lights\":" + std::string(depth, '[') + std::string(depth, ']') + ", \"ambient\": [0, 0, 0]}");
  expect_one_line_error(run_render(dir, "scene.json -o out.png"),
                        "valgus: scene.json:1:266: JSON nested deeper than 256 levels", dir);
}

// Findings 2 and 3: a glTF whose extras nest 40000 levels passed our checks
// and crashed assimp's reader; a deep glTF header the same.
TEST(HostileJson, DeepGltfNeverReachesAssimp) {
  const fs::path dir = testing::temp_dir("hostile-deep-gltf");
  fs::copy_file(testing::source_path("tests/data/cli/square.bin"), dir / "square.bin");
  std::string gltf = testing::read_bytes(testing::source_path("tests/data/cli/square.gltf"));
  // Line 2 becomes `  "asset": {"version": "2.0"}, "extras": {"a":[[[...`: the
  // extras' "{" (column 42) is depth 2, the k-th "[" depth k + 2 at column
  // 46 + k, so depth 257 is k = 255, column 301.
  gltf.replace(gltf.find("\"asset\": {\"version\": \"2.0\"}"), 28,
               "\"asset\": {\"version\": \"2.0\"}, \"extras\": {\"a\":" + std::string(40000, '[') +
                   std::string(40000, ']') + "}");
  testing::write_bytes(dir / "s.gltf", gltf);
  expect_one_line_error(run_render(dir, "s.gltf -o out.png"),
                        "valgus: s.gltf:2:301: JSON nested deeper than 256 levels", dir);
}

// Finding 4, through the command: refused by default, allowed by the flag.
TEST(HostileFiles, OutsidePathsNeedTheFlag) {
  const fs::path dir = testing::temp_dir("hostile-outside");
  fs::create_directories(dir / "model");
  fs::copy_file(testing::source_path("tests/data/cli/square.bin"), dir / "square.bin");
  std::string gltf = testing::read_bytes(testing::source_path("tests/data/cli/square.gltf"));
  gltf.replace(gltf.find("\"square.bin\""), 12, "\"../square.bin\"");
  testing::write_bytes(dir / "model" / "s.gltf", gltf);
  expect_one_line_error(run_render(dir, "model/s.gltf -o out.png"),
                        "valgus: model/s.gltf: buffers[0].uri: \"../square.bin\" leaves the folder of model/s.gltf",
                        dir);
  const auto ok = run_render(dir, "model/s.gltf -o out.png --allow-outside-paths");
  EXPECT_EQ(ok.status, 0) << ok.err;
  EXPECT_TRUE(fs::exists(dir / "out.png"));
}

// Finding 6: `color spectrum` on a FIFO hung and on /dev/zero grew to 2 GB;
// `color convert` with /dev/zero on stdin grew without bound. `timeout`
// turns a hang into status 124, `ulimit -v` (2 GB) a runaway into a failure.
TEST(HostileFiles, SpectrumFromFifoOrDeviceIsRefused) {
  const fs::path dir = testing::temp_dir("hostile-fifo");
  ASSERT_EQ(mkfifo((dir / "s.csv").c_str(), 0644), 0);
  for (const std::string& file : {(dir / "s.csv").string(), std::string("/dev/zero")}) {
    const auto r = run_shell(kMemoryCap + "timeout 20 " + std::string(VALGUS_BINARY) + " color spectrum " +
                             shell_quote(file) + " 2>&1");
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_EQ(r.output, "valgus: " + file + ": is not a regular file\n");
  }
}

TEST(HostileFiles, ConvertFromEndlessStdinStops) {
  const auto r = run_shell(kMemoryCap + "timeout 20 " + std::string(VALGUS_BINARY) +
                           " color convert --from srgb --to xyz < /dev/zero 2>&1");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_EQ(r.output, "valgus: stdin line 1: longer than 4096 characters\n");
}

// Finding 7: a 16384 x 16384 float EXR needs 6 GiB (24 bytes a pixel) and
// failed with std::bad_alloc naming the temporary file: now an error naming
// the output, before rendering, and no file at all.
TEST(HostileFiles, ImageBeyondTheMemoryLimit) {
  const fs::path dir = testing::temp_dir("hostile-exr");
  fs::copy_file(testing::source_path("tests/data/cli/square.obj"), dir / "square.obj");
  const auto r = run_render(dir, "square.obj --width 16384 --height 16384 -o out.exr --max-memory 1G");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_EQ(r.err, "valgus: out.exr: a 16384 x 16384 float image needs about 6.0 GiB, more than the memory "
                   "limit of 1.0 GiB (--max-memory)\n");
  EXPECT_EQ(listing(dir), "square.obj ");
}

// Finding 8: the error of a spectrum too large for doubles names its file.
TEST(HostileFiles, SpectrumTooLargeNamesTheFile) {
  const fs::path dir = testing::temp_dir("hostile-spectrum");
  testing::write_bytes(dir / "big.csv", "nm,value\n400,1e308\n500,1e308\n600,1e308\n700,1e308\n");
  const auto r = run_shell("cd " + shell_quote(dir.string()) + " && " + VALGUS_BINARY +
                           " color spectrum big.csv --emissive 2>&1");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_EQ(r.output.rfind("valgus: big.csv: the spectrum's values are too large", 0), 0u) << r.output;
}

// --timeout: a render that takes longer stops with status 3 and writes
// nothing. The scene asks for 200 frames of a 4096 x 4096 image through
// --repeat, far beyond 1 s on any machine.
TEST(HostileFiles, TimeoutStopsWithoutOutput) {
  const fs::path dir = testing::temp_dir("hostile-timeout");
  fs::copy_file(testing::source_path("tests/data/cli/square.obj"), dir / "square.obj");
  const auto r = run_render(dir, "square.obj --width 4096 --height 4096 --repeat 200 --timeout 0.5 -o out.png");
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_EQ(r.err, "valgus: stopped after --timeout 0.5 s; no image written\n");
  EXPECT_EQ(listing(dir), "square.obj ");
}

// Output through a symlink replaces the link's target, keeping the link;
// an existing file keeps its permission bits.
TEST(HostileFiles, OutputThroughSymlinkAndPermissions) {
  const fs::path dir = testing::temp_dir("hostile-output");
  fs::copy_file(testing::source_path("tests/data/cli/square.obj"), dir / "square.obj");
  fs::create_directories(dir / "real");
  testing::write_bytes(dir / "real" / "target.png", "old");
  fs::permissions(dir / "real" / "target.png", fs::perms(0604));
  fs::create_symlink("real/target.png", dir / "link.png");
  const auto r = run_render(dir, "square.obj --width 8 --height 8 -o link.png");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::is_symlink(dir / "link.png"));
  EXPECT_EQ(testing::read_bytes(dir / "real" / "target.png").substr(1, 3), "PNG");
  EXPECT_EQ(fs::status(dir / "real" / "target.png").permissions(), fs::perms(0604));
  EXPECT_EQ(listing(dir / "real"), "target.png ");
}

}  // namespace
}  // namespace valgus
