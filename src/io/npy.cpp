#include "io/npy.h"

#include <bit>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>

#include "io/atomic_file.h"
#include "util/error.h"

namespace synopsis {

// The data bytes are the in-memory floats, so the host must match the '<f4' the files declare.
static_assert(std::endian::native == std::endian::little, "npy.cpp assumes a little-endian host");

namespace {

constexpr char kMagic[] = "\x93NUMPY";
constexpr size_t kMagicSize = 6;
constexpr size_t kAlignment = 64;

// A reader for the header, a Python dict literal such as
// {'descr': '<f4', 'fortran_order': False, 'shape': (3, 2), }
class HeaderParser {
 public:
  HeaderParser(std::string_view text, const std::string& file) : text_(text), file_(file) {}

  struct Header {
    std::string descr;
    bool fortran_order = false;
    long long rows = -1, columns = -1;
  };

  Header parse() {
    Header h;
    bool has_descr = false, has_order = false, has_shape = false;
    expect('{');
    while (!accept('}')) {
      const std::string key = quoted();
      expect(':');
      if (key == "descr") {
        h.descr = quoted();
        has_descr = true;
      } else if (key == "fortran_order") {
        h.fortran_order = boolean();
        has_order = true;
      } else if (key == "shape") {
        shape(&h);
        has_shape = true;
      } else {
        fail("unexpected header key '" + key + "'");
      }
      if (!accept(',')) {
        expect('}');
        break;
      }
    }
    if (!has_descr || !has_order || !has_shape) fail("header lacks one of 'descr', 'fortran_order', 'shape'");
    return h;
  }

 private:
  [[noreturn]] void fail(const std::string& message) const { throw InputError(file_, 0, 0, message); }

  void skip_space() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
  }
  bool accept(char c) {
    skip_space();
    if (pos_ < text_.size() && text_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }
  void expect(char c) {
    if (!accept(c)) fail(std::string("malformed header: expected '") + c + "'");
  }
  std::string quoted() {
    skip_space();
    if (pos_ >= text_.size() || (text_[pos_] != '\'' && text_[pos_] != '"'))
      fail("malformed header: expected a quoted string");
    const char quote = text_[pos_++];
    const size_t end = text_.find(quote, pos_);
    if (end == std::string_view::npos) fail("malformed header: unterminated string");
    std::string s(text_.substr(pos_, end - pos_));
    pos_ = end + 1;
    return s;
  }
  bool boolean() {
    skip_space();
    for (const auto& [word, value] : {std::pair{"True", true}, std::pair{"False", false}}) {
      const size_t n = std::strlen(word);
      if (text_.substr(pos_, n) == word) {
        pos_ += n;
        return value;
      }
    }
    fail("malformed header: expected True or False");
  }
  long long integer() {
    skip_space();
    long long v = 0;
    const size_t start = pos_;
    while (pos_ < text_.size() && std::isdigit(static_cast<unsigned char>(text_[pos_]))) {
      if (v > std::numeric_limits<int>::max()) break;
      v = v * 10 + (text_[pos_++] - '0');
    }
    if (pos_ == start) fail("malformed header: expected a dimension");
    if (v > std::numeric_limits<int>::max()) fail("shape too large");
    return v;
  }
  void shape(Header* h) {
    expect('(');
    long long dims[3];
    int count = 0;
    while (!accept(')')) {
      const long long d = integer();
      if (count < 3) dims[count] = d;
      ++count;
      if (!accept(',')) {
        expect(')');
        break;
      }
    }
    if (count != 2) fail("expected a 2-D array, found " + std::to_string(count) + " dimensions");
    h->rows = dims[0];
    h->columns = dims[1];
  }

  std::string_view text_;
  std::string file_;
  size_t pos_ = 0;
};

std::string header_for(Eigen::Index rows, Eigen::Index columns) {
  std::string dict = "{'descr': '<f4', 'fortran_order': False, 'shape': (" + std::to_string(rows) + ", " +
                     std::to_string(columns) + "), }";
  const size_t unpadded = kMagicSize + 4 + dict.size() + 1;
  dict.append((kAlignment - unpadded % kAlignment) % kAlignment, ' ');
  dict += '\n';
  SYNOPSIS_CHECK(dict.size() <= std::numeric_limits<uint16_t>::max());
  std::string header(kMagic, kMagicSize);
  header += '\x01';
  header += '\x00';
  header += static_cast<char>(dict.size() & 0xff);
  header += static_cast<char>(dict.size() >> 8);
  return header + dict;
}

}  // namespace

void write_npy(const std::filesystem::path& path, const Eigen::Ref<const Eigen::MatrixXf>& matrix) {
  const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> c_order = matrix;
  const std::string header = header_for(matrix.rows(), matrix.cols());
  write_file_atomically(path, [&](std::ostream& out) {
    out.write(header.data(), static_cast<std::streamsize>(header.size()));
    out.write(reinterpret_cast<const char*>(c_order.data()),
              static_cast<std::streamsize>(c_order.size() * sizeof(float)));
  });
}

Eigen::MatrixXf read_npy(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(file, 0, 0, "cannot open");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError(file, 0, 0, "read failed");

  if (bytes.size() < kMagicSize + 4 || bytes.compare(0, kMagicSize, kMagic, kMagicSize) != 0)
    throw InputError(file, 0, 0, "not a .npy file (no \\x93NUMPY magic)");
  const auto byte = [&](size_t i) { return static_cast<size_t>(static_cast<unsigned char>(bytes[i])); };
  const int major = static_cast<int>(byte(6));
  size_t header_size = 0, data_start = 0;
  if (major == 1) {
    header_size = byte(8) | byte(9) << 8;
    data_start = 10 + header_size;
  } else if (major == 2 || major == 3) {
    if (bytes.size() < 12) throw InputError(file, 0, 0, "truncated header");
    header_size = byte(8) | byte(9) << 8 | byte(10) << 16 | byte(11) << 24;
    data_start = 12 + header_size;
  } else {
    throw InputError(file, 0, 0,
                     std::string("unsupported .npy version ")
                         .append(std::to_string(major))
                         .append(1, '.')
                         .append(std::to_string(byte(7))));
  }
  if (data_start > bytes.size()) throw InputError(file, 0, 0, "truncated header");

  const auto header = HeaderParser(std::string_view(bytes).substr(data_start - header_size, header_size), file).parse();
  if (header.descr != "<f4")
    throw InputError(file, 0, 0, "expected dtype '<f4' (float32), found '" + header.descr + "'");
  const size_t expected = static_cast<size_t>(header.rows) * static_cast<size_t>(header.columns) * sizeof(float);
  if (bytes.size() - data_start != expected)
    throw InputError(file, 0, 0,
                     "expected " + std::to_string(expected) + " bytes of data for shape (" +
                         std::to_string(header.rows) + ", " + std::to_string(header.columns) + "), found " +
                         std::to_string(bytes.size() - data_start));

  const Eigen::Index rows = header.rows, columns = header.columns;
  if (header.fortran_order) {
    Eigen::MatrixXf m(rows, columns);
    if (expected > 0) std::memcpy(m.data(), bytes.data() + data_start, expected);
    return m;
  }
  Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> m(rows, columns);
  if (expected > 0) std::memcpy(m.data(), bytes.data() + data_start, expected);
  return m;
}

}  // namespace synopsis
