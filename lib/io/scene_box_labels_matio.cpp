// Washington Scenes labels through libmatio: the body of libccvfh_io_matio.so (matio_module.hpp).
#include "io/matio_module.hpp"

#include <cmath>
#include <cstring>
#include <memory>
#include <mutex>

#include <matio.h>

#include "io/input_error.hpp"

namespace ccvfh::io {
namespace fs = std::filesystem;

namespace {

// libmatio prints its errors to stderr and, for some, aborts; the library must do neither.
// The last message is kept and reported through InputError instead.
thread_local std::string last_matio_message;
void keepMatioMessage(int, char* message) { last_matio_message = message ? message : ""; }
void silenceMatio() {
  static std::once_flag once;
  std::call_once(once, [] { Mat_LogInitFunc("ccvfh", keepMatioMessage); });
}

struct MatCloser {
  void operator()(mat_t* m) const { Mat_Close(m); }
};
struct VarFreer {
  void operator()(matvar_t* v) const { Mat_VarFree(v); }
};

std::size_t elementCount(const matvar_t* v) {
  std::size_t n = 1;
  for (int i = 0; i < v->rank; ++i) n *= v->dims[i];
  return n;
}

[[noreturn]] void bad(const fs::path& mat, const std::string& what) {
  throw InputError(mat, what, "expected a Washington RGB-D Scenes v1 label file (bboxes: cell array of struct arrays)");
}

double numberAt(const fs::path& mat, const matvar_t* v, const std::string& where) {
  if (!v || !v->data || elementCount(v) < 1 || v->isComplex) bad(mat, where + " is not a number");
  switch (v->class_type) {
    case MAT_C_DOUBLE: return *static_cast<const double*>(v->data);
    case MAT_C_SINGLE: return *static_cast<const float*>(v->data);
    case MAT_C_INT8: return *static_cast<const std::int8_t*>(v->data);
    case MAT_C_UINT8: return *static_cast<const std::uint8_t*>(v->data);
    case MAT_C_INT16: return *static_cast<const std::int16_t*>(v->data);
    case MAT_C_UINT16: return *static_cast<const std::uint16_t*>(v->data);
    case MAT_C_INT32: return *static_cast<const std::int32_t*>(v->data);
    case MAT_C_UINT32: return *static_cast<const std::uint32_t*>(v->data);
    case MAT_C_INT64: return static_cast<double>(*static_cast<const std::int64_t*>(v->data));
    case MAT_C_UINT64: return static_cast<double>(*static_cast<const std::uint64_t*>(v->data));
    default: bad(mat, where + " is not a number");
  }
}

std::string textAt(const fs::path& mat, const matvar_t* v, const std::string& where) {
  if (!v || v->class_type != MAT_C_CHAR) bad(mat, where + " is not a string");
  const std::size_t n = elementCount(v);
  if (n == 0 || !v->data) return {};
  std::string s;
  if (v->data_size == 1) {
    s.assign(static_cast<const char*>(v->data), n);
  } else if (v->data_size == 2) {  // MATLAB's UTF-16 char arrays; the labels are ASCII
    const auto* c = static_cast<const std::uint16_t*>(v->data);
    for (std::size_t i = 0; i < n; ++i) s.push_back(c[i] < 128 ? static_cast<char>(c[i]) : '?');
  } else {
    bad(mat, where + " has characters of " + std::to_string(v->data_size) + " bytes");
  }
  return s;
}

int pixelIndex(const fs::path& mat, double v, const std::string& where) {
  if (!std::isfinite(v) || v < 1 || v > 100000 || v != std::floor(v))
    bad(mat, where + " is " + std::to_string(v) + ", not a 1-based pixel index");
  return static_cast<int>(v) - 1;
}

}  // namespace

SceneBoxLabels readSceneBoxLabelsWithMatio(const fs::path& mat) {
  silenceMatio();
  std::error_code ec;
  if (!fs::exists(mat, ec)) throw InputError(mat, "does not exist", "check the path");
  if (fs::is_directory(mat, ec)) throw InputError(mat, "is a folder, not a .mat file", "pass the video's .mat label file");
  last_matio_message.clear();
  std::unique_ptr<mat_t, MatCloser> file(Mat_Open(mat.string().c_str(), MAT_ACC_RDONLY));
  if (!file) bad(mat, "is not a MATLAB MAT-file libmatio can open" + (last_matio_message.empty() ? "" : " (" + last_matio_message + ")"));
  std::unique_ptr<matvar_t, VarFreer> bboxes(Mat_VarRead(file.get(), "bboxes"));
  if (!bboxes) bad(mat, "has no readable variable \"bboxes\"");
  if (bboxes->class_type != MAT_C_CELL) bad(mat, "\"bboxes\" is not a cell array");
  SceneBoxLabels out;
  const std::size_t frames = elementCount(bboxes.get());
  out.frames.resize(frames);
  static const char* kFields[] = {"category", "instance", "top", "bottom", "left", "right"};
  for (std::size_t f = 0; f < frames; ++f) {
    matvar_t* cell = Mat_VarGetCell(bboxes.get(), static_cast<int>(f));
    const std::string where_frame = "frame " + std::to_string(f + 1);
    if (!cell || cell->class_type == MAT_C_EMPTY || elementCount(cell) == 0) continue;
    if (cell->class_type != MAT_C_STRUCT) bad(mat, where_frame + ": the cell is not a struct array");
    for (const char* field : kFields)
      if (!Mat_VarGetStructFieldByName(cell, field, 0)) bad(mat, where_frame + ": no field \"" + field + "\"");
    const std::size_t k = elementCount(cell);
    for (std::size_t i = 0; i < k; ++i) {
      const std::string where = where_frame + " box " + std::to_string(i + 1);
      LabelledBox b;
      b.category = textAt(mat, Mat_VarGetStructFieldByName(cell, "category", i), where + " category");
      const double instance = numberAt(mat, Mat_VarGetStructFieldByName(cell, "instance", i), where + " instance");
      if (!std::isfinite(instance) || instance < 0 || instance > 1e6) bad(mat, where + ": instance is not a count");
      b.instance = static_cast<int>(instance);
      b.top = pixelIndex(mat, numberAt(mat, Mat_VarGetStructFieldByName(cell, "top", i), where + " top"), where + " top");
      b.bottom = pixelIndex(mat, numberAt(mat, Mat_VarGetStructFieldByName(cell, "bottom", i), where + " bottom"), where + " bottom");
      b.left = pixelIndex(mat, numberAt(mat, Mat_VarGetStructFieldByName(cell, "left", i), where + " left"), where + " left");
      b.right = pixelIndex(mat, numberAt(mat, Mat_VarGetStructFieldByName(cell, "right", i), where + " right"), where + " right");
      if (b.category.empty()) bad(mat, where + ": empty category");
      if (b.right < b.left || b.bottom < b.top) bad(mat, where + ": right < left or bottom < top");
      out.frames[f].push_back(std::move(b));
    }
  }
  return out;
}

}  // namespace ccvfh::io
