// classical_mds.h — classical (Torgerson) MDS: the start of SMACOF, and an embedding of its own.
//
// B = -1/2 J Delta^2 J (Delta^2 squared entry by entry, J = I - 11'/N centres rows and columns);
// the points are the top-d eigenvectors of B scaled by the square roots of their eigenvalues. A
// negative eigenvalue clamps to 0, which leaves that coordinate 0. When Delta holds the distances
// of points in d or fewer dimensions this returns those points up to a rigid motion, with the
// distances exact.
//
// Eigenvectors by subspace iteration: b = min(N, 2d + 8) vectors from a fixed pseudo-random start,
// multiplied by B and re-orthonormalised, with a Rayleigh-Ritz step each round, until every one
// of the top d Ritz pairs has |B v - theta v| <= 1e-7 theta_1 (or 200 rounds). A round costs
// O(N^2 b), against O(N^3) for a full eigendecomposition: at N = 2000 that is tens of
// milliseconds instead of seconds. Subspace iteration finds the eigenvalues of largest magnitude;
// B of a dissimilarity that is nearly Euclidean (as pose distances are) has only small negative
// ones, and b leaves room for d + 8 of those.
//
// Signs: each eigenvector is flipped so that its component of largest magnitude (the first, on a
// tie) is positive. Products run over fixed row tiles, so 1 thread or many give the same bytes.
//
// Errors: dims < 1 or dims >= N, or a matrix that is not a dissimilarity (a value not finite or
// negative, not symmetric, a non-zero diagonal) throw InputError; a matrix that is not square
// fails SYNOPSIS_CHECK.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <span>
#include <string>
#include <utility>

namespace synopsis {

// N x dims.
Eigen::MatrixXd classical_mds(const Eigen::MatrixXf& dissimilarity, int dims);

// Shared with smacof.cpp (they would sit in util/ if more stages needed them).
namespace detail {

// The checks above; `name` says which matrix in the message.
void check_dissimilarity(const Eigen::MatrixXf& dissimilarity, const std::string& name);
void check_dims(int dims, int points);

// An uninitialised array for millions of elements, 2 MiB aligned and advised into transparent
// huge pages: on the development VM the first touch of each 4 KiB page costs about 18 us, so a
// 16 MB array would spend 70 ms in page faults before any work.
void* allocate_huge_pages(std::size_t bytes);
void release_huge_pages(void* p);

template <class T>
class HugeArray {
 public:
  HugeArray() = default;
  explicit HugeArray(std::size_t n) : data_(static_cast<T*>(allocate_huge_pages(n * sizeof(T)))), size_(n) {}
  HugeArray(HugeArray&& o) noexcept : data_(o.data_), size_(o.size_) { o.data_ = nullptr, o.size_ = 0; }
  HugeArray& operator=(HugeArray&& o) noexcept {
    std::swap(data_, o.data_);
    std::swap(size_, o.size_);
    return *this;
  }
  ~HugeArray() { release_huge_pages(data_); }

  T* data() { return data_; }
  const T* data() const { return data_; }
  std::size_t size() const { return size_; }
  T& operator[](std::size_t i) { return data_[i]; }
  const T& operator[](std::size_t i) const { return data_[i]; }
  std::span<T> span() { return {data_, size_}; }
  std::span<const T> span() const { return {data_, size_}; }

 private:
  T* data_ = nullptr;
  std::size_t size_ = 0;
};

}  // namespace detail

}  // namespace synopsis
