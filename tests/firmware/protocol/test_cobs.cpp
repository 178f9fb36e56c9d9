#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "firmware/protocol/cobs.hpp"

namespace wimu::fw::protocol {
namespace {

std::vector<std::uint8_t> encode(const std::vector<std::uint8_t>& in) {
  std::vector<std::uint8_t> out(cobs_max_encoded_size(in.size()));
  const std::size_t n = cobs_encode(in.data(), in.size(), out.data(), out.size());
  out.resize(n);
  return out;
}

using Bytes = std::vector<std::uint8_t>;

// The encoding examples listed on Wikipedia's COBS page.
TEST(Cobs, PublishedExamples) {
  EXPECT_EQ(encode({0x00}), (Bytes{0x01, 0x01}));
  EXPECT_EQ(encode({0x00, 0x00}), (Bytes{0x01, 0x01, 0x01}));
  EXPECT_EQ(encode({0x00, 0x11, 0x00}), (Bytes{0x01, 0x02, 0x11, 0x01}));
  EXPECT_EQ(encode({0x11, 0x22, 0x00, 0x33}), (Bytes{0x03, 0x11, 0x22, 0x02, 0x33}));
  EXPECT_EQ(encode({0x11, 0x22, 0x33, 0x44}), (Bytes{0x05, 0x11, 0x22, 0x33, 0x44}));
  EXPECT_EQ(encode({0x11, 0x00, 0x00, 0x00}), (Bytes{0x02, 0x11, 0x01, 0x01, 0x01}));
  EXPECT_EQ(encode({}), (Bytes{0x01}));
}

TEST(Cobs, FullBlocks) {
  Bytes in254;
  for (unsigned i = 1; i <= 254; ++i) in254.push_back(static_cast<std::uint8_t>(i));
  Bytes expected254{0xFF};
  expected254.insert(expected254.end(), in254.begin(), in254.end());
  EXPECT_EQ(encode(in254), expected254);

  // A leading zero, then a full block.
  Bytes in255z{0x00};
  in255z.insert(in255z.end(), in254.begin(), in254.end());
  Bytes expected255z{0x01, 0xFF};
  expected255z.insert(expected255z.end(), in254.begin(), in254.end());
  EXPECT_EQ(encode(in255z), expected255z);

  Bytes in255 = in254;
  in255.push_back(0xFF);
  Bytes expected255{0xFF};
  expected255.insert(expected255.end(), in254.begin(), in254.end());
  expected255.push_back(0x02);
  expected255.push_back(0xFF);
  EXPECT_EQ(encode(in255), expected255);
}

TEST(Cobs, NeverEmitsZeroAndRefusesSmallBuffer) {
  Bytes in(100, 0x00);
  const Bytes out = encode(in);
  for (const std::uint8_t b : out) EXPECT_NE(b, 0);
  std::uint8_t small[10];
  EXPECT_EQ(cobs_encode(in.data(), in.size(), small, sizeof small), 0u);
}

}  // namespace
}  // namespace wimu::fw::protocol
