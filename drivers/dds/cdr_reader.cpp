// drivers/dds/cdr_reader.cpp — XCDR1/XCDR2 primitive reads with bounds checks.
#include "drivers/dds/cdr_reader.h"

#include <bit>
#include <cstring>

namespace hrp2::dds {
namespace {
constexpr bool kHostLittle = std::endian::native == std::endian::little;

std::uint32_t bswap32(std::uint32_t x) { return __builtin_bswap32(x); }
std::uint64_t bswap64(std::uint64_t x) { return __builtin_bswap64(x); }
}  // namespace

CdrReader::CdrReader(const unsigned char* data, std::size_t size) noexcept {
  if (data == nullptr || size < 4) return;
  // Encapsulation identifier, big-endian on the wire (RTPS 10.5 / XTypes 7.6.3.1.2).
  const unsigned id = (static_cast<unsigned>(data[0]) << 8) | data[1];
  bool little = false;
  switch (id) {
    case 0x0000: little = false; xcdr2_ = false; break;  // CDR_BE
    case 0x0001: little = true; xcdr2_ = false; break;   // CDR_LE
    case 0x0006: little = false; xcdr2_ = true; break;   // CDR2_BE (plain)
    case 0x0007: little = true; xcdr2_ = true; break;    // CDR2_LE (plain)
    default: return;                                     // delimited/parameter lists: not a final type
  }
  swap_ = little != kHostLittle;
  body_ = data + 4;
  size_ = size - 4;
  ok_ = true;
  header_ok_ = true;
}

bool CdrReader::take(std::size_t n, std::size_t align) noexcept {
  if (!ok_) return false;
  if (xcdr2_ && align > 4) align = 4;
  std::size_t p = (pos_ + align - 1) & ~(align - 1);
  if (p > size_ || n > size_ - p) {
    ok_ = false;
    return false;
  }
  at_ = p;
  pos_ = p + n;
  return true;
}

std::uint8_t CdrReader::u8() noexcept { return take(1, 1) ? body_[at_] : 0; }

bool CdrReader::boolean() noexcept {
  const std::uint8_t b = u8();
  if (b > 1) ok_ = false;
  return b == 1;
}

std::uint32_t CdrReader::u32() noexcept {
  if (!take(4, 4)) return 0;
  std::uint32_t x;
  std::memcpy(&x, body_ + at_, 4);
  return swap_ ? bswap32(x) : x;
}

std::uint64_t CdrReader::u64() noexcept {
  if (!take(8, 8)) return 0;
  std::uint64_t x;
  std::memcpy(&x, body_ + at_, 8);
  return swap_ ? bswap64(x) : x;
}

double CdrReader::f64() noexcept {
  const std::uint64_t b = u64();
  double d;
  std::memcpy(&d, &b, 8);
  return d;
}

void CdrReader::copySwapped(void* dst, std::size_t n, std::size_t elem_size) noexcept {
  std::memcpy(dst, body_ + at_, n * elem_size);
  if (!swap_) return;
  auto* p = static_cast<unsigned char*>(dst);
  for (std::size_t i = 0; i < n; ++i, p += elem_size) {
    if (elem_size == 8) {
      std::uint64_t x;
      std::memcpy(&x, p, 8);
      x = bswap64(x);
      std::memcpy(p, &x, 8);
    } else {
      std::uint32_t x;
      std::memcpy(&x, p, 4);
      x = bswap32(x);
      std::memcpy(p, &x, 4);
    }
  }
}

void CdrReader::f64s(double* dst, std::size_t n) noexcept {
  if (n == 0) return;
  if (n > size_ / 8 || !take(n * 8, 8)) {
    ok_ = false;
    return;
  }
  copySwapped(dst, n, 8);
}

void CdrReader::i64s(std::int64_t* dst, std::size_t n) noexcept {
  if (n == 0) return;
  if (n > size_ / 8 || !take(n * 8, 8)) {
    ok_ = false;
    return;
  }
  copySwapped(dst, n, 8);
}

void CdrReader::i32s(std::int32_t* dst, std::size_t n) noexcept {
  if (n == 0) return;
  if (n > size_ / 4 || !take(n * 4, 4)) {
    ok_ = false;
    return;
  }
  copySwapped(dst, n, 4);
}

void CdrReader::chars(char* dst, std::size_t n) noexcept {
  if (n == 0) return;
  if (!take(n, 1)) return;
  std::memcpy(dst, body_ + at_, n);
}

void CdrReader::skip(std::size_t n, std::size_t elem_size) noexcept {
  if (n == 0) return;
  if (n > size_ / elem_size) {
    ok_ = false;
    return;
  }
  take(n * elem_size, elem_size);
}

}  // namespace hrp2::dds
