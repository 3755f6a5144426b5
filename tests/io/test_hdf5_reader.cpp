// Hdf5Reader on files written by Hdf5Writer: structure, shapes, numeric and string datasets,
// attributes of every type, and errors for everything that is not there or not readable.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <cstdint>
#include <functional>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <hdf5.h>

#include "aiauv/io/hdf5_reader.hpp"
#include "aiauv/io/hdf5_writer.hpp"
#include "support/sim_support.hpp"

namespace aiauv::test {
namespace {

using Shape = std::vector<std::int64_t>;

class SimHdf5Reader : public ::testing::Test {
 protected:
  SimHdf5Reader() : path_(dir_.file("sample.h5")) {
    Hdf5Writer w(path_, 4, 2);  // 4-sample chunks: 10 samples span three chunks
    const int scalar = w.addSeries("/time", {}, "s", "time");
    const int vector = w.addSeries("/a/b/vector", {3}, "m", "");
    const int matrix = w.addSeries("/a/matrix", {2, 3}, "", "a 2 x 3 sample");
    for (int k = 0; k < 10; ++k) {
      const double t = 0.1 * k;
      w.append(scalar, &t);
      const double v[3] = {double(k), 10.0 + k, -1.0 * k};
      w.append(vector, v);
      double m[6];
      for (int i = 0; i < 6; ++i)
        m[i] = 100.0 * k + i;
      w.append(matrix, m);
    }
    w.addSeries("/empty", {2}, "", "");
    w.writeArray("/fixed/array", {1, 2, 3, 4, 5, 6}, {3, 2}, "kg");
    w.writeStrings("/fixed/names", {"alpha", "", "gamma with spaces", "ünïcode"});
    w.writeStrings("/fixed/no_names", {});
    w.setAttribute("/", "title", std::string("a sample file"));
    w.setAttribute("/", "pi", 3.14159);
    w.setAttribute("/", "count", std::int64_t{-42});
    w.setAttribute("/", "big", std::int64_t{1} << 53);
    w.setAttribute("/a", "note", std::string("on a group"));
    w.setAttribute("/time", "offset", 0.5);
    w.setAttributeStrings("/a", "one_name", {"x"});
    w.setAttributeStrings("/a", "names", {"x", "pitch"});
    w.setAttribute("/", "title", std::string("overwritten title"));
    w.close();
  }

  TempDir dir_;
  std::string path_;
};

TEST_F(SimHdf5Reader, ListsEveryDatasetRecursively) {
  const Hdf5Reader r(path_);
  EXPECT_EQ(r.path(), path_);
  EXPECT_EQ(r.datasetPaths(),
            (std::vector<std::string>{"/a/b/vector", "/a/matrix", "/empty", "/fixed/array",
                                      "/fixed/names", "/fixed/no_names", "/time"}));
  EXPECT_EQ(r.groupMembers("/"), (std::vector<std::string>{"a", "empty", "fixed", "time"}));
  EXPECT_EQ(r.groupMembers("/a"), (std::vector<std::string>{"b", "matrix"}));
  EXPECT_THROW(r.groupMembers("/time"), Hdf5Error);
}

TEST_F(SimHdf5Reader, ExistenceAndObjectKinds) {
  const Hdf5Reader r(path_);
  for (const char* p : {"/", "", "/a", "/a/b", "/a/b/vector", "a/b/vector", "/a//b/", "/time"})
    EXPECT_TRUE(r.exists(p)) << p;
  for (const char* p : {"/nope", "/a/nope", "/nope/deeper/still", "/time/child", "/a/b/vector/x"})
    EXPECT_FALSE(r.exists(p)) << p;
  EXPECT_TRUE(r.isGroup("/"));
  EXPECT_TRUE(r.isGroup("/a/b"));
  EXPECT_FALSE(r.isGroup("/time"));
  EXPECT_TRUE(r.isDataset("/time"));
  EXPECT_FALSE(r.isDataset("/a"));
  EXPECT_FALSE(r.isDataset("/nope"));
}

TEST_F(SimHdf5Reader, ShapesAndNumericData) {
  const Hdf5Reader r(path_);
  EXPECT_EQ(r.shape("/time"), (Shape{10}));
  EXPECT_EQ(r.shape("/a/b/vector"), (Shape{10, 3}));
  EXPECT_EQ(r.shape("/a/matrix"), (Shape{10, 2, 3}));
  EXPECT_EQ(r.shape("/empty"), (Shape{0, 2}));
  EXPECT_EQ(r.shape("/fixed/array"), (Shape{3, 2}));
  EXPECT_EQ(r.valueKind("/time"), Hdf5ValueKind::kFloat);
  EXPECT_EQ(r.valueKind("/fixed/names"), Hdf5ValueKind::kString);

  const Hdf5Array t = r.readDoubles("/time");
  ASSERT_EQ(t.shape, (Shape{10}));
  EXPECT_EQ(t.rank(), 1);
  for (int k = 0; k < 10; ++k)
    EXPECT_EQ(t.data[k], 0.1 * k);
  const Hdf5Array m = r.readDoubles("/a/matrix");
  EXPECT_EQ(m.size(), 60);
  EXPECT_EQ(m.at({7, 1, 2}), 705.0);  // row-major: sample 7, row 1, column 2
  EXPECT_EQ(m.data[7 * 6 + 1 * 3 + 2], 705.0);
  EXPECT_THROW(m.at({10, 0, 0}), std::out_of_range);
  EXPECT_THROW(m.at({1, 2}), std::out_of_range);
  const Hdf5Array v = r.readDoubles("a/b/vector");
  EXPECT_EQ(v.at({9, 1}), 19.0);
  const Hdf5Array a = r.readDoubles("/fixed/array");
  EXPECT_EQ(a.data, (std::vector<double>{1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(a.at({2, 0}), 5.0);
  const Hdf5Array e = r.readDoubles("/empty");
  EXPECT_EQ(e.size(), 0);
  EXPECT_TRUE(e.data.empty());
}

// A sample of size 0 (/actuators/thrust of a robot without thrusters) still counts its rows:
// 10 samples over 4-sample chunks give a 10 x 0 dataset (this used to divide by the sample size).
TEST(SimHdf5Writer, ZeroWidthSeriesCountsItsSamples) {
  TempDir dir;
  const std::string path = dir.file("zero_width.h5");
  {
    Hdf5Writer w(path, 4, 2);
    const int none = w.addSeries("/none", {0}, "N", "");
    const int time = w.addSeries("/time", {}, "s", "");
    for (int k = 0; k < 10; ++k) {
      const double t = 0.1 * k;
      w.append(none, nullptr);
      w.append(time, &t);
      EXPECT_EQ(w.size(none), k + 1);
    }
    w.close();
  }
  const Hdf5Reader r(path);
  EXPECT_EQ(r.shape("/none"), (Shape{10, 0}));
  EXPECT_EQ(r.readDoubles("/none").size(), 0);
  EXPECT_EQ(r.shape("/time"), (Shape{10}));
}

// The writer shuffles and deflates each chunk itself (H5Dwrite_chunk): the datasets declare
// HDF5's shuffle and deflate filters, and HDF5's own pipeline reads them back bit for bit at
// every level, smooth data (deflated) and random bytes (deflate skipped, stored shuffled) alike,
// whole chunks and the padded last one.
TEST(SimHdf5Writer, ChunksAreShuffledAndDeflatedAsHdf5ReadsThem) {
  TempDir dir;
  std::mt19937_64 rng(17u);
  std::vector<double> smooth, noise;
  for (int k = 0; k < 11 * 3; ++k) {
    smooth.push_back(0.25 * (k % 7));  // short mantissas: zero low bytes, deflated
    const std::uint64_t bits = rng();
    double d;
    std::memcpy(&d, &bits, sizeof d);
    noise.push_back(std::isfinite(d) ? d : 1.0);
  }
  for (int level : {0, 1, 9}) {
    const std::string path = dir.file("filters" + std::to_string(level) + ".h5");
    {
      Hdf5Writer w(path, 4, level);
      const int a = w.addSeries("/smooth", {3}, "", "");
      const int b = w.addSeries("/noise", {3}, "", "");
      for (int k = 0; k < 11; ++k) {  // two whole chunks and a last one of 3 samples
        w.append(a, &smooth[3 * k]);
        w.append(b, &noise[3 * k]);
      }
      w.close();
    }
    const Hdf5Reader r(path);
    EXPECT_EQ(r.readDoubles("/smooth").data, smooth) << "level " << level;
    EXPECT_EQ(r.readDoubles("/noise").data, noise) << "level " << level;
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    ASSERT_GE(file, 0);
    const hid_t ds = H5Dopen2(file, "/smooth", H5P_DEFAULT);
    const hid_t dcpl = H5Dget_create_plist(ds);
    ASSERT_EQ(H5Pget_nfilters(dcpl), 2);
    unsigned flags = 0, cd[1] = {0};
    size_t n_cd = 1;
    EXPECT_EQ(H5Pget_filter2(dcpl, 0, &flags, &n_cd, cd, 0, nullptr, nullptr), H5Z_FILTER_SHUFFLE);
    n_cd = 1;
    EXPECT_EQ(H5Pget_filter2(dcpl, 1, &flags, &n_cd, cd, 0, nullptr, nullptr), H5Z_FILTER_DEFLATE);
    EXPECT_EQ(cd[0], static_cast<unsigned>(level));
    // A chunk read raw is a zlib stream where deflate paid off (level > 0, smooth data).
    if (level > 0) {
      std::uint32_t mask = 99;
      hsize_t storage = 0;
      const hsize_t offset[2] = {0, 0};
      ASSERT_GE(H5Dget_chunk_storage_size(ds, offset, &storage), 0);
      std::vector<unsigned char> raw(storage);
      ASSERT_GE(H5Dread_chunk(ds, H5P_DEFAULT, offset, &mask, raw.data()), 0);
      EXPECT_EQ(mask, 0u);
      EXPECT_LT(storage, 4u * 3u * sizeof(double));
      EXPECT_EQ(raw[0], 0x78);  // zlib's header: deflate, 32 kB window
    }
    H5Pclose(dcpl);
    H5Dclose(ds);
    H5Fclose(file);
  }
}

TEST_F(SimHdf5Reader, StringDatasets) {
  const Hdf5Reader r(path_);
  EXPECT_EQ(r.readStrings("/fixed/names"),
            (std::vector<std::string>{"alpha", "", "gamma with spaces", "ünïcode"}));
  EXPECT_TRUE(r.readStrings("/fixed/no_names").empty());
  EXPECT_EQ(r.shape("/fixed/no_names"), (Shape{0}));
}

TEST_F(SimHdf5Reader, AttributesOfEveryType) {
  const Hdf5Reader r(path_);
  EXPECT_TRUE(r.hasAttribute("/", "title"));
  EXPECT_FALSE(r.hasAttribute("/", "nope"));
  EXPECT_FALSE(r.hasAttribute("/nope", "title"));
  EXPECT_EQ(r.readStringAttribute("/", "title"), "overwritten title");
  EXPECT_EQ(r.readDoubleAttribute("/", "pi"), 3.14159);
  EXPECT_EQ(r.readIntAttribute("/", "count"), -42);
  EXPECT_EQ(r.readIntAttribute("/", "big"), std::int64_t{1} << 53);
  EXPECT_EQ(r.readDoubleAttribute("/", "count"), -42.0);  // integers read as doubles too
  EXPECT_EQ(r.readStringAttribute("/a", "note"), "on a group");
  EXPECT_EQ(r.readStringAttribute("/time", "units"), "s");
  EXPECT_EQ(r.readStringAttribute("/time", "description"), "time");
  EXPECT_EQ(r.readDoubleAttribute("/time", "offset"), 0.5);
  EXPECT_FALSE(r.hasAttribute("/a/b/vector", "description"));  // empty: not written
  EXPECT_EQ(r.attributeKind("/", "title"), Hdf5ValueKind::kString);
  EXPECT_EQ(r.attributeKind("/", "pi"), Hdf5ValueKind::kFloat);
  EXPECT_EQ(r.attributeKind("/", "count"), Hdf5ValueKind::kInteger);
  std::vector<std::string> names = r.attributeNames("/");
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"big", "count", "pi", "title"}));
  EXPECT_EQ(r.attributeNames("/fixed").size(), 0u);
}

TEST_F(SimHdf5Reader, AttributeShapeTellsAStringFromAListOfOne) {
  const Hdf5Reader r(path_);
  EXPECT_EQ(r.attributeShape("/", "title"), Shape{});
  EXPECT_EQ(r.attributeShape("/", "pi"), Shape{});
  EXPECT_EQ(r.attributeShape("/a", "one_name"), (Shape{1}));
  EXPECT_EQ(r.attributeShape("/a", "names"), (Shape{2}));
  EXPECT_EQ(r.readStringsAttribute("/a", "names"), (std::vector<std::string>{"x", "pitch"}));
  EXPECT_THROW(r.attributeShape("/a", "nope"), Hdf5Error);
}

TEST_F(SimHdf5Reader, ErrorsNameTheFileAndTheObject) {
  const Hdf5Reader r(path_);
  const auto expectError = [&](const std::function<void()>& f, const std::string& fragment) {
    try {
      f();
      ADD_FAILURE() << "no Hdf5Error";
    } catch (const Hdf5Error& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(path_), std::string::npos) << what;
      EXPECT_NE(what.find(fragment), std::string::npos) << what;
    }
  };
  expectError([&] { r.readDoubles("/nope"); }, "/nope: no such dataset");
  expectError([&] { r.shape("/a"); }, "/a: is a group");
  expectError([&] { r.readDoubles("/fixed/names"); }, "not numbers");
  expectError([&] { r.readStrings("/time"); }, "not strings");
  expectError([&] { r.readStringAttribute("/", "nope"); }, "no such attribute");
  expectError([&] { r.readStringAttribute("/", "pi"); }, "not strings");
  expectError([&] { r.readDoubleAttribute("/", "title"); }, "not numbers");
  expectError([&] { r.readIntAttribute("/", "pi"); }, "not integers");
  expectError([&] { r.readStringAttribute("/nope", "x"); }, "no such group or dataset");
  expectError([&] { r.attributeNames("/nope"); }, "no such group or dataset");
}

TEST_F(SimHdf5Reader, OpeningMissingOrForeignFilesFails) {
  EXPECT_THROW(Hdf5Reader(dir_.file("missing.h5")), Hdf5Error);
  const std::string text = dir_.write("not.h5", "just text\n");
  try {
    const Hdf5Reader r(text);
    FAIL() << "opened a text file";
  } catch (const Hdf5Error& e) {
    EXPECT_NE(std::string(e.what()).find("not an HDF5 file"), std::string::npos) << e.what();
  }
  EXPECT_THROW(Hdf5Reader(dir_.path()), Hdf5Error);  // a directory
}

TEST_F(SimHdf5Reader, MovesAndCoexistsWithOtherReaders) {
  Hdf5Reader a(path_);
  const Hdf5Reader b(path_);
  Hdf5Reader c = std::move(a);
  EXPECT_EQ(c.readDoubles("/time").size(), 10);
  EXPECT_EQ(b.readDoubles("/time").size(), 10);
}

}  // namespace
}  // namespace aiauv::test
