// drivers/dds/cdr_reader.h — bounds-checked reading of one serialized sample.
//
// Owns the rules of the two encodings a final IDL struct of primitives,
// arrays and bounded sequences can arrive in: XCDR1 (PLAIN_CDR, 8-byte
// values aligned to 8) and XCDR2 (PLAIN_CDR2, aligned to at most 4), either
// byte order, after the 4-byte encapsulation header; alignment is relative to
// the end of that header. Every read checks the remaining length; the first
// failure sticks (ok() turns false) and later reads return zeros, so a codec
// can read a whole message and check once. Never allocates.
#pragma once

#include <cstddef>
#include <cstdint>

namespace hrp2::dds {

class CdrReader {
 public:
  CdrReader(const unsigned char* data, std::size_t size) noexcept;

  bool ok() const noexcept { return ok_; }
  bool headerOk() const noexcept { return header_ok_; }
  bool xcdr2() const noexcept { return xcdr2_; }
  std::size_t remaining() const noexcept { return ok_ ? size_ - pos_ : 0; }

  std::uint8_t u8() noexcept;
  bool boolean() noexcept;  // 0 or 1; anything else fails the reader
  std::uint32_t u32() noexcept;
  std::int32_t i32() noexcept { return static_cast<std::int32_t>(u32()); }
  std::uint64_t u64() noexcept;
  std::int64_t i64() noexcept { return static_cast<std::int64_t>(u64()); }
  double f64() noexcept;

  // Fixed arrays (and sequence bodies): n elements into dst.
  void f64s(double* dst, std::size_t n) noexcept;
  void i32s(std::int32_t* dst, std::size_t n) noexcept;
  void i64s(std::int64_t* dst, std::size_t n) noexcept;
  void chars(char* dst, std::size_t n) noexcept;
  // Skips n elements of the given size (for a first, checking pass).
  void skip(std::size_t n, std::size_t elem_size) noexcept;

  // A sequence length; the caller checks it against its bound before
  // reading or skipping the body (an empty body has no alignment).
  std::uint32_t seqLength() noexcept { return u32(); }

  void fail() noexcept { ok_ = false; }

 private:
  bool take(std::size_t n, std::size_t align) noexcept;  // aligns, checks, advances
  void copySwapped(void* dst, std::size_t n, std::size_t elem_size) noexcept;

  const unsigned char* body_ = nullptr;  // after the header
  std::size_t size_ = 0;                 // of body_
  std::size_t pos_ = 0;
  std::size_t at_ = 0;                   // start of the last take()
  bool ok_ = false;
  bool header_ok_ = false;
  bool swap_ = false;
  bool xcdr2_ = false;
};

}  // namespace hrp2::dds
