// valgus: one command, several subcommands (render, color, ...).
#include "app/commands.h"

#include <valgus/error.h>

#include <cstdio>
#include <exception>
#include <new>

int main(int argc, char** argv) {
  CLI::App app{"valgus: CPU rasterizer and colour-science toolkit"};
  app.require_subcommand(1);
  valgus::app::add_render_command(app);
  valgus::app::add_color_command(app);
  valgus::app::add_view_command(app);
  try {
    app.parse(argc, argv);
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
