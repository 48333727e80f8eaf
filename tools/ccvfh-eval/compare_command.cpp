// ccvfh-eval compare: metrics files side by side in the paper's table layout.
#include <spdlog/spdlog.h>

#include "eval_commands.hpp"
#include "evaluate/comparison_table.hpp"
#include "io/atomic_file.hpp"
#include "tool_runner.hpp"

namespace ccvfh::tools {
namespace {

struct CompareArgs {
  std::vector<std::string> metrics;
  std::string output;
  evaluate::ComparisonOptions options;
  std::string paper;
};

int runCompare(CompareArgs& a) {
  if (!a.paper.empty()) a.options.paper_table = a.paper;
  a.options.check(a.metrics.size());
  std::vector<evaluate::ComparisonColumn> cols;
  for (std::size_t i = 0; i < a.metrics.size(); ++i) {
    cols.push_back(evaluate::readMetricsColumn(a.metrics[i]));
    if (!a.options.names.empty()) cols.back().name = a.options.names[i];
  }
  std::optional<evaluate::PaperTable> paper;
  if (a.options.paper_table) paper = evaluate::readPaperTable(a.options.paper_results, *a.options.paper_table);
  const auto table = evaluate::buildComparison(cols, paper);
  io::ensureDirectory(a.output);
  const std::filesystem::path dir(a.output);
  io::writeFileAtomic(dir / "comparison.md", "# Comparison\n\n" + table.markdown);
  io::writeFileAtomic(dir / "comparison.csv", table.csv);
  io::writeFileAtomic(dir / "comparison-f1.md", table.f1_markdown);
  spdlog::info("wrote {}, {} and comparison-f1.md", (dir / "comparison.md").string(), (dir / "comparison.csv").string());
  return 0;
}

}  // namespace

EvalCommand addCompareCommand(CLI::App& parent) {
  auto args = std::make_shared<CompareArgs>();
  args->options.paper_results = CCVFH_PAPER_RESULTS;
  EvalCommand c;
  c.app = parent.add_subcommand("compare", "Put metrics.json files side by side in the paper's table layout");
  c.app->add_option("METRICS.json", args->metrics, "metrics.json files from ccvfh-eval classify")->required();
  c.app->add_option("--output", args->output, "Folder for comparison.md, comparison.csv and comparison-f1.md (F1 alone)")->required();
  c.app->add_option("--names", args->options.names, "Column names, comma separated (default: descriptor names)")
      ->delimiter(',');
  c.app->add_option("--paper", args->paper, "Add the paper's published numbers: table1 or table2");
  c.app->add_option("--paper-results", args->options.paper_results, "Published numbers file")->capture_default_str();
  c.run = [args] { return runCompare(*args); };
  return c;
}

}  // namespace ccvfh::tools
