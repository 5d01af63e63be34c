// SPDX-License-Identifier: MIT
// graspkit: the one binary. Holds the one catch that turns failures into
// "graspkit: error: ..." and an exit code (1 data or file problem, 2 usage).
#include <csignal>
#include <iostream>

#include <CLI/CLI.hpp>

#include "cli/cli_util.h"
#include "cli/commands.h"

#ifndef GRASPKIT_VERSION
#define GRASPKIT_VERSION "unknown"
#endif

namespace {

int Run(int argc, char** argv) {
  CLI::App app{"graspkit: labelled data, augmentation, calibration and evaluation for robot picking"};
  app.name("graspkit");
  app.require_subcommand(1);
  app.fallthrough(false);

  app.add_subcommand("version", "Print the version")->callback([] { std::cout << "graspkit " GRASPKIT_VERSION "\n"; });
  std::vector<std::string> help_topic;
  CLI::App* help = app.add_subcommand("help", "Show the commands, or one command's options");
  help->add_option("command", help_topic, "Command (and subcommand) to describe");

  graspkit::cli::RegisterFormatsCommands(app);
  graspkit::cli::RegisterAnnotateCommands(app);
  graspkit::cli::RegisterAugmentCommands(app);
  graspkit::cli::RegisterCalibCommands(app);
  graspkit::cli::RegisterDepthCommands(app);
  graspkit::cli::RegisterMotionCommands(app);
  graspkit::cli::RegisterInferCommands(app);
  graspkit::cli::RegisterMergeCommands(app);
  graspkit::cli::RegisterReportCommands(app, argc, argv);

  help->callback([&] {
    CLI::App* topic = &app;
    std::string usage_name = "graspkit";
    for (const std::string& name : help_topic) {
      CLI::App* next = nullptr;
      try {
        next = topic->get_subcommand(name);
      } catch (const CLI::OptionNotFound&) {
      }
      if (!next) throw graspkit::cli::CommandFailure{2, "unknown command '" + name + "' (see 'graspkit help')"};
      topic = next;
      usage_name += " " + name;
    }
    // App::help() would describe the selected `help` subcommand itself; format the topic.
    std::cout << topic->get_formatter()->make_help(topic, usage_name, CLI::AppFormatMode::Normal);
  });

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    if (argc < 2) {
      std::cout << app.help();
      return 2;
    }
    std::cerr << "graspkit: error: " << e.what() << " (see 'graspkit help')\n";
    return 2;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // A file-size limit (ulimit -f) then fails the write with EFBIG, which is reported with
  // the file's name, instead of killing the process with no message.
  std::signal(SIGXFSZ, SIG_IGN);
  try {
    return Run(argc, argv);
  } catch (const graspkit::cli::CommandFailure& failure) {
    if (!failure.message.empty()) std::cerr << "graspkit: error: " << failure.message << "\n";
    return failure.code;
  } catch (const std::exception& e) {
    std::cerr << "graspkit: error: internal: " << e.what() << "\n";
    return 3;
  }
}
