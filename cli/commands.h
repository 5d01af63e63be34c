// SPDX-License-Identifier: MIT
// Each library's commands live in cli/<library>_commands.cc and register themselves here.
// A command parses flags into the library's options, calls one library function, prints.
#pragma once

#include <CLI/CLI.hpp>

namespace graspkit::cli {

void RegisterFormatsCommands(CLI::App& app);   // convert, info
void RegisterAnnotateCommands(CLI::App& app);  // lint, split, draw, grasps
void RegisterAugmentCommands(CLI::App& app);   // augment, composite, sequences
void RegisterSynthCommands(CLI::App& app);     // composite, sequences (called by RegisterAugmentCommands)
void RegisterCalibCommands(CLI::App& app);     // calib ...
void RegisterDepthCommands(CLI::App& app);     // scenes, grasp
void RegisterMotionCommands(CLI::App& app);    // track, predict
void RegisterInferCommands(CLI::App& app);     // eval, ...
void RegisterMergeCommands(CLI::App& app);     // merge
void RegisterReportCommands(CLI::App& app, int argc, char** argv);  // report ... (argv: the command line on the page)

}  // namespace graspkit::cli
