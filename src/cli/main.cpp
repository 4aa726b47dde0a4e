// synopsis — turns a motion clip into a still picture that explains the motion.
// The front only parses arguments and prints; the work is in the stage libraries.
#include <CLI/CLI.hpp>
#include <iostream>

#include "cli/commands.h"
#include "cli/unknown_option.h"
#include "util/error.h"

int main(int argc, char** argv) {
  CLI::App app{"synopsis: pick the key poses of a motion clip and illustrate them (Assa et al. 2005)", "synopsis"};
  app.set_version_flag("--version", "synopsis " SYNOPSIS_VERSION);
  app.require_subcommand(1);
  synopsis::cli::add_info_command(app);
  synopsis::cli::add_aspects_command(app);
  synopsis::cli::add_select_command(app);
  synopsis::cli::add_eval_command(app);
  synopsis::cli::add_render_command(app);
  synopsis::cli::add_batch_command(app);
  synopsis::cli::add_diff_command(app);
  for (CLI::App* sub : app.get_subcommands({})) sub->set_version_flag("--version", "synopsis " SYNOPSIS_VERSION);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    if (const std::optional<std::string> unknown = synopsis::cli::unknown_option_message(app, argc, argv))
      std::cerr << *unknown << "\n";
    else std::cerr << "synopsis: " << e.what() << " (see synopsis --help)\n";
    return 2;
  } catch (const synopsis::cli::ExitStatus& e) {
    return e.code;
  } catch (const synopsis::InputError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const std::bad_alloc&) {
    std::cerr << "synopsis: out of memory\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "synopsis: internal error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
