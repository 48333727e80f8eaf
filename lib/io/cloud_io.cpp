#include "io/cloud_io.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <memory>
#include <sstream>

#include <liblzf/lzf.h>

#include "io/atomic_file.hpp"
#include "io/file_bytes.hpp"
#include "io/input_error.hpp"
#include "io/pcd_header.hpp"
#include "io/rgbd_pair.hpp"
#include "io/washington_images.hpp"

namespace ccvfh::io {
namespace fs = std::filesystem;

namespace {

bool isTokenEnd(char c) { return c == '\0' || c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

// The C library's conversions: accept what from_chars does not ("+1", hex floats) and report
// subnormal floats as ERANGE while returning them exactly.
bool storeTokenSlow(const char* begin, const PcdField& f, unsigned char* dst) {
  char* end = nullptr;
  if (f.type == 'F') {
    errno = 0;
    if (f.size == 4) {
      // strtof reports ERANGE for subnormals but still returns them exactly; the Washington
      // files pack their colour into subnormal floats, so ERANGE is not an error here.
      float v = std::strtof(begin, &end);
      if (end == begin) return false;
      std::memcpy(dst, &v, 4);
    } else {
      double v = std::strtod(begin, &end);
      if (end == begin) return false;
      std::memcpy(dst, &v, 8);
    }
  } else if (f.type == 'U') {
    errno = 0;
    if (*begin == '-') return false;
    unsigned long long v = std::strtoull(begin, &end, 10);
    if (end == begin || errno == ERANGE) return false;
    if (f.size < 8 && v > (std::numeric_limits<unsigned long long>::max() >> (64 - 8 * f.size))) return false;
    std::memcpy(dst, &v, f.size);  // little-endian: low bytes first
  } else {
    errno = 0;
    long long v = std::strtoll(begin, &end, 10);
    if (end == begin || errno == ERANGE) return false;
    const long long lim = f.size == 8 ? std::numeric_limits<long long>::max() : (1LL << (8 * f.size - 1)) - 1;
    if (f.size < 8 && (v > lim || v < -lim - 1)) return false;
    std::memcpy(dst, &v, f.size);
  }
  return isTokenEnd(*end);
}

// std::from_chars for a whole float token: correctly rounded like strtof/strtod, so the same bits.
template <typename T>
bool storeFloatFast(const char* begin, const char* line_end, unsigned char* dst) {
  T v;
  const auto r = std::from_chars(begin, line_end, v);
  if (r.ec != std::errc() || !isTokenEnd(*r.ptr)) return false;
  std::memcpy(dst, &v, sizeof v);
  return true;
}

// Stores one ASCII token into the binary layout of field `f` at `dst`. Floats try from_chars
// first, which skips strtof's locale handling: reading alone (`--descriptor color-hist`) was
// 15.8 s of the 83 s CPU of describing the Table I set. Anything from_chars does not take whole
// goes through the C library as before.
bool storeToken(const char* begin, const char* line_end, const PcdField& f, unsigned char* dst) {
  if (f.type == 'F' && (f.size == 4 ? storeFloatFast<float>(begin, line_end, dst)
                                    : storeFloatFast<double>(begin, line_end, dst)))
    return true;
  return storeTokenSlow(begin, f, dst);
}

// The decoded data section: field f of point i starts at base + column[f].offset + i * column[f].stride.
// "binary" is read where it lies in the file's bytes, and "binary_compressed" where LZF put it
// (one field after another): copying either into a packed point layout first cost a 6 MB buffer
// and a pass over it for each mOSD frame, a tenth of ccvfh-segment's whole process.
struct PointData {
  struct Column {
    std::size_t offset = 0, stride = 0;
  };
  std::unique_ptr<unsigned char[]> owned;  // the decoded bytes unless base points into the file
  const unsigned char* base = nullptr;
  std::vector<Column> column;
  const unsigned char* at(int field, std::size_t i) const {
    const Column& c = column[static_cast<std::size_t>(field)];
    return base + c.offset + i * c.stride;
  }
  std::size_t stride(int field) const { return column[static_cast<std::size_t>(field)].stride; }
};

bool isFloat32(const PcdField& f) { return f.type == 'F' && f.size == 4; }

float readFloat32(const unsigned char* p) {
  float v;
  std::memcpy(&v, p, 4);
  return v;
}

// Decodes the data section of any PCD encoding; `bytes` must outlive the result.
PointData decodeData(const std::string& bytes, const PcdHeader& h, const fs::path& path) {
  const std::size_t n = h.points;
  const std::size_t size = n * h.point_step;
  const char* data = bytes.data() + h.data_offset;
  const std::size_t available = bytes.size() - h.data_offset;
  PointData out;
  for (const auto& f : h.fields) out.column.push_back({f.offset, h.point_step});
  if (h.data == "binary") {
    if (available < size)
      throw InputError(path, "is truncated: the header promises " + std::to_string(n) + " points (" +
                                 std::to_string(size) + " bytes) but only " + std::to_string(available) +
                                 " bytes follow", "re-export or re-download the file");
    out.base = reinterpret_cast<const unsigned char*>(data);
  } else if (h.data == "binary_compressed") {
    if (available < 8) throw InputError(path, "is truncated inside its compressed block", "re-export the file");
    std::uint32_t csize = 0, usize = 0;
    std::memcpy(&csize, data, 4);
    std::memcpy(&usize, data + 4, 4);
    if (usize != size)
      throw InputError(path, "compressed block size does not match the header", "the file is corrupt");
    if (csize > available - 8) throw InputError(path, "is truncated inside its compressed block", "re-export the file");
    out.owned.reset(new unsigned char[size > 0 ? size : 1]);  // every byte is written or refused below
    if (size > 0) {
      // liblzf checks every reference against both buffers (CHECK_INPUT, on in Debian's build).
      const unsigned got = lzf_decompress(data + 8, csize, out.owned.get(), usize);
      if (got != usize) throw InputError(path, "compressed data is corrupt", "re-export the file");
    }
    std::size_t start = 0;
    for (std::size_t k = 0; k < h.fields.size(); ++k) {
      const std::size_t fb = static_cast<std::size_t>(h.fields[k].size) * h.fields[k].count;
      out.column[k] = {start, fb};
      start += fb * n;
    }
    out.base = out.owned.get();
  } else {  // ascii
    // Every row holds each value as one character or more, each followed by a space or the newline:
    // a header that promises more rows than the text can hold is a truncated file, told before the
    // header's claim is allocated.
    std::size_t values = 0;
    for (const auto& f : h.fields) values += f.count;
    const std::size_t most_rows = (available + 1) / std::max<std::size_t>(2 * values, 1);
    if (n > most_rows)
      throw InputError(path, "is truncated: the header promises " + std::to_string(n) + " points but its " +
                                 std::to_string(available) + " bytes of text hold at most " +
                                 std::to_string(most_rows), "re-export or re-download the file");
    out.owned.reset(new unsigned char[size > 0 ? size : 1]());
    out.base = out.owned.get();
    unsigned char* aos = out.owned.get();
    std::string text(data, available);
    text.push_back('\n');  // every row, the last one too, now ends in a newline
    std::size_t pos = 0, row = 0;
    while (row < n) {
      while (pos < text.size() && (text[pos] == '\n' || text[pos] == '\r' || text[pos] == ' ' || text[pos] == '\t')) ++pos;
      if (pos >= text.size())
        throw InputError(path, "is truncated: " + std::to_string(row) + " of " + std::to_string(n) + " points present",
                         "re-export or re-download the file");
      const std::size_t eol = text.find('\n', pos);
      text[eol] = '\0';
      const char* cur = text.c_str() + pos;
      const char* line_end = text.c_str() + eol;
      unsigned char* dst = aos + row * h.point_step;
      for (const auto& f : h.fields) {
        for (std::uint32_t c = 0; c < f.count; ++c) {
          while (*cur == ' ' || *cur == '\t') ++cur;
          if (*cur == '\0' || *cur == '\r' || !storeToken(cur, line_end, f, dst + f.offset + c * f.size))
            throw InputError(path, "point " + std::to_string(row) + " has a bad or missing value for field \"" +
                                       f.name + "\"", "the file is corrupt or its header does not match its data");
          while (*cur && *cur != ' ' && *cur != '\t' && *cur != '\r') ++cur;
        }
      }
      pos = eol + 1;
      ++row;
    }
  }
  return out;
}

double readNumber(const unsigned char* p, const PcdField& f) {
  switch (f.type) {
    case 'F':
      if (f.size == 4) { float v; std::memcpy(&v, p, 4); return v; }
      else { double v; std::memcpy(&v, p, 8); return v; }
    case 'U': { std::uint64_t v = 0; std::memcpy(&v, p, f.size); return static_cast<double>(v); }
    default: {
      std::int64_t v = 0;
      std::memcpy(&v, p, f.size);
      const int shift = 64 - 8 * static_cast<int>(f.size);
      if (shift > 0) v = static_cast<std::int64_t>(static_cast<std::uint64_t>(v) << shift) >> shift;
      return static_cast<double>(v);
    }
  }
}

// Field `field` of every point as a label: 0 where it is not a whole number in [0, 2^32).
void readLabels(const PointData& data, int field, const PcdField& f, std::vector<std::uint32_t>& labels) {
  const bool u32 = f.type == 'U' && f.size == 4;  // mOSD's labels: every value is a label
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (u32) {
      std::memcpy(&labels[i], data.at(field, i), 4);
      continue;
    }
    const double l = readNumber(data.at(field, i), f);
    labels[i] = (std::isfinite(l) && l >= 0 && l < 4294967296.0) ? static_cast<std::uint32_t>(l) : 0;
  }
}

std::uint32_t readBits32(const unsigned char* p, const PcdField& f) {
  std::uint32_t v = 0;
  std::memcpy(&v, p, f.size < 4 ? f.size : 4);
  return v;
}

}  // namespace

LoadedCloud loadCloud(const fs::path& path, const LoadOptions& options) {
  if (isColourImagePath(path)) {
    // An explicit depth image makes any colour image the half of a pair, a Washington frame too.
    const WashingtonImageForm form = options.depth.empty() ? washingtonImageForm(path) : WashingtonImageForm::kNone;
    if (form != WashingtonImageForm::kNone) return loadWashingtonImages(path, form, options.camera);
    return loadRgbdPair(path, options.depth, options.camera, options.colour);
  }
  return parseCloud(readFileBytes(path, "PCD file"), path.string());
}

LoadedCloud parseCloud(const std::string& bytes, const std::string& name) {
  const fs::path path(name);
  const PcdHeader h = parsePcdHeader(bytes, name);
  const int ix = h.fieldIndex("x"), iy = h.fieldIndex("y"), iz = h.fieldIndex("z");
  if (ix < 0 || iy < 0 || iz < 0)
    throw InputError(path, "has no x, y, z fields", "ccvfh needs XYZ clouds (XYZRGB or XYZRGBA for colour)");
  int irgb = h.fieldIndex("rgb");
  if (irgb < 0) irgb = h.fieldIndex("rgba");
  const int ilabel = h.fieldIndex("label");
  const int ipx = h.fieldIndex("imX"), ipy = h.fieldIndex("imY");
  const PointData data = decodeData(bytes, h, path);

  LoadedCloud out;
  out.has_pixels = ipx >= 0 && ipy >= 0;
  // The Washington release is the only format here with imX/imY; its frame is x right, y depth, z up.
  const bool washington = out.has_pixels;
  out.format = washington ? "washington-pcd" : "pcd";
  out.frame_conversion = washington ? "washington (x, y, z) -> optical (x, -z, y)" : "none";
  out.has_color = irgb >= 0;
  out.has_labels = ilabel >= 0;
  out.cloud.reset(new Cloud);
  Cloud& c = *out.cloud;
  // Filled by push_back, not resize: one pass over the 10 MB of a Kinect frame, not two.
  c.points.reserve(h.points);
  c.width = h.width;
  c.height = h.height;
  c.is_dense = true;
  if (out.has_labels) out.labels.resize(h.points);
  if (out.has_pixels) { out.pixel_x.resize(h.points); out.pixel_y.resize(h.points); }
  const float nan = std::numeric_limits<float>::quiet_NaN();
  // Float x, y, z (what every Kinect tool writes) are read as floats: the same values as through
  // readNumber's double, at a third of the cost (the loop was half of loading an mOSD frame).
  const bool xyz_float = isFloat32(h.fields[ix]) && isFloat32(h.fields[iy]) && isFloat32(h.fields[iz]);
  const unsigned char* xs = data.at(ix, 0);
  const unsigned char* ys = data.at(iy, 0);
  const unsigned char* zs = data.at(iz, 0);
  const std::size_t x_stride = data.stride(ix), y_stride = data.stride(iy), z_stride = data.stride(iz);
  for (std::size_t i = 0; i < h.points; ++i) {
    double x, y, z;
    if (xyz_float) {
      x = readFloat32(xs + i * x_stride);
      y = readFloat32(ys + i * y_stride);
      z = readFloat32(zs + i * z_stride);
    } else {
      x = readNumber(data.at(ix, i), h.fields[ix]);
      y = readNumber(data.at(iy, i), h.fields[iy]);
      z = readNumber(data.at(iz, i), h.fields[iz]);
    }
    if (washington) { const double depth = y; y = -z; z = depth; }
    pcl::PointXYZRGB& q = c.points.emplace_back();
    // Values beyond float range are as unusable as NaN; treating them so keeps them out of histograms.
    const bool finite = std::abs(x) < 1e30 && std::abs(y) < 1e30 && std::abs(z) < 1e30;  // false for NaN too
    if (finite) {
      q.x = static_cast<float>(x); q.y = static_cast<float>(y); q.z = static_cast<float>(z);
      ++out.finite_points;
    } else {
      q.x = q.y = q.z = nan;
      c.is_dense = false;
    }
    if (irgb < 0) q.r = q.g = q.b = 255;
  }
  if (irgb >= 0) {
    const PcdField& f = h.fields[irgb];
    const bool four = f.size >= 4;  // a fixed-size copy, not memcpy's call for f.size bytes
    for (std::size_t i = 0; i < h.points; ++i) {
      std::uint32_t rgb;
      if (four) std::memcpy(&rgb, data.at(irgb, i), 4);
      else rgb = readBits32(data.at(irgb, i), f);
      pcl::PointXYZRGB& q = c[i];
      q.r = static_cast<std::uint8_t>((rgb >> 16) & 0xff);
      q.g = static_cast<std::uint8_t>((rgb >> 8) & 0xff);
      q.b = static_cast<std::uint8_t>(rgb & 0xff);
    }
  }
  if (out.has_labels) readLabels(data, ilabel, h.fields[ilabel], out.labels);
  if (out.has_pixels) {
    for (std::size_t i = 0; i < h.points; ++i) {
      const double px = readNumber(data.at(ipx, i), h.fields[ipx]);
      const double py = readNumber(data.at(ipy, i), h.fields[ipy]);
      out.pixel_x[i] = (std::isfinite(px) && std::abs(px) < 1e6) ? static_cast<std::int32_t>(std::lround(px)) : -1;
      out.pixel_y[i] = (std::isfinite(py) && std::abs(py) < 1e6) ? static_cast<std::int32_t>(std::lround(py)) : -1;
    }
  }
  return out;
}

LabelImage loadLabels(const fs::path& path) {
  // saveLabels writes a label-only PCD (no x, y, z), which loadCloud rightly refuses as a cloud.
  const std::string bytes = readFileBytes(path, "PCD file");
  const PcdHeader h = parsePcdHeader(bytes, path.string());
  const int il = h.fieldIndex("label");
  if (il >= 0 && (h.fieldIndex("x") < 0 || h.fieldIndex("y") < 0 || h.fieldIndex("z") < 0)) {
    const PointData data = decodeData(bytes, h, path);
    LabelImage li;
    li.width = h.width;
    li.height = h.height;
    li.labels.resize(h.points);
    readLabels(data, il, h.fields[il], li.labels);
    return li;
  }
  LoadedCloud lc = parseCloud(bytes, path.string());
  if (!lc.has_labels) throw InputError(path, "has no \"label\" field", "pass a labels.pcd or an mOSD scene");
  LabelImage li;
  li.width = lc.cloud->width;
  li.height = lc.cloud->height;
  li.labels = std::move(lc.labels);
  return li;
}

namespace {

// Binary PCD writer of our own (pcl_io would bring VTK and OpenNI into every tool); PCL reads it back. Layout per the PCD
// spec: an ASCII header, then width*height packed records. fill(put) calls put(i, record) for every record, which
// goes straight to the file's bytes: a cloud is never copied whole in between (object cuts of a frame are megabytes).
template <typename Record, typename Fill>
void writeBinaryPcd(const fs::path& path, const char* fields_lines, std::uint32_t width, std::uint32_t height,
                    std::size_t points, Fill&& fill) {
  std::string out = "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\n";
  out += fields_lines;
  out += "WIDTH " + std::to_string(width) + "\nHEIGHT " + std::to_string(height) +
         "\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + std::to_string(points) + "\nDATA binary\n";
  const std::size_t header = out.size();
  out.resize(header + points * sizeof(Record));
  char* data = out.data() + header;  // not aligned for Record: each one is copied in
  fill([data](std::size_t i, const Record& r) { std::memcpy(data + i * sizeof(Record), &r, sizeof(Record)); });
  writeFileAtomic(path, out);
}

struct XyzRgbRecord { float x, y, z; std::uint32_t rgb; };
constexpr const char* kXyzRgbFields = "FIELDS x y z rgb\nSIZE 4 4 4 4\nTYPE F F F U\nCOUNT 1 1 1 1\n";

XyzRgbRecord xyzRgbRecord(const pcl::PointXYZRGB& p) {
  return {p.x, p.y, p.z, (std::uint32_t{p.r} << 16) | (std::uint32_t{p.g} << 8) | std::uint32_t{p.b}};
}

}  // namespace

void saveCloud(const fs::path& path, const Cloud& cloud) {
  const std::uint32_t w = cloud.height > 1 ? cloud.width : static_cast<std::uint32_t>(cloud.size());
  const std::uint32_t h = cloud.height > 1 ? cloud.height : 1;
  writeBinaryPcd<XyzRgbRecord>(path, kXyzRgbFields, w, h, cloud.size(), [&](auto put) {
    for (std::size_t i = 0; i < cloud.size(); ++i) put(i, xyzRgbRecord(cloud[i]));
  });
}

void saveCloudCut(const fs::path& path, const Cloud& scene, const std::vector<int>& indices, const PixelWindow& box) {
  if (box.width == 0) {
    const auto n = static_cast<std::uint32_t>(indices.size());
    writeBinaryPcd<XyzRgbRecord>(path, kXyzRgbFields, n, 1, n, [&](auto put) {
      for (std::size_t k = 0; k < indices.size(); ++k) put(k, xyzRgbRecord(scene[indices[k]]));
    });
    return;
  }
  const std::size_t n = std::size_t{box.width} * box.height;
  writeBinaryPcd<XyzRgbRecord>(path, kXyzRgbFields, box.width, box.height, n, [&](auto put) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (std::size_t k = 0; k < n; ++k) put(k, XyzRgbRecord{nan, nan, nan, 0});
    for (int i : indices) {
      const std::uint32_t u = static_cast<std::uint32_t>(i) % scene.width - box.x,
                          v = static_cast<std::uint32_t>(i) / scene.width - box.y;
      put(std::size_t{v} * box.width + u, xyzRgbRecord(scene[i]));
    }
  });
}

void saveLabels(const fs::path& path, const pcl::PointCloud<pcl::Label>& labels) {
  const std::uint32_t w = labels.height > 1 ? labels.width : static_cast<std::uint32_t>(labels.size());
  const std::uint32_t h = labels.height > 1 ? labels.height : 1;
  writeBinaryPcd<std::uint32_t>(path, "FIELDS label\nSIZE 4\nTYPE U\nCOUNT 1\n", w, h, labels.size(),
                                [&](auto put) {
                                  for (std::size_t i = 0; i < labels.size(); ++i) put(i, labels[i].label);
                                });
}

}  // namespace ccvfh::io
