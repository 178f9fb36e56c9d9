#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>

#include "firmware/protocol/crc16.hpp"

namespace wimu::fw::protocol {
namespace {

// Bit-by-bit reference straight from the definition (poly 0x1021, MSB first, init 0xFFFF),
// independent of the nibble table under test.
std::uint16_t reference_crc(const std::uint8_t* data, std::size_t length) {
  std::uint16_t crc = 0xFFFF;
  for (std::size_t i = 0; i < length; ++i) {
    for (int bit = 7; bit >= 0; --bit) {
      const bool in = ((data[i] >> bit) & 1u) != 0;
      const bool top = (crc & 0x8000u) != 0;
      crc = static_cast<std::uint16_t>(crc << 1);
      if (in != top) crc = static_cast<std::uint16_t>(crc ^ 0x1021u);
    }
  }
  return crc;
}

TEST(Crc16, CatalogueCheckValue) {
  // The CRC catalogue's check value for CRC-16/CCITT-FALSE (a.k.a. CRC-16/IBM-3740).
  const char* text = "123456789";
  EXPECT_EQ(crc16_ccitt_false(reinterpret_cast<const std::uint8_t*>(text), std::strlen(text)),
            0x29B1);
}

TEST(Crc16, EmptyIsInitialValue) { EXPECT_EQ(crc16_ccitt_false(nullptr, 0), 0xFFFF); }

TEST(Crc16, MatchesBitwiseDefinitionOnEveryByteAndPairs) {
  for (unsigned a = 0; a < 256; ++a) {
    for (unsigned b = 0; b < 256; b += 7) {
      const std::uint8_t data[2] = {static_cast<std::uint8_t>(a), static_cast<std::uint8_t>(b)};
      ASSERT_EQ(crc16_ccitt_false(data, 2), reference_crc(data, 2)) << a << " " << b;
    }
  }
}

TEST(Crc16, UpdateIsIncremental) {
  const std::uint8_t data[] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  const std::uint16_t whole = crc16_ccitt_false(data, sizeof data);
  const std::uint16_t first = crc16_ccitt_false(data, 4);
  EXPECT_EQ(crc16_ccitt_false_update(first, data + 4, sizeof data - 4), whole);
}

}  // namespace
}  // namespace wimu::fw::protocol
