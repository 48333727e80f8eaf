#pragma once
// `ccvfh-describe merge PARTS... --output F.csv`: the parts of a `--shard I/N` run joined into the
// file one unsharded process writes (docs/scale-out.md).
#include <filesystem>
#include <vector>

#include <CLI/CLI.hpp>

namespace ccvfh::tools {

struct MergeFlags {
  std::vector<std::filesystem::path> parts;
  std::filesystem::path output;
  CLI::App* command = nullptr;
};

void addMergeCommand(CLI::App& app, MergeFlags& flags);
// Checks every part, then writes the merged CSV and sidecar; writes nothing when a check fails.
int runMerge(const MergeFlags& flags);

}  // namespace ccvfh::tools
