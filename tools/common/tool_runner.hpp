#pragma once
// What every ccvfh-* main shares: --version, -v/--verbose, -q/--quiet, logging to stderr, and
// the mapping from errors to exit codes (0 ok, 2 bad usage or input, 1 internal failure).
#include <functional>
#include <string>

#include <CLI/CLI.hpp>

namespace ccvfh::tools {

// Adds the options common to every tool to `app`.
void addCommonOptions(CLI::App& app);

// Parses argv into `app`, sets up logging, then runs `body`. Returns the process exit code:
// an io::InputError or a CLI11 parse error gives one "ccvfh-x: error: ..." line and 2; any other
// exception gives one line and 1. `body` returns the exit code of a successful run.
int runTool(CLI::App& app, int argc, char** argv, const std::function<int()>& body);

// For a tool that works on one frame: every thread allocates from the main heap (and its huge
// pages), and the first 24 MB of that heap are faulted in on a background thread while the frame
// is read. Call before any thread is started.
void setUpForOneFrame();

// Seconds since `runTool` started, for PCL-tools-style "done in 1.23 s" lines.
double elapsedSeconds();

// True when -q/--quiet was given: progress bars stay silent.
bool quietRequested();

}  // namespace ccvfh::tools
