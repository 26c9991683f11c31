// The verbs of the pinch command line; each adds its own subcommand to the app.
#pragma once
#include <CLI/CLI.hpp>

namespace pinch::cli {

void add_info(CLI::App& app);
void add_generate(CLI::App& app);
void add_export(CLI::App& app);
void add_batch(CLI::App& app);
void add_make_conrod(CLI::App& app);
void add_make_test_parts(CLI::App& app);
void add_select(CLI::App& app);
void add_pile(CLI::App& app);
void add_evaluate(CLI::App& app);
void add_sense(CLI::App& app);
void add_sensed_experiment(CLI::App& app);
void add_pick(CLI::App& app);
void add_clear(CLI::App& app);
void add_experiment(CLI::App& app);
void add_render(CLI::App& app);
void add_suggest_skeleton(CLI::App& app);
void add_describe_gripper(CLI::App& app);

}  // namespace pinch::cli
