// A growable character buffer with fast number formatting (shortest round-trip doubles via
// std::to_chars), flushed to a stream in large chunks. Private to the io module.
#pragma once

#include <charconv>
#include <cstdint>
#include <cstring>
#include <ostream>
#include <string_view>
#include <vector>

namespace frontmesh::io_detail {

class TextBuffer {
 public:
  explicit TextBuffer(std::ostream& out) : out_(out) { data_.reserve(kChunk + 256); }
  ~TextBuffer() { flush(); }
  TextBuffer(const TextBuffer&) = delete;
  TextBuffer& operator=(const TextBuffer&) = delete;

  TextBuffer& operator<<(std::string_view s) {
    data_.insert(data_.end(), s.begin(), s.end());
    maybe_flush();
    return *this;
  }
  TextBuffer& operator<<(char c) {
    data_.push_back(c);
    return *this;
  }
  TextBuffer& operator<<(double v) { return number(v); }
  TextBuffer& operator<<(int v) { return number(v); }
  TextBuffer& operator<<(long v) { return number(v); }
  TextBuffer& operator<<(long long v) { return number(v); }
  TextBuffer& operator<<(unsigned v) { return number(v); }
  TextBuffer& operator<<(unsigned long v) { return number(v); }
  TextBuffer& operator<<(unsigned long long v) { return number(v); }

  // Raw bytes (binary formats).
  template <class T>
  TextBuffer& raw(const T& value) {
    const char* p = reinterpret_cast<const char*>(&value);
    data_.insert(data_.end(), p, p + sizeof(T));
    maybe_flush();
    return *this;
  }

  void flush() {
    if (!data_.empty()) {
      out_.write(data_.data(), static_cast<std::streamsize>(data_.size()));
      data_.clear();
    }
  }

 private:
  static constexpr std::size_t kChunk = 1 << 20;

  template <class T>
  TextBuffer& number(T v) {
    // Formatted in place (32 characters hold any of these numbers). A copy from a local array
    // made g++ 12's link-time optimizer warn about a bound it could not see (-Warray-bounds).
    const std::size_t at = data_.size();
    data_.resize(at + 32);
    auto result = std::to_chars(data_.data() + at, data_.data() + at + 32, v);
    data_.resize(static_cast<std::size_t>(result.ptr - data_.data()));
    maybe_flush();
    return *this;
  }
  void maybe_flush() {
    if (data_.size() >= kChunk) flush();
  }

  std::ostream& out_;
  std::vector<char> data_;
};

}  // namespace frontmesh::io_detail
