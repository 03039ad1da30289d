// pitch::learning: a fixed-size, 64-byte aligned, deep-copyable array used by the dense tables.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <new>
#include <type_traits>

namespace pitch::learning {

/// Alignment of every dense table's storage (one cache line).
inline constexpr std::size_t kTableAlignment = 64;

/// A heap array of trivially copyable T aligned to kTableAlignment; copies are deep.
template <class T>
class AlignedBuffer {
  static_assert(std::is_trivially_copyable_v<T>);

 public:
  /// An empty buffer.
  AlignedBuffer() = default;
  /// `n` elements, each set to `value`; throws std::bad_alloc when memory is short.
  explicit AlignedBuffer(std::size_t n, T value = T{}) : size_(n) {
    if (n == 0) return;
    data_ = static_cast<T*>(::operator new (n * sizeof(T), std::align_val_t{kTableAlignment}));
    std::fill_n(data_, n, value);
  }
  /// A deep copy.
  AlignedBuffer(const AlignedBuffer& other) : AlignedBuffer(other.size_) {
    std::copy_n(other.data_, size_, data_);
  }
  /// Takes the storage of `other`, leaving it empty.
  AlignedBuffer(AlignedBuffer&& other) noexcept : data_(other.data_), size_(other.size_) {
    other.data_ = nullptr;
    other.size_ = 0;
  }
  /// Deep-copy assignment.
  AlignedBuffer& operator=(const AlignedBuffer& other) {
    if (this != &other) *this = AlignedBuffer(other);
    return *this;
  }
  /// Move assignment.
  AlignedBuffer& operator=(AlignedBuffer&& other) noexcept {
    std::swap(data_, other.data_);
    std::swap(size_, other.size_);
    return *this;
  }
  ~AlignedBuffer() { release(); }

  /// Number of elements.
  std::size_t size() const { return size_; }
  /// Pointer to the first element (aligned to kTableAlignment).
  T* data() { return data_; }
  /// Pointer to the first element (aligned to kTableAlignment).
  const T* data() const { return data_; }
  /// Element `i` (unchecked).
  T& operator[](std::size_t i) { return data_[i]; }
  /// Element `i` (unchecked).
  const T& operator[](std::size_t i) const { return data_[i]; }

 private:
  void release() {
    if (data_) ::operator delete (data_, std::align_val_t{kTableAlignment});
    data_ = nullptr;
  }
  T* data_ = nullptr;
  std::size_t size_ = 0;
};

}  // namespace pitch::learning
