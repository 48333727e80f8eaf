#include "describe/batch.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>

#include "describe/partial_views.hpp"
#include "io/input_error.hpp"
#include "io/json_file.hpp"
#include "io/washington_frame_files.hpp"

namespace ccvfh::describe {
namespace fs = std::filesystem;

namespace {

bool isPcd(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".pcd";
}

// A Washington image frame sorts where its point-cloud twin <frame>.pcd would: either release
// lists the frames in one order, so Table I splits them alike.
fs::path orderKey(const fs::path& file) {
  return isPcd(file) ? file : file.parent_path() / (io::washingtonFrameName(file) + ".pcd");
}

// Folders, or the files that stand for a cloud: PCDs and Washington image frames.
std::vector<fs::path> sortedEntries(const fs::path& dir, bool want_dirs) {
  std::vector<std::pair<fs::path, fs::path>> found;  // (order key, path)
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    std::error_code e2;
    const bool is_dir = it->is_directory(e2);
    const fs::path& p = it->path();
    if (want_dirs ? is_dir : (!is_dir && (isPcd(p) || io::isWashingtonObjectFrame(p))))
      found.emplace_back(want_dirs ? p : orderKey(p), p);
  }
  if (ec) throw io::InputError(dir, "cannot be listed: " + ec.message(), "check the permissions");
  std::sort(found.begin(), found.end());
  std::vector<fs::path> out;
  for (std::size_t i = 0; i < found.size(); ++i) {
    if (i > 0 && found[i].first == found[i - 1].first)
      throw io::InputError(dir, "holds one frame in two forms: " + found[i - 1].second.filename().string() + " and " +
                                    found[i].second.filename().string(),
                           "keep one release of the dataset (point clouds, crops or full frames) per folder");
    out.push_back(found[i].second);
  }
  return out;
}

void addSegments(const fs::path& dir, std::vector<DescribeItem>& out) {
  const fs::path file = dir / "segments.json";
  const nlohmann::json j = io::readJsonFile(file);
  if (!j.contains("input") || !j["input"].is_object() || !j["input"].contains("path") || !j["input"]["path"].is_string())
    throw io::InputError(file, "has no string \"input\".\"path\" (the scene the objects came from)", "re-run ccvfh-segment");
  const std::string input = j["input"]["path"].get<std::string>();
  if (!j.contains("objects") || !j["objects"].is_array())
    throw io::InputError(file, "has no \"objects\" array", "re-run ccvfh-segment");
  std::vector<std::pair<std::string, DescribeItem>> items;
  for (const auto& o : j["objects"]) {
    if (!o.is_object() || !o.contains("id") || !o.contains("file") || !o["file"].is_string() ||
        !(o["id"].is_number_integer() || o["id"].is_string()))
      throw io::InputError(file, "has an object entry without an integer \"id\" and a \"file\"", "re-run ccvfh-segment");
    const std::string id = o["id"].is_string() ? o["id"].get<std::string>() : std::to_string(o["id"].get<long long>());
    DescribeItem item;
    item.file = dir / o["file"].get<std::string>();
    item.id = input + "#" + id;
    items.emplace_back(item.file.string(), std::move(item));
  }
  std::sort(items.begin(), items.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (auto& [key, item] : items) out.push_back(std::move(item));
}

// <root>/<category>/<instance>/<file>.pcd (or the frames' images); returns false when the folder is not laid out so.
bool addWashington(const fs::path& root, std::vector<DescribeItem>& out) {
  const std::size_t before = out.size();
  for (const auto& category : sortedEntries(root, true))
    for (const auto& instance : sortedEntries(category, true))
      for (const auto& pcd : sortedEntries(instance, false)) {
        DescribeItem item;
        item.file = pcd;
        item.id = pcd.string();
        item.label = category.filename().string();
        out.push_back(std::move(item));
      }
  return out.size() > before;
}

}  // namespace

std::vector<DescribeItem> collectInputs(const std::vector<fs::path>& inputs, const std::string& label) {
  if (inputs.empty()) throw io::InputError("no input given (pass PCD files or folders)");
  std::vector<DescribeItem> out;
  for (const auto& in : inputs) {
    std::error_code ec;
    if (fs::is_regular_file(in, ec)) {
      out.push_back({in, in.string(), ""});
    } else if (fs::is_directory(in, ec)) {
      if (fs::exists(in / "segments.json", ec)) {
        addSegments(in, out);
      } else {
        const auto files = sortedEntries(in, false);
        if (!files.empty()) {
          for (const auto& f : files) out.push_back({f, f.string(), ""});
        } else if (!addWashington(in, out)) {
          throw io::InputError(in, "holds no .pcd file or Washington image frame, no segments.json and no <category>/<instance>/ of them",
                               "pass PCD files, a folder of them, a segments folder or a Washington-layout dataset");
        }
      }
    } else {
      throw io::InputError(in, "does not exist", "check the path");
    }
  }
  if (!label.empty())
    for (auto& item : out)
      if (item.label.empty()) item.label = label;
  return out;
}

void BatchOptions::check() const {
  if (jobs < 1 || jobs > 256) throw io::InputError("--jobs must be in [1, 256]");
}

BatchResult describeAll(const std::vector<DescribeItem>& items, const DescribeOptions& opt, const BatchOptions& batch,
                        const io::ProgressCallback& progress) {
  return std::move(describeAllWithParts(items, opt, {}, batch, progress).front());
}

std::vector<BatchResult> describeAllWithParts(const std::vector<DescribeItem>& items, const DescribeOptions& opt,
                                              const std::vector<std::string>& parts, const BatchOptions& batch,
                                              const io::ProgressCallback& progress) {
  opt.check();
  batch.check();
  // Kind 0 is the whole descriptor, kind k > 0 the part parts[k - 1].
  std::vector<DescribeOptions> kinds{opt};
  std::vector<std::size_t> offsets{0};
  for (const auto& p : parts) {
    const auto at = descriptorPartOffset(opt.descriptor, p);
    if (!at)
      throw io::InputError("--also-output " + p + ": not a part of " + opt.descriptor +
                           " (color-cvfh holds color-hist and cvfh)");
    kinds.push_back(opt);
    kinds.back().descriptor = p;
    offsets.push_back(*at);
  }
  const std::size_t n = items.size(), k_count = kinds.size();
  // Per item, in item order: the result never depends on which thread finished first.
  std::vector<std::vector<std::vector<float>>> values(k_count, std::vector<std::vector<float>>(n));
  std::vector<std::vector<std::string>> skip_reason(k_count, std::vector<std::string>(n));
  std::vector<std::exception_ptr> errors(n);
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::mutex progress_mutex;
  std::size_t done = 0;
  auto describeKind = [&](std::size_t k, std::size_t i, const io::LoadedCloud& cloud) {
    try {
      if (k > 0 && skip_reason[0][i].empty()) {
        const auto& whole = values[0][i];
        const auto begin = whole.begin() + static_cast<std::ptrdiff_t>(offsets[k]);
        values[k][i].assign(begin, begin + static_cast<std::ptrdiff_t>(descriptorDimension(kinds[k].descriptor)));
      } else {
        values[k][i] = describeCloud(cloud, kinds[k]);
      }
    } catch (const UnusableCloud& e) {
      skip_reason[k][i] = e.what();
      if (batch.strict) {
        errors[i] = std::make_exception_ptr(
            io::InputError(items[i].file, e.what(), "remove it from the input, or drop --strict to skip it"));
        stop = true;
      }
    }
  };
  auto worker = [&] {
    for (;;) {
      const std::size_t i = next.fetch_add(1);
      if (i >= n || stop.load()) return;
      try {
        const io::LoadedCloud loaded = io::loadCloud(items[i].file, batch.load);
        const io::LoadedCloud cloud = items[i].view > 0 ? partialView(loaded, partialViewKey(items[i])) : loaded;
        for (std::size_t k = 0; k < k_count && !errors[i]; ++k) describeKind(k, i, cloud);
      } catch (...) {
        errors[i] = std::current_exception();
        stop = true;
      }
      if (progress) {
        std::lock_guard<std::mutex> lock(progress_mutex);
        progress(++done, n);
      }
    }
  };
  const std::size_t threads = std::min<std::size_t>(batch.jobs, std::max<std::size_t>(n, 1));
  std::vector<std::thread> pool;
  for (std::size_t t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  // The first error in item order, whatever thread met it first.
  for (std::size_t i = 0; i < n; ++i)
    if (errors[i]) std::rethrow_exception(errors[i]);

  std::vector<BatchResult> results(k_count);
  for (std::size_t k = 0; k < k_count; ++k) {
    BatchResult& r = results[k];
    r.table.descriptor = kinds[k].descriptor;
    r.table.dimension = descriptorDimension(kinds[k].descriptor);
    r.table.parameters = descriptorParameters(kinds[k]);
    for (std::size_t i = 0; i < n; ++i) {
      if (!skip_reason[k][i].empty()) {
        r.skipped.push_back({items[i].id, skip_reason[k][i]});
        continue;
      }
      r.table.addRow(items[i].id, items[i].label, values[k][i]);
    }
  }
  return results;
}

}  // namespace ccvfh::describe
