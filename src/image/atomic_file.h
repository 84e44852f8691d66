#pragma once
// Writing an output file so that it either appears whole or not at all.
#include <functional>
#include <string>

namespace valgus {

// Calls write(temp_path) with a fresh temporary path in the target's folder,
// then renames it over the target. The target is `path`, or, when `path` is
// a symlink, the file it points to: the link stays and its target gets the
// new contents (as `cp` and shell redirection do). An existing target keeps
// its permission bits; a new one gets 0666 & ~umask. On any exception the
// temporary is removed, an existing target is left untouched, and errors
// name `path`, never the temporary.
void write_atomically(const std::string& path, const std::function<void(const std::string&)>& write);

}  // namespace valgus
