// valgus: one command, several subcommands (render, color, ...).
#include "app/commands.h"

#include <valgus/error.h>

#include <cstdio>
#include <cstring>
#include <exception>
#include <new>
#include <string>

int main(int argc, char** argv) {
  CLI::App app{"valgus: CPU rasterizer and colour-science toolkit"};
  app.set_version_flag("--version", "valgus " VALGUS_VERSION);
  app.require_subcommand(1);
  valgus::app::add_render_command(app);
  valgus::app::add_color_command(app);
  valgus::app::add_view_command(app);
  // A first word that is no subcommand, said plainly (CLI11 would say "the
  // following argument was not expected").
  if (argc > 1 && argv[1][0] != '-') {
    bool known = false;
    std::string names;
    for (const CLI::App* sub : app.get_subcommands({})) {
      known = known || sub->get_name() == argv[1];
      names += (names.empty() ? "" : ", ") + sub->get_name();
    }
    if (!known) {
      std::fprintf(stderr, "valgus: unknown subcommand '%s' (valgus has %s; see valgus --help)\n", argv[1],
                   names.c_str());
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // Misuse of the command line: one line, like every other error, then 2.
    std::fprintf(stderr, "valgus: %s (see valgus --help)\n", e.what());
    return 2;
  } catch (const valgus::Error& e) {
    std::fprintf(stderr, "valgus: %s\n", e.what());
    return 1;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "valgus: out of memory\n");
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "valgus: %s\n", e.what());
    return 1;
  }
  return 0;
}
