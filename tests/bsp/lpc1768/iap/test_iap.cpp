// The IAP settings store against a simulated LPC17xx flash behind the ROM's calling
// convention: sectors 14 and 15, erase sets 0xFF, copy RAM to flash only in 256/512/1024/4096
// byte units to 256-aligned addresses from word-aligned RAM, a sector must be prepared before
// each operation, programmed bits only go 1 -> 0 (a second program of a 16-byte line is an
// ECC violation), and power can be cut after any byte. The simulation also checks that every
// IAP call happens with interrupts masked.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <cstring>
#include <vector>

#include "bsp/lpc1768/drivers/iap_flash_store.hpp"
#include "bsp/lpc1768/drivers/interrupt_lock.hpp"

namespace lpc = wimu::bsp::lpc1768;
namespace iap = wimu::bsp::lpc1768::iap;

namespace {

class SimFlash {
 public:
  static constexpr std::uint32_t kBase = 0xE000;
  static constexpr std::uint32_t kSize = 8192;

  SimFlash() {
    for (std::uint32_t i = 0; i < kSize; ++i) memory[i] = static_cast<std::uint8_t>(i * 13u);
    current = this;
  }
  ~SimFlash() { current = nullptr; }

  void map_ram(const std::uint8_t* p, std::uint32_t size) {
    ram = p;
    ram_size = size;
  }
  void reboot() {
    powered = true;
    cut_after = -1;
    prepared_first = prepared_last = 0xFFFFFFFFu;
  }

  static void entry(std::uint32_t* command, std::uint32_t* result) { current->call(command, result); }

  std::array<std::uint8_t, kSize> memory{};
  std::array<bool, kSize / 16> line_programmed{};
  const std::uint8_t* ram = nullptr;
  std::uint32_t ram_size = 0;
  bool powered = true;
  long cut_after = -1;  // bytes the next operations may still change before the power dies
  std::uint32_t forced_status = 0;
  int calls = 0;
  int unmasked_calls = 0;
  int ecc_violations = 0;
  std::uint32_t last_cclk_khz = 0;
  std::uint32_t prepared_first = 0xFFFFFFFFu;
  std::uint32_t prepared_last = 0xFFFFFFFFu;

 private:
  static inline SimFlash* current = nullptr;

  static bool sector_ok(std::uint32_t s) { return s == 14 || s == 15; }
  bool consume_byte() {
    if (cut_after == 0) {
      powered = false;
      return false;
    }
    if (cut_after > 0) --cut_after;
    return true;
  }

  void call(std::uint32_t* c, std::uint32_t* r) {
    ++calls;
    if (lpc::InterruptLock::depth() == 0) ++unmasked_calls;
    if (!powered) {
      r[0] = iap::kBusy;  // never returns on a dead chip; the store must not trust anything
      return;
    }
    if (forced_status != 0) {
      r[0] = forced_status;
      return;
    }
    switch (c[0]) {
      case iap::kPrepareSectors:
        if (!sector_ok(c[1]) || !sector_ok(c[2]) || c[2] < c[1]) {
          r[0] = iap::kInvalidSector;
          return;
        }
        prepared_first = c[1];
        prepared_last = c[2];
        r[0] = iap::kSuccess;
        return;
      case iap::kEraseSectors: {
        if (!sector_ok(c[1]) || !sector_ok(c[2]) || c[2] < c[1]) {
          r[0] = iap::kInvalidSector;
          return;
        }
        if (c[1] < prepared_first || c[2] > prepared_last) {
          r[0] = iap::kSectorNotPrepared;
          return;
        }
        last_cclk_khz = c[3];
        prepared_first = prepared_last = 0xFFFFFFFFu;  // re-protected after each operation
        for (std::uint32_t s = c[1]; s <= c[2]; ++s) {
          const std::uint32_t off = (s - 14) * 4096;
          for (std::uint32_t i = 0; i < 4096; ++i) {
            if (!consume_byte()) return;
            memory[off + i] = 0xFF;
          }
          for (std::uint32_t l = 0; l < 4096 / 16; ++l) line_programmed[off / 16 + l] = false;
        }
        r[0] = iap::kSuccess;
        return;
      }
      case iap::kCopyRamToFlash: {
        const std::uint32_t dst = c[1], src = c[2], n = c[3];
        if (dst % 256 != 0) { r[0] = iap::kDstAddrError; return; }
        if (src % 4 != 0) { r[0] = iap::kSrcAddrError; return; }
        if (n != 256 && n != 512 && n != 1024 && n != 4096) { r[0] = iap::kCountError; return; }
        if (dst < kBase || dst + n > kBase + kSize) { r[0] = iap::kDstAddrNotMapped; return; }
        const auto ram_low = static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(ram));
        if (ram == nullptr || src != ram_low || n > ram_size) {
          r[0] = iap::kSrcAddrNotMapped;
          return;
        }
        const std::uint32_t first = (dst - kBase) / 4096 + 14, last = (dst - kBase + n - 1) / 4096 + 14;
        if (first < prepared_first || last > prepared_last) {
          r[0] = iap::kSectorNotPrepared;
          return;
        }
        last_cclk_khz = c[4];
        prepared_first = prepared_last = 0xFFFFFFFFu;
        const std::uint32_t off = dst - kBase;
        for (std::uint32_t l = 0; l < n / 16; ++l) {
          if (line_programmed[off / 16 + l]) ++ecc_violations;
          line_programmed[off / 16 + l] = true;
        }
        for (std::uint32_t i = 0; i < n; ++i) {
          if (!consume_byte()) return;
          memory[off + i] &= ram[i];  // bits only go from 1 to 0
        }
        r[0] = iap::kSuccess;
        return;
      }
      default:
        r[0] = iap::kInvalidCommand;
        return;
    }
  }
};

class IapStoreTest : public ::testing::Test {
 protected:
  lpc::IapStoreConfig config() const {
    return lpc::IapStoreConfig{&SimFlash::entry, flash.memory.data(), 0xE000, 14, 2, 100'000};
  }
  std::vector<std::uint8_t> pattern(std::size_t n, std::uint8_t seed) {
    std::vector<std::uint8_t> v(n);
    for (std::size_t i = 0; i < n; ++i) v[i] = static_cast<std::uint8_t>(seed + i * 3u);
    return v;
  }
  std::vector<std::uint8_t> read_back(lpc::IapFlashStore& s, std::uint32_t off, std::size_t n) {
    std::vector<std::uint8_t> v(n);
    EXPECT_TRUE(s.read(off, v.data(), n));
    return v;
  }

  SimFlash flash;
  lpc::IapFlashStore store{config()};
  void SetUp() override { flash.map_ram(store.staging_buffer(), 256); }
};

}  // namespace

TEST_F(IapStoreTest, Geometry) {
  EXPECT_EQ(store.size_bytes(), 8192u);
  EXPECT_EQ(store.sector_size_bytes(), 4096u);
  EXPECT_EQ(store.program_unit_bytes(), 256u);
}

TEST_F(IapStoreTest, EraseSetsOneSectorToFFWithInterruptsMasked) {
  const auto before_second = read_back(store, 4096, 4096);
  ASSERT_TRUE(store.erase_sector(0));
  EXPECT_EQ(read_back(store, 0, 4096), std::vector<std::uint8_t>(4096, 0xFF));
  EXPECT_EQ(read_back(store, 4096, 4096), before_second);
  EXPECT_EQ(flash.last_cclk_khz, 100'000u);
  EXPECT_EQ(flash.calls, 2);  // prepare + erase
  EXPECT_EQ(flash.unmasked_calls, 0);
  EXPECT_EQ(lpc::InterruptLock::depth(), 0);  // restored afterwards
}

TEST_F(IapStoreTest, ProgramUnitsAndReadBack) {
  ASSERT_TRUE(store.erase_sector(4096));
  const auto data = pattern(512, 7);
  ASSERT_TRUE(store.program(4096 + 512, data.data(), data.size()));
  EXPECT_EQ(read_back(store, 4096 + 512, 512), data);
  EXPECT_EQ(read_back(store, 4096, 512), std::vector<std::uint8_t>(512, 0xFF));
  EXPECT_EQ(flash.unmasked_calls, 0);
  EXPECT_EQ(flash.ecc_violations, 0);
}

TEST_F(IapStoreTest, GranularityAndBoundsAreEnforced) {
  ASSERT_TRUE(store.erase_sector(0));
  const auto data = pattern(512, 1);
  EXPECT_FALSE(store.program(10, data.data(), 256));
  EXPECT_EQ(store.last_error(), lpc::kStoreErrorBounds);
  EXPECT_FALSE(store.program(0, data.data(), 100));
  EXPECT_FALSE(store.program(8192 - 256, data.data(), 512));
  EXPECT_FALSE(store.program(0, nullptr, 256));
  EXPECT_FALSE(store.erase_sector(100));
  EXPECT_FALSE(store.erase_sector(8192));
  std::uint8_t out[4];
  EXPECT_FALSE(store.read(8190, out, 4));
  EXPECT_TRUE(store.read(8188, out, 4));
  EXPECT_EQ(flash.calls, 2);  // only the erase reached the ROM
}

TEST_F(IapStoreTest, ProgrammingOverProgrammedBytesIsRefused) {
  ASSERT_TRUE(store.erase_sector(0));
  const auto a = pattern(256, 1), b = pattern(256, 99);
  ASSERT_TRUE(store.program(0, a.data(), 256));
  EXPECT_FALSE(store.program(0, b.data(), 256));
  EXPECT_EQ(store.last_error(), lpc::kStoreErrorNotErased);
  EXPECT_EQ(read_back(store, 0, 256), a);
  EXPECT_EQ(flash.ecc_violations, 0);
  // The sector after an erase that was never done is not blank either (old content).
  EXPECT_FALSE(store.program(4096, a.data(), 256));
}

TEST_F(IapStoreTest, PowerCutDuringProgramLeavesAPartialUnitThatMustBeErased) {
  ASSERT_TRUE(store.erase_sector(0));
  const auto data = pattern(256, 5);
  flash.cut_after = 100;
  EXPECT_FALSE(store.program(0, data.data(), 256));
  // Reboot: a new store over the same flash.
  flash.reboot();
  lpc::IapFlashStore after{config()};
  flash.map_ram(after.staging_buffer(), 256);
  const auto seen = read_back(after, 0, 256);
  EXPECT_TRUE(std::equal(seen.begin(), seen.begin() + 100, data.begin()));
  EXPECT_EQ(std::vector<std::uint8_t>(seen.begin() + 100, seen.end()),
            std::vector<std::uint8_t>(156, 0xFF));
  EXPECT_FALSE(after.program(0, data.data(), 256));  // not erased any more
  ASSERT_TRUE(after.erase_sector(0));
  ASSERT_TRUE(after.program(0, data.data(), 256));
  EXPECT_EQ(read_back(after, 0, 256), data);
}

TEST_F(IapStoreTest, PowerCutDuringEraseIsDetectedAndRepairedByErasingAgain) {
  ASSERT_TRUE(store.erase_sector(0));
  const auto data = pattern(4096, 3);
  for (std::uint32_t off = 0; off < 4096; off += 256) {
    ASSERT_TRUE(store.program(off, data.data() + off, 256));
  }
  flash.cut_after = 1000;
  EXPECT_FALSE(store.erase_sector(0));
  flash.reboot();
  lpc::IapFlashStore after{config()};
  flash.map_ram(after.staging_buffer(), 256);
  const auto seen = read_back(after, 0, 4096);
  EXPECT_EQ(std::vector<std::uint8_t>(seen.begin(), seen.begin() + 1000),
            std::vector<std::uint8_t>(1000, 0xFF));
  EXPECT_TRUE(std::equal(seen.begin() + 1000, seen.end(), data.begin() + 1000));
  EXPECT_FALSE(after.program(1024, data.data(), 256));
  ASSERT_TRUE(after.erase_sector(0));
  EXPECT_EQ(read_back(after, 0, 4096), std::vector<std::uint8_t>(4096, 0xFF));
}

TEST_F(IapStoreTest, RomErrorsAreReported) {
  ASSERT_TRUE(store.erase_sector(0));
  flash.forced_status = iap::kBusy;
  const auto data = pattern(256, 1);
  EXPECT_FALSE(store.program(0, data.data(), 256));
  EXPECT_EQ(store.last_error(), iap::kBusy);
  EXPECT_FALSE(store.erase_sector(0));
  flash.forced_status = 0;
  // A staging buffer the ROM cannot see (wrong RAM address) is the ROM's SRC error.
  flash.map_ram(nullptr, 0);
  EXPECT_FALSE(store.program(0, data.data(), 256));
  EXPECT_EQ(store.last_error(), iap::kSrcAddrNotMapped);
}

TEST_F(IapStoreTest, InvalidConfigurationIsRefused) {
  auto c = config();
  c.first_sector = 15;  // 15 + 2 > 16: sector 16 is a 32 KiB one
  c.base_address = 15 * 4096;
  lpc::IapFlashStore bad{c};
  EXPECT_EQ(bad.size_bytes(), 0u);
  std::uint8_t out[4];
  EXPECT_FALSE(bad.read(0, out, 4));
  EXPECT_EQ(bad.last_error(), lpc::kStoreErrorConfig);
  auto c2 = config();
  c2.base_address = 0xE100;  // does not match sector 14
  lpc::IapFlashStore bad2{c2};
  EXPECT_FALSE(bad2.erase_sector(0));
}
