#include "merge_command.hpp"

#include <spdlog/spdlog.h>

#include "describe/shards.hpp"
#include "tool_runner.hpp"

namespace ccvfh::tools {

void addMergeCommand(CLI::App& app, MergeFlags& f) {
  f.command = app.add_subcommand("merge", "Join the parts of a --shard I/N run into one features CSV, byte-identical "
                                          "to an unsharded run");
  f.command->fallthrough();
  f.command->add_option("parts", f.parts, "every shard's features CSV (with its .json sidecar), in any order")->required();
  f.command->add_option("--output", f.output, "merged features CSV (a .json sidecar is written next to it)")->required();
}

int runMerge(const MergeFlags& f) {
  const describe::MergedTable m = describe::mergeShards(f.parts);
  io::writeFeatureTable(f.output, m.table, m.extra_sidecar);
  spdlog::info("merged {} parts, {} rows, into {} in {:.2f} s", f.parts.size(), m.table.rows(), f.output.string(),
               elapsedSeconds());
  return 0;
}

}  // namespace ccvfh::tools
