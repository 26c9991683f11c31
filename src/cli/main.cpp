// pinch: the command line for the offline and online grasp pipeline.
#include <iostream>

#include "pinch/core/error.h"
#include "verbs.h"

int main(int argc, char** argv) {
  CLI::App app{"pinch: two-finger grasp planning for randomized bin-picking (all lengths in mm)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "pinch 0.1.0");
  pinch::cli::add_info(app);
  pinch::cli::add_generate(app);
  pinch::cli::add_export(app);
  pinch::cli::add_batch(app);
  pinch::cli::add_select(app);
  pinch::cli::add_pile(app);
  pinch::cli::add_evaluate(app);
  pinch::cli::add_sense(app);
  pinch::cli::add_sensed_experiment(app);
  pinch::cli::add_pick(app);
  pinch::cli::add_clear(app);
  pinch::cli::add_experiment(app);
  pinch::cli::add_make_conrod(app);
  pinch::cli::add_make_test_parts(app);
  pinch::cli::add_render(app);
  pinch::cli::add_suggest_skeleton(app);
  pinch::cli::add_describe_gripper(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const pinch::core::InputError& e) {
    std::cerr << "pinch: error: " << e.what() << "\n";
    return 2;
  } catch (const std::bad_alloc&) {
    std::cerr << "pinch: error: out of memory\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "pinch: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
