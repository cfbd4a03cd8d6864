// drivers/can/fixed_text.h — building a short message in a fixed buffer.
//
// Owns the one way the RT path composes fault details ("RARM_JOINT3 (can3
// node 4): EMCY 0x2310 current"): append text, decimal and hex into a char
// array on the stack, truncating at the end. No allocation, no locale, no
// printf: safe to call from the RT thread.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace hrp2::can {

template <std::size_t N>
class FixedText {
 public:
  FixedText() noexcept { buf_[0] = '\0'; }
  FixedText& operator<<(std::string_view s) noexcept {
    for (char c : s) put(c);
    return *this;
  }
  FixedText& operator<<(const char* s) noexcept { return *this << std::string_view(s != nullptr ? s : ""); }
  FixedText& operator<<(long long v) noexcept {
    if (v < 0) {
      put('-');
      return appendUnsigned(static_cast<unsigned long long>(-(v + 1)) + 1u);
    }
    return appendUnsigned(static_cast<unsigned long long>(v));
  }
  FixedText& operator<<(int v) noexcept { return *this << static_cast<long long>(v); }
  FixedText& operator<<(long v) noexcept { return *this << static_cast<long long>(v); }
  FixedText& operator<<(unsigned v) noexcept { return appendUnsigned(v); }
  FixedText& operator<<(unsigned long v) noexcept { return appendUnsigned(v); }
  FixedText& operator<<(unsigned long long v) noexcept { return appendUnsigned(v); }
  // "0x" and exactly `digits` hex digits.
  FixedText& hex(std::uint32_t v, int digits) noexcept {
    put('0');
    put('x');
    for (int i = digits - 1; i >= 0; --i) put("0123456789abcdef"[(v >> (4 * i)) & 0xF]);
    return *this;
  }
  const char* c_str() const noexcept { return buf_; }
  std::string_view view() const noexcept { return {buf_, len_}; }

 private:
  FixedText& appendUnsigned(unsigned long long v) noexcept {
    char tmp[24];
    int n = 0;
    do {
      tmp[n++] = static_cast<char>('0' + v % 10);
      v /= 10;
    } while (v != 0);
    while (n > 0) put(tmp[--n]);
    return *this;
  }
  void put(char c) noexcept {
    if (len_ + 1 < N) {
      buf_[len_++] = c;
      buf_[len_] = '\0';
    }
  }
  char buf_[N];
  std::size_t len_ = 0;
};

}  // namespace hrp2::can
