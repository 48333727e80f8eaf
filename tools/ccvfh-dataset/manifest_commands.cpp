#include <cstdio>
#include <memory>
#include <sstream>

#include <spdlog/spdlog.h>

#include "dataset_commands.hpp"
#include "io/dataset_manifest.hpp"
#include "io/input_error.hpp"
#include "output_file.hpp"

namespace ccvfh::tools {

DatasetCommand addCheckCommand(CLI::App& parent) {
  auto files = std::make_shared<std::vector<std::string>>();
  DatasetCommand c;
  c.app = parent.add_subcommand("check", "Validate manifests (rules of data-manifests/schema)");
  c.app->add_option("MANIFEST", *files, "Manifest files")->required()->check(CLI::ExistingFile);
  c.run = [files] {
    for (const auto& f : *files) {
      const auto m = io::loadDatasetManifest(f);
      spdlog::info("{}: {} ({}, {}), {} categories/classes, {} archives", f, m.name, m.kind, m.source,
                   m.categories.size(), m.archives.size());
    }
    return 0;
  };
  return c;
}

DatasetCommand addArchivesCommand(CLI::App& parent) {
  auto file = std::make_shared<std::string>();
  DatasetCommand c;
  c.app = parent.add_subcommand("archives", "Print instance, category, archive, url, bytes, sha256 (tab-separated)");
  c.app->add_option("MANIFEST", *file, "Manifest file")->required()->check(CLI::ExistingFile);
  c.run = [file] {
    const auto m = io::loadDatasetManifest(*file);
    std::ostringstream out;
    for (const auto& a : m.archives)
      out << a.instance << '\t' << a.category << '\t' << a.archive << '\t' << m.archive_base_url << '/' << a.archive
          << '\t' << (a.bytes ? std::to_string(*a.bytes) : "-") << '\t' << a.sha256.value_or("-") << '\n';
    writeOutput("-", out.str());
    return 0;
  };
  return c;
}

DatasetCommand addSelectCommand(CLI::App& parent) {
  struct Args { std::string manifest, dataset, output = "-", link_into; };
  auto a = std::make_shared<Args>();
  DatasetCommand c;
  c.app = parent.add_subcommand("select", "List the selected clouds of a Washington-layout folder, one path a line");
  c.app->add_option("MANIFEST", a->manifest, "Manifest file")->required()->check(CLI::ExistingFile);
  c.app->add_option("DATASET_DIR", a->dataset, "Folder holding rgbd-dataset/ (or rgbd-dataset itself)")->required();
  c.app->add_option("-o,--output", a->output, "List file (category<TAB>path), or - for stdout");
  c.app->add_option("--link-into", a->link_into,
                    "also build DIR/rgbd-dataset/<category>/<instance>/ of symbolic links to the selection");
  c.run = [a] {
    const auto m = io::loadDatasetManifest(a->manifest);
    const auto clouds = io::selectWashingtonClouds(m, a->dataset);
    if (!a->link_into.empty()) io::linkSelection(clouds, a->link_into);
    std::ostringstream out;
    for (const auto& cl : clouds) out << cl.category << '\t' << cl.path.string() << '\n';
    writeOutput(a->output, out.str());
    spdlog::info("selected {} clouds in {} categories", clouds.size(), m.categories.size());
    return 0;
  };
  return c;
}

DatasetCommand addGetCommand(CLI::App& parent) {
  struct Args { std::string manifest, key; };
  auto a = std::make_shared<Args>();
  DatasetCommand c;
  c.app = parent.add_subcommand("get", "Print one value of a (validated) manifest, e.g. split.seed");
  c.app->add_option("MANIFEST", a->manifest, "Manifest file")->required()->check(CLI::ExistingFile);
  c.app->add_option("KEY", a->key, "dot-separated key path")->required();
  c.run = [a] {
    const auto m = io::loadDatasetManifest(a->manifest);
    const nlohmann::json* v = &m.raw;
    std::stringstream path(a->key);
    for (std::string part; std::getline(path, part, '.');) {
      if (!v->is_object() || !v->contains(part))
        throw io::InputError(a->manifest, "has no key \"" + a->key + "\"", "see data-manifests/schema");
      v = &(*v)[part];
    }
    writeOutput("-", (v->is_string() ? v->get<std::string>() : v->dump()) + "\n");
    return 0;
  };
  return c;
}

}  // namespace ccvfh::tools
