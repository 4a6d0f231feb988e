#pragma once
// Helpers of the tests that run decks and read their result files: a
// temporary directory per test, text files, summary.json values, HDF5
// datasets.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "support/deck_text.hpp"  // contains()

namespace demfem::test {

namespace fs = std::filesystem;

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, sep)) out.push_back(item);
  return out;
}

// The rows of a CSV text as numbers: the header line, empty lines and '#'
// comments left out (the result files: glstat.csv, measure_ID.csv, ...).
inline std::vector<std::vector<double>> csv_rows(const std::string& text) {
  std::vector<std::vector<double>> out;
  const std::vector<std::string> lines = split(text, '\n');
  for (size_t k = 1; k < lines.size(); ++k) {
    if (lines[k].empty() || lines[k][0] == '#') continue;
    std::vector<double> row;
    for (const std::string& cell : split(lines[k], ',')) row.push_back(std::stod(cell));
    out.push_back(std::move(row));
  }
  return out;
}

// The raw text of "key": value in summary.json.
inline std::string json_value(const std::string& json, const std::string& key) {
  const std::string tag = "\"" + key + "\": ";
  const size_t a = json.find(tag);
  if (a == std::string::npos) return "<missing " + key + ">";
  const size_t b = json.find_first_of(",\n}", a + tag.size());
  return json.substr(a + tag.size(), b - a - tag.size());
}

// A fresh directory per test, removed afterwards.
class TempDir : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir = fs::temp_directory_path() /
          ("demfem_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }
  std::string write(const std::string& name, const std::string& text) const {
    const fs::path p = dir / name;
    std::ofstream(p) << text;
    return p.string();
  }
  fs::path dir;
};

struct Dataset {
  int rank = -1;
  hsize_t dims[2] = {0, 0};
};

inline Dataset shape(hid_t file, const std::string& name) {
  Dataset d;
  const hid_t set = H5Dopen2(file, name.c_str(), H5P_DEFAULT);
  if (set < 0) return d;
  const hid_t space = H5Dget_space(set);
  d.rank = H5Sget_simple_extent_ndims(space);
  H5Sget_simple_extent_dims(space, d.dims, nullptr);
  H5Sclose(space);
  H5Dclose(set);
  return d;
}

template <class T>
std::vector<T> read_all(hid_t file, const std::string& name, hid_t type, size_t count) {
  std::vector<T> out(count);
  const hid_t set = H5Dopen2(file, name.c_str(), H5P_DEFAULT);
  EXPECT_GE(set, 0) << name;
  if (set < 0) return {};
  EXPECT_GE(H5Dread(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()), 0) << name;
  H5Dclose(set);
  return out;
}

}  // namespace demfem::test
