// Minimal binary serialisation for checkpoints: values and vectors of trivially copyable
// types in native byte order (the engine's checkpoint header checks the format and dimension).
#pragma once

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace freecool::particles {

class BinaryWriter {
 public:
  template <class T>
  void put(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes_.append(reinterpret_cast<const char*>(&value), sizeof(T));
  }
  template <class T>
  void put_vector(const std::vector<T>& values) {
    static_assert(std::is_trivially_copyable_v<T>);
    put(std::uint64_t(values.size()));
    bytes_.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
  }
  void put_string(const std::string& text) {
    put(std::uint64_t(text.size()));
    bytes_.append(text);
  }
  const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

class BinaryReader {
 public:
  explicit BinaryReader(std::string bytes) : bytes_(std::move(bytes)) {}
  template <class T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    T value;
    take(&value, sizeof(T));
    return value;
  }
  template <class T>
  std::vector<T> get_vector() {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto size = get<std::uint64_t>();
    if (size > (bytes_.size() - offset_) / (sizeof(T) > 0 ? sizeof(T) : 1)) truncated();
    std::vector<T> values(size);
    take(values.data(), size * sizeof(T));
    return values;
  }
  std::string get_string() {
    const auto size = get<std::uint64_t>();
    if (size > bytes_.size() - offset_) truncated();
    std::string text = bytes_.substr(offset_, size);
    offset_ += size;
    return text;
  }

 private:
  [[noreturn]] static void truncated() {
    throw std::runtime_error("checkpoint: truncated or corrupt");
  }
  void take(void* out, std::size_t size) {
    if (size > bytes_.size() - offset_) truncated();
    if (size == 0) return;  // an empty vector may have no storage at all
    std::memcpy(out, bytes_.data() + offset_, size);
    offset_ += size;
  }
  std::string bytes_;
  std::size_t offset_ = 0;
};

}  // namespace freecool::particles
