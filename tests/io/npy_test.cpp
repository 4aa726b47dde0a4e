#include "io/npy.h"

#include <cstring>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <limits>
#include <sstream>
#include <string>

#include "io/atomic_file.h"
#include "test_paths.h"
#include "util/error.h"

namespace synopsis {
namespace {

namespace fs = std::filesystem;

using testing::slurp;

std::string float_bytes(std::initializer_list<float> values) {
  std::string s;
  for (float v : values) s.append(reinterpret_cast<const char*>(&v), sizeof v);
  return s;
}

// A v1.0 file with the given header dict (padded to 64) and data bytes.
std::string npy_file(const std::string& dict, const std::string& data) {
  std::string header = dict;
  while ((10 + header.size() + 1) % 64 != 0) header += ' ';
  header += '\n';
  std::string file("\x93NUMPY\x01\x00", 8);
  file += static_cast<char>(header.size() & 0xff);
  file += static_cast<char>(header.size() >> 8);
  return file + header + data;
}

TEST(Npy, HeaderBytesAreExactlyNumpys) {
  const fs::path path = testing::scratch_dir("npy_header") / "m.npy";
  Eigen::MatrixXf m(3, 2);
  m << 1, 2, 3, 4, 5, 6;
  write_npy(path, m);
  const std::string bytes = slurp(path);

  const std::string dict = "{'descr': '<f4', 'fortran_order': False, 'shape': (3, 2), }";
  // 10 bytes of preamble + 59 of dict + newline = 70, padded with 58 spaces to 128.
  const std::string expected_header = std::string("\x93NUMPY\x01\x00\x76\x00", 10) + dict + std::string(58, ' ') + "\n";
  ASSERT_EQ(bytes.size(), 128u + 6 * 4);
  EXPECT_EQ(bytes.substr(0, 128), expected_header);
  EXPECT_EQ(bytes.substr(128), float_bytes({1, 2, 3, 4, 5, 6}));  // C order: row by row
}

TEST(Npy, RoundTripKeepsEveryBit) {
  const fs::path path = testing::scratch_dir("npy_roundtrip") / "sub" / "m.npy";
  Eigen::MatrixXf m(4, 7);
  for (int i = 0; i < m.size(); ++i) m.data()[i] = static_cast<float>(i * 0.37 - 3.1);
  m(0, 0) = -0.0f;
  m(1, 2) = std::numeric_limits<float>::denorm_min();
  m(3, 6) = std::numeric_limits<float>::infinity();
  write_npy(path, m);
  const Eigen::MatrixXf back = read_npy(path);
  ASSERT_EQ(back.rows(), 4);
  ASSERT_EQ(back.cols(), 7);
  EXPECT_EQ(std::memcmp(back.data(), m.data(), sizeof(float) * 28), 0);
  EXPECT_EQ(slurp(path).size(), 128u + 28 * 4);
}

TEST(Npy, EmptyMatrixRoundTrips) {
  const fs::path path = testing::scratch_dir("npy_empty") / "m.npy";
  write_npy(path, Eigen::MatrixXf(0, 5));
  const Eigen::MatrixXf back = read_npy(path);
  EXPECT_EQ(back.rows(), 0);
  EXPECT_EQ(back.cols(), 5);
}

TEST(Npy, ReadsFortranOrderAndOtherSpacing) {
  const fs::path path = testing::scratch_dir("npy_fortran") / "f.npy";
  write_file_atomically(
      path, npy_file("{\"shape\":(2,3,),\"fortran_order\":True,\"descr\":\"<f4\"}", float_bytes({1, 2, 3, 4, 5, 6})));
  const Eigen::MatrixXf m = read_npy(path);
  ASSERT_EQ(m.rows(), 2);
  ASSERT_EQ(m.cols(), 3);
  EXPECT_EQ(m(0, 0), 1);
  EXPECT_EQ(m(1, 0), 2);  // Fortran order: column by column
  EXPECT_EQ(m(0, 1), 3);
  EXPECT_EQ(m(1, 2), 6);
}

void expect_rejected(const std::string& name, const std::string& bytes, const std::string& says) {
  const fs::path path = testing::scratch_dir("npy_bad_" + name) / (name + ".npy");
  write_file_atomically(path, bytes);
  try {
    read_npy(path);
    ADD_FAILURE() << name << ": expected InputError";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path.string()), std::string::npos) << what;
    EXPECT_NE(what.find(says), std::string::npos) << name << ": " << what;
  }
}

TEST(Npy, MalformedFilesAreInputErrors) {
  const std::string good = "{'descr': '<f4', 'fortran_order': False, 'shape': (1, 2), }";
  const std::string data = float_bytes({1, 2});
  expect_rejected("magic", "PK\x03\x04 not numpy at all", "magic");
  expect_rejected("truncated_header", std::string("\x93NUMPY\x01\x00\xff\x00{'descr'", 17), "truncated header");
  expect_rejected("dtype", npy_file("{'descr': '<f8', 'fortran_order': False, 'shape': (1, 1), }", data), "'<f8'");
  expect_rejected("rank", npy_file("{'descr': '<f4', 'fortran_order': False, 'shape': (2,), }", data), "2-D");
  expect_rejected("short_data", npy_file(good, float_bytes({1})), "expected 8 bytes");
  expect_rejected("long_data", npy_file(good, float_bytes({1, 2, 3})), "expected 8 bytes");
  expect_rejected("garbage", npy_file("{'descr': '<f4', 'fortran_order': Maybe, 'shape': (1, 2), }", data),
                  "True or False");
  expect_rejected("missing_key", npy_file("{'descr': '<f4', 'shape': (1, 2), }", data), "lacks");
  expect_rejected("version", std::string("\x93NUMPY\x07\x00\x00\x00", 10), "version 7.0");
  EXPECT_THROW(read_npy(testing::scratch_dir("npy_missing") / "none.npy"), InputError);
}

}  // namespace
}  // namespace synopsis
