// --help of every subcommand (and so the man page, generated from it): each
// option that takes a value states its default (or that it is required),
// and every option the documentation shows in a `valgus <subcommand> ...`
// command line exists in that subcommand's --help.
#include "app/cli.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace valgus {
namespace {

using testing::run_valgus;

std::vector<std::string> subcommands_in(const std::string& help) {
  std::vector<std::string> names;
  const std::size_t at = help.find("Subcommands:");
  if (at == std::string::npos) return names;
  std::istringstream in(help.substr(at));
  std::string line;
  const std::regex name("^  ([a-z][a-z0-9-]*) ");
  std::smatch m;
  while (std::getline(in, line))
    if (std::regex_search(line, m, name)) names.push_back(m[1]);
  return names;
}

// "render", "view", "color convert", ...: found by walking the --help texts,
// so a subcommand added later is checked too.
std::map<std::string, std::string> all_help() {
  std::map<std::string, std::string> out;
  for (const std::string& name : subcommands_in(run_valgus("--help").output)) {
    const std::string help = run_valgus(name + " --help").output;
    out[name] = help;
    for (const std::string& sub : subcommands_in(help)) out[name + " " + sub] = run_valgus(name + " " + sub + " --help").output;
  }
  return out;
}

// Each option's entry: its line and the indented description lines under it.
std::map<std::string, std::string> options_in(const std::string& help) {
  std::map<std::string, std::string> out;
  std::istringstream in(help);
  std::string line, current;
  const std::regex option("^  (?:-[a-zA-Z],)?(--[a-z0-9-]+)");
  std::smatch m;
  while (std::getline(in, line)) {
    if (std::regex_search(line, m, option)) {
      current = m[1];
      out[current] = line;
    } else if (!current.empty() && line.rfind("      ", 0) == 0) {
      out[current] += " " + line;
    } else {
      current.clear();
    }
  }
  return out;
}

TEST(AppHelp, EverySubcommandHasHelpAndEveryValueOptionItsDefault) {
  const auto help = all_help();
  for (const char* name : {"render", "view", "color", "color convert", "color spectrum", "color checker",
                           "color diagram", "color cct", "color delta-e"}) {
    EXPECT_TRUE(help.count(name)) << "no subcommand " << name;
  }
  for (const auto& [name, text] : help) {
    EXPECT_EQ(run_valgus(name + " --help").status, 0) << name;
    for (const auto& [option, entry] : options_in(text)) {
      // A value option shows its type (TEXT, INT, FLOAT, UINT) after its name.
      const bool takes_value = std::regex_search(entry, std::regex("^  \\S*--[a-z0-9-]+ +(TEXT|INT|FLOAT|UINT)"));
      if (!takes_value) continue;
      const bool says = entry.find("default") != std::string::npos || entry.find("REQUIRED") != std::string::npos ||
                        std::regex_search(entry, std::regex("(\\]|TEXT|INT|FLOAT|UINT|[A-Z]+)=[^ ]"));
      EXPECT_TRUE(says) << "valgus " << name << " " << option << ": no default in --help: " << entry;
    }
  }
}

TEST(AppHelp, EveryOptionTheDocsShowExists) {
  const auto help = all_help();
  std::map<std::string, std::map<std::string, std::string>> options;
  for (const auto& [name, text] : help) options[name] = options_in(text);
  std::vector<std::filesystem::path> files = {testing::source_path("README.md")};
  for (const auto& e : std::filesystem::directory_iterator(testing::source_path("docs")))
    if (e.path().extension() == ".md") files.push_back(e.path());
  // A command line in the docs: `valgus SUB [SUB2] ...` in a code span or a
  // fenced block, up to the closing backtick, a pipe or a comment.
  const std::regex command("(?:^|[`/ ])valgus ([a-z][a-z0-9-]*)(?: ([a-z][a-z0-9-]*))?([^`|#]*)");
  const std::regex option("(?:^| )(--[a-z][a-z0-9-]*)");
  int checked = 0;
  for (const auto& file : files) {
    std::ifstream in(file);
    std::string line;
    bool fenced = false;
    int line_no = 0;
    while (std::getline(in, line)) {
      ++line_no;
      if (line.rfind("```", 0) == 0) {
        fenced = !fenced;
        continue;
      }
      // Outside fenced blocks only code spans count: `valgus render ... --x`.
      std::vector<std::string> spans;
      if (fenced) {
        spans.push_back(line);
      } else {
        const std::regex span("`([^`]*)`");
        for (auto it = std::sregex_iterator(line.begin(), line.end(), span); it != std::sregex_iterator(); ++it)
          spans.push_back((*it)[1]);
      }
      for (const std::string& s : spans) {
        for (auto it = std::sregex_iterator(s.begin(), s.end(), command); it != std::sregex_iterator(); ++it) {
          std::string name = (*it)[1];
          if (!options.count(name)) continue;  // "valgus is", prose
          if ((*it)[2].matched && options.count(name + " " + (*it)[2].str())) name += " " + (*it)[2].str();
          const std::string rest = (*it)[3];
          for (auto o = std::sregex_iterator(rest.begin(), rest.end(), option); o != std::sregex_iterator(); ++o) {
            const std::string opt = (*o)[1];
            if (opt == "--help" || opt == "--version") continue;
            ++checked;
            EXPECT_TRUE(options[name].count(opt))
                << file.filename().string() << ":" << line_no << ": valgus " << name << " has no " << opt;
          }
        }
      }
    }
  }
  EXPECT_GT(checked, 30);  // the docs show many command lines; the scan found them
}

}  // namespace
}  // namespace valgus
