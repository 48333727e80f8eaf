#include "io/pcd_header.hpp"

#include <charconv>
#include <limits>
#include <sstream>

#include "io/input_error.hpp"

namespace ccvfh::io {
namespace {

constexpr std::size_t kMaxHeaderBytes = 64 * 1024;
constexpr std::size_t kMaxPoints = 200'000'000;  // far above any Kinect frame; stops absurd allocations

std::vector<std::string> tokens(std::string_view line) {
  std::vector<std::string> out;
  std::istringstream ss{std::string(line)};
  std::string t;
  while (ss >> t) out.push_back(t);
  return out;
}

std::uint64_t parseCount(const std::string& token, const std::string& file, const char* what) {
  std::uint64_t v = 0;
  auto [p, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
  if (ec != std::errc() || p != token.data() + token.size())
    throw InputError(file, std::string("PCD header has a bad ") + what + " value \"" + token + "\"",
                     "the file is not a valid PCD");
  return v;
}

// WIDTH and HEIGHT are 32-bit in the format (and in pcl::PointCloud); a larger value must not wrap
// around to a plausible one (a fuzzed HEIGHT 66666666666666 became 184 million rows).
std::uint32_t parseDimension(const std::string& token, const std::string& file, const char* what) {
  const std::uint64_t v = parseCount(token, file, what);
  if (v > std::numeric_limits<std::uint32_t>::max())
    throw InputError(file, std::string("PCD header ") + what + " " + token + " is out of range",
                     "the file is not a valid PCD");
  return static_cast<std::uint32_t>(v);
}

}  // namespace

int PcdHeader::fieldIndex(std::string_view name) const {
  for (std::size_t i = 0; i < fields.size(); ++i)
    if (fields[i].name == name) return static_cast<int>(i);
  return -1;
}

PcdHeader parsePcdHeader(std::string_view bytes, const std::string& file) {
  const char* bad = "the file is not a valid PCD";
  PcdHeader h;
  std::vector<std::string> names, sizes, types, counts;
  bool have_width = false, have_height = false, have_points = false;
  std::size_t pos = 0;
  while (true) {
    if (pos >= bytes.size())
      throw InputError(file, "PCD header ends before its DATA line", "the file is truncated or not a PCD");
    if (pos > kMaxHeaderBytes) throw InputError(file, "no PCD header found", bad);
    std::size_t end = bytes.find('\n', pos);
    if (end == std::string_view::npos) end = bytes.size();
    std::string_view line = bytes.substr(pos, end - pos);
    pos = end + 1;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.empty() || line.front() == '#') continue;
    auto t = tokens(line);
    if (t.empty()) continue;
    const std::string& key = t[0];
    std::vector<std::string> rest(t.begin() + 1, t.end());
    if (key == "VERSION") {
      h.has_version_line = true;
    } else if (key == "FIELDS" || key == "COLUMNS") {
      names = rest;
    } else if (key == "SIZE") {
      sizes = rest;
    } else if (key == "TYPE") {
      types = rest;
    } else if (key == "COUNT") {
      counts = rest;
    } else if (key == "WIDTH") {
      if (rest.size() != 1) throw InputError(file, "PCD header WIDTH needs one value", bad);
      h.width = parseDimension(rest[0], file, "WIDTH");
      have_width = true;
    } else if (key == "HEIGHT") {
      if (rest.size() != 1) throw InputError(file, "PCD header HEIGHT needs one value", bad);
      h.height = parseDimension(rest[0], file, "HEIGHT");
      have_height = true;
    } else if (key == "VIEWPOINT") {
      // Ignored: every cloud here is already in the sensor frame.
    } else if (key == "POINTS") {
      if (rest.size() != 1) throw InputError(file, "PCD header POINTS needs one value", bad);
      h.points = parseCount(rest[0], file, "POINTS");
      have_points = true;
    } else if (key == "DATA") {
      if (rest.size() != 1) throw InputError(file, "PCD header DATA needs one value", bad);
      h.data = rest[0];
      break;
    } else {
      throw InputError(file, "unexpected line in PCD header: \"" + std::string(line.substr(0, 40)) + "\"", bad);
    }
  }
  h.data_offset = pos > bytes.size() ? bytes.size() : pos;
  if (h.data != "ascii" && h.data != "binary" && h.data != "binary_compressed")
    throw InputError(file, "unknown PCD DATA type \"" + h.data + "\"", "expected ascii, binary or binary_compressed");
  if (names.empty()) throw InputError(file, "PCD header has no FIELDS", bad);
  if (types.size() != names.size())
    throw InputError(file, "PCD header TYPE has " + std::to_string(types.size()) + " entries for " +
                               std::to_string(names.size()) + " fields", bad);
  if (!sizes.empty() && sizes.size() != names.size())
    throw InputError(file, "PCD header SIZE does not match FIELDS", bad);
  if (!counts.empty() && counts.size() != names.size())
    throw InputError(file, "PCD header COUNT does not match FIELDS", bad);
  if (!have_width) throw InputError(file, "PCD header has no WIDTH", bad);
  if (!have_height) h.height = 1;
  if (!have_points) h.points = static_cast<std::size_t>(h.width) * h.height;
  if (h.points != static_cast<std::size_t>(h.width) * h.height)
    throw InputError(file, "PCD header POINTS (" + std::to_string(h.points) + ") is not WIDTH x HEIGHT", bad);
  if (h.points > kMaxPoints) throw InputError(file, "PCD header claims an absurd number of points", bad);

  std::size_t offset = 0;
  for (std::size_t i = 0; i < names.size(); ++i) {
    PcdField f;
    f.name = names[i];
    if (types[i].size() != 1 || (types[i][0] != 'F' && types[i][0] != 'I' && types[i][0] != 'U'))
      throw InputError(file, "PCD field \"" + f.name + "\" has unknown TYPE \"" + types[i] + "\"", bad);
    f.type = types[i][0];
    f.size = sizes.empty() ? 4 : static_cast<std::uint32_t>(parseCount(sizes[i], file, "SIZE"));
    if (f.size != 1 && f.size != 2 && f.size != 4 && f.size != 8)
      throw InputError(file, "PCD field \"" + f.name + "\" has unsupported SIZE " + std::to_string(f.size), bad);
    if (f.type == 'F' && f.size != 4 && f.size != 8)
      throw InputError(file, "PCD float field \"" + f.name + "\" must have SIZE 4 or 8", bad);
    f.count = counts.empty() ? 1 : static_cast<std::uint32_t>(parseCount(counts[i], file, "COUNT"));
    if (f.count == 0 || f.count > 4096)
      throw InputError(file, "PCD field \"" + f.name + "\" has an unusable COUNT", bad);
    f.offset = offset;
    offset += static_cast<std::size_t>(f.size) * f.count;
    h.fields.push_back(f);
  }
  h.point_step = offset;
  return h;
}

}  // namespace ccvfh::io
