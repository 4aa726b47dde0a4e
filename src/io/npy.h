// npy.h — float matrices as NumPy .npy files, for inspection from other tools.
//
// Format written: .npy version 1.0, dtype '<f4' (little-endian float32), C (row-major) order,
// 2-D shape (rows, columns). The header is padded with spaces to end on a multiple of 64 bytes, so
// the data is aligned for memory mapping. `numpy.load(path)` returns the matrix as is.
//
// Format read: what write_npy writes, plus Fortran order and header versions 2.0 and 3.0 (what
// numpy.save may write for the same data). Anything else — another dtype, a shape that is not
// 2-D, a truncated or oversized file — throws InputError naming the file and what was expected.
//
// Output goes through write_file_atomically.
#pragma once

#include <Eigen/Core>
#include <filesystem>

namespace synopsis {

void write_npy(const std::filesystem::path& path, const Eigen::Ref<const Eigen::MatrixXf>& matrix);

Eigen::MatrixXf read_npy(const std::filesystem::path& path);

}  // namespace synopsis
