#include "io/scene_box_labels.hpp"

#include <cstring>
#include <map>

#include <gtest/gtest.h>
#include <matio.h>

#include "io/input_error.hpp"
#include "support/test_support.hpp"

namespace ccvfh::io {
namespace {
using test::ScratchDir;

matvar_t* text(const char* s) {
  size_t dims[2] = {1, std::strlen(s)};
  return Mat_VarCreate(nullptr, MAT_C_CHAR, MAT_T_UINT8, 2, dims, const_cast<char*>(s), 0);
}
matvar_t* number(double v) {
  size_t dims[2] = {1, 1};
  return Mat_VarCreate(nullptr, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, &v, 0);
}

struct Box { const char* category; int instance, top, bottom, left, right; };

// A struct array the way the dataset stores one frame's boxes.
matvar_t* frameBoxes(const std::vector<Box>& boxes) {
  const char* fields[] = {"category", "instance", "top", "bottom", "left", "right"};
  size_t dims[2] = {1, boxes.size()};
  matvar_t* s = Mat_VarCreateStruct(nullptr, 2, dims, fields, 6);
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    Mat_VarSetStructFieldByName(s, "category", i, text(boxes[i].category));
    Mat_VarSetStructFieldByName(s, "instance", i, number(boxes[i].instance));
    Mat_VarSetStructFieldByName(s, "top", i, number(boxes[i].top));
    Mat_VarSetStructFieldByName(s, "bottom", i, number(boxes[i].bottom));
    Mat_VarSetStructFieldByName(s, "left", i, number(boxes[i].left));
    Mat_VarSetStructFieldByName(s, "right", i, number(boxes[i].right));
  }
  return s;
}

// Writes a MATLAB 5 file with `name` = a 1 x frames.size() cell array.
void writeLabels(const std::filesystem::path& path, const std::vector<std::vector<Box>>& frames,
                 const char* name = "bboxes", mat_ft version = MAT_FT_MAT5) {
  mat_t* mat = Mat_CreateVer(path.c_str(), nullptr, version);
  ASSERT_NE(mat, nullptr);
  size_t dims[2] = {1, frames.size()};
  matvar_t* cell = Mat_VarCreate(name, MAT_C_CELL, MAT_T_CELL, 2, dims, nullptr, 0);
  for (std::size_t f = 0; f < frames.size(); ++f) {
    if (frames[f].empty()) {
      size_t empty_dims[2] = {0, 0};
      Mat_VarSetCell(cell, static_cast<int>(f), Mat_VarCreate(nullptr, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, empty_dims, nullptr, 0));
    } else {
      Mat_VarSetCell(cell, static_cast<int>(f), frameBoxes(frames[f]));
    }
  }
  ASSERT_EQ(Mat_VarWrite(mat, cell, MAT_COMPRESSION_NONE), 0);
  Mat_VarFree(cell);
  Mat_Close(mat);
}

TEST(SceneBoxLabels, AFileWrittenByLibmatioIsReadBack) {
  ScratchDir dir;
  writeLabels(dir / "v.mat", {{{"cap", 1, 10, 20, 30, 45}, {"coffee_mug", 2, 100, 180, 200, 260}}, {}, {{"bowl", 1, 1, 480, 1, 640}}});
  const SceneBoxLabels l = readSceneBoxLabels(dir / "v.mat");
  ASSERT_EQ(l.frames.size(), 3u);
  ASSERT_EQ(l.frames[0].size(), 2u);
  EXPECT_TRUE(l.frames[1].empty());
  ASSERT_EQ(l.frames[2].size(), 1u);
  const LabelledBox& b = l.frames[0][1];
  EXPECT_EQ(b.category, "coffee_mug");
  EXPECT_EQ(b.instance, 2);
  // MATLAB's 1-based inclusive rows and columns become 0-based inclusive pixels.
  EXPECT_EQ(b.top, 99);
  EXPECT_EQ(b.bottom, 179);
  EXPECT_EQ(b.left, 199);
  EXPECT_EQ(b.right, 259);
  EXPECT_EQ(l.frames[2][0].right, 639);
}

std::string labelFileErrorOf(const std::filesystem::path& p) {
  try {
    readSceneBoxLabels(p);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(SceneBoxLabels, DamagedAndForeignFilesAreOneLineErrors) {
  ScratchDir dir;
  test::writeText(dir / "garbage.mat", std::string(300, 'x'));
  EXPECT_NE(labelFileErrorOf(dir / "garbage.mat").find("is not a MATLAB MAT-file"), std::string::npos) << labelFileErrorOf(dir / "garbage.mat");
  writeLabels(dir / "other.mat", {{{"cap", 1, 1, 2, 3, 4}}}, "something_else");
  EXPECT_NE(labelFileErrorOf(dir / "other.mat").find("no readable variable \"bboxes\""), std::string::npos);
  writeLabels(dir / "bad.mat", {{{"cap", 1, 0, 2, 3, 4}}});  // row 0 is not a 1-based index
  EXPECT_NE(labelFileErrorOf(dir / "bad.mat").find("frame 1 box 1 top"), std::string::npos) << labelFileErrorOf(dir / "bad.mat");
  EXPECT_NE(labelFileErrorOf(dir / "missing.mat").find("does not exist"), std::string::npos);
  // A real label file cut short.
  writeLabels(dir / "full.mat", {{{"cap", 1, 10, 20, 30, 45}}, {{"bowl", 1, 1, 2, 3, 4}}});
  const std::string bytes = test::readText(dir / "full.mat");
  test::writeText(dir / "cut.mat", bytes.substr(0, bytes.size() - 60));
  const std::string cut = labelFileErrorOf(dir / "cut.mat");
  EXPECT_NE(cut, "(no error)");
  EXPECT_EQ(cut.find('\n'), std::string::npos);
}

// The dataset's own file: MATLAB 5, its variable zlib-compressed (data type 15).
TEST(SceneBoxLabels, ReadsTheRealTable1Labels) {
  CCVFH_REQUIRE_REAL_DATA(mat, "wrgbd-scenes/table_1.mat");
  const SceneBoxLabels l = readSceneBoxLabels(mat);
  EXPECT_EQ(l.frames.size(), 125u);
  std::map<std::string, int> count;
  for (const auto& f : l.frames)
    for (const auto& b : f) {
      ++count[b.category];
      EXPECT_LE(b.right, 639);
      EXPECT_LE(b.bottom, 479);
    }
  // The counts ../shared/data/real/README.md gives for the whole video.
  EXPECT_EQ(count["cap"], 213);
  EXPECT_EQ(count["coffee_mug"], 149);
  EXPECT_EQ(count["cereal_box"], 119);
  EXPECT_EQ(count["bowl"], 114);
  EXPECT_EQ(count["soda_can"], 73);
  EXPECT_EQ(count["flashlight"], 72);
}

}  // namespace
}  // namespace ccvfh::io
