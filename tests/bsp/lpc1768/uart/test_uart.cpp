// The UART driver against a simulated UART: THR feeds a 16-byte transmit FIFO that the test
// "sends" on demand, RBR pops a receive FIFO whose bytes can carry line errors, IIR reports
// the pending interrupt like the hardware. Divisors are checked against the baud formula of
// UM10360 14.4.12, evaluated here in double precision.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include "bsp/lpc1768/drivers/uart.hpp"

namespace lpc = wimu::bsp::lpc1768;
namespace uart = wimu::bsp::lpc1768::uart;

namespace {

struct RxByte {
  std::uint8_t value;
  std::uint32_t errors;  // LSR bits PE/FE/BI for this byte
};

struct FakeUart;

// Offset 0: RBR on read, THR or DLL (DLAB) on write.
struct DataPort {
  FakeUart* uart;
  DataPort& operator=(std::uint32_t v);
  operator std::uint32_t() const;  // NOLINT: behaves like the register
};
struct IerPort {
  FakeUart* uart;
  IerPort& operator=(std::uint32_t v);
};
struct IirPort {
  FakeUart* uart;
  IirPort& operator=(std::uint32_t v);
  operator std::uint32_t() const;  // NOLINT
};
struct LsrPort {
  FakeUart* uart;
  operator std::uint32_t() const;  // NOLINT
};

struct FakeUart {
  DataPort rbr_thr_dll{this};
  IerPort ier_dlm{this};
  IirPort iir_fcr{this};
  std::uint32_t lcr = 0;
  std::uint32_t mcr = 0;
  LsrPort lsr{this};
  std::uint32_t msr = 0;
  std::uint32_t fdr = 0x10;

  std::uint32_t dll = 0, dlm = 0, ier = 0, fcr = 0;
  std::deque<std::uint8_t> tx_fifo;
  std::vector<std::uint8_t> wire;
  std::deque<RxByte> rx_fifo;
  mutable bool overrun = false;
  mutable bool thre_pending = false;
  int fifo_overflows = 0;

  // The shifter sends everything in the FIFO; the FIFO-empty interrupt becomes pending.
  void transmit_all() {
    wire.insert(wire.end(), tx_fifo.begin(), tx_fifo.end());
    tx_fifo.clear();
    thre_pending = true;
  }
};

DataPort& DataPort::operator=(std::uint32_t v) {
  if ((uart->lcr & uart::kLcrDlab) != 0) {
    uart->dll = v;
  } else if (uart->tx_fifo.size() >= uart::kTxFifoBytes) {
    ++uart->fifo_overflows;
  } else {
    uart->tx_fifo.push_back(static_cast<std::uint8_t>(v));
    uart->thre_pending = false;  // writing THR clears the THRE interrupt
  }
  return *this;
}
DataPort::operator std::uint32_t() const {
  if (uart->rx_fifo.empty()) return 0;
  const std::uint8_t v = uart->rx_fifo.front().value;
  uart->rx_fifo.pop_front();
  return v;
}
IerPort& IerPort::operator=(std::uint32_t v) {
  if ((uart->lcr & uart::kLcrDlab) != 0) {
    uart->dlm = v;
  } else {
    uart->ier = v;
  }
  return *this;
}
IirPort& IirPort::operator=(std::uint32_t v) {
  uart->fcr = v;
  return *this;
}
IirPort::operator std::uint32_t() const {
  if (!uart->rx_fifo.empty() && uart->rx_fifo.front().errors != 0) return uart::kIirRxLine;
  if (uart->overrun) return uart::kIirRxLine;
  if (!uart->rx_fifo.empty()) return uart::kIirRxData;
  if (uart->thre_pending && (uart->ier & uart::kIerThre) != 0) {
    uart->thre_pending = false;  // reading IIR acknowledges THRE
    return uart::kIirThre;
  }
  return uart::kIirNonePending;
}
LsrPort::operator std::uint32_t() const {
  std::uint32_t v = uart->tx_fifo.empty() ? uart::kLsrThrEmpty : 0u;
  if (!uart->rx_fifo.empty()) v |= uart::kLsrRxReady | uart->rx_fifo.front().errors;
  if (uart->overrun) v |= uart::kLsrOverrun;
  uart->overrun = false;  // reading LSR clears OE
  return v;
}

using TestUart = lpc::Uart<FakeUart>;

class UartTest : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(link.init(lpc::UartConfig{25'000'000, 115'200, false})); }
  // Lets the hardware send until the transmit side is idle.
  void drain() {
    for (int i = 0; i < 1000 && !hw.tx_fifo.empty(); ++i) {
      EXPECT_LE(hw.tx_fifo.size(), uart::kTxFifoBytes);
      hw.transmit_all();
      link.on_interrupt();
    }
  }
  std::vector<std::uint8_t> pattern(std::size_t n) {
    std::vector<std::uint8_t> v(n);
    for (std::size_t i = 0; i < n; ++i) v[i] = static_cast<std::uint8_t>(i * 7u + 1u);
    return v;
  }

  FakeUart hw;
  std::uint8_t tx_storage[64] = {};
  std::uint8_t rx_storage[16] = {};
  TestUart link{hw, tx_storage, 64, rx_storage, 16};
};

double baud_of(std::uint32_t pclk, std::uint32_t dl, std::uint32_t add, std::uint32_t mul) {
  return pclk / (16.0 * dl * (1.0 + double(add) / double(mul)));
}

}  // namespace

TEST_F(UartTest, InitProgramsDivisorAnd8N1) {
  const auto d = lpc::compute_uart_divisor(25'000'000, 115'200);
  EXPECT_EQ(hw.dll | (hw.dlm << 8), d.dl);
  EXPECT_EQ(hw.fdr, d.fdr());
  EXPECT_EQ(hw.lcr, 0x03u);
  EXPECT_EQ(hw.ier, uart::kIerRxData | uart::kIerThre | uart::kIerRxLine);
  EXPECT_EQ(hw.mcr, 0u);
  EXPECT_LT(std::fabs(baud_of(25'000'000, d.dl, d.divaddval, d.mulval) - 115200.0) / 115200.0,
            0.015);
}

TEST_F(UartTest, IdleTransmitterStartsAtOnceAndInterruptRefills) {
  const auto data = pattern(40);
  EXPECT_EQ(link.write(data.data(), data.size()), 40u);
  EXPECT_EQ(hw.tx_fifo.size(), 16u);  // FIFO filled, the rest waits in the ring
  EXPECT_TRUE(link.transmitting());
  drain();
  EXPECT_EQ(hw.wire, data);
  EXPECT_EQ(hw.fifo_overflows, 0);
  hw.transmit_all();
  link.on_interrupt();  // FIFO empty, ring empty: idle
  EXPECT_FALSE(link.transmitting());
  const auto more = pattern(3);
  EXPECT_EQ(link.write(more.data(), more.size()), 3u);
  EXPECT_EQ(hw.tx_fifo.size(), 3u);  // restarted by write()
}

TEST_F(UartTest, FullRingTakesOnlyWhatFitsAndNeverWaits) {
  EXPECT_EQ(link.write_space(), 64u);
  const auto data = pattern(200);
  EXPECT_EQ(link.write(data.data(), data.size()), 64u);
  EXPECT_EQ(link.write_space(), 16u);  // 16 went on into the FIFO
  EXPECT_EQ(link.write(data.data() + 64, 200 - 64), 16u);
  EXPECT_EQ(link.write_space(), 0u);
  EXPECT_EQ(link.write(data.data() + 80, 10), 0u);
  drain();
  EXPECT_EQ(hw.wire, std::vector<std::uint8_t>(data.begin(), data.begin() + 80));
  EXPECT_EQ(link.write_space(), 64u);
}

TEST_F(UartTest, EmptyRingsReadNothing) {
  std::uint8_t out[8];
  EXPECT_EQ(link.read(out, sizeof(out)), 0u);
  EXPECT_EQ(link.write(out, 0), 0u);
  EXPECT_TRUE(hw.tx_fifo.empty());
  link.on_interrupt();  // spurious: nothing pending
}

TEST_F(UartTest, ReceiveRingAndDroppedBytes) {
  for (const char c : std::string("hello")) hw.rx_fifo.push_back({static_cast<std::uint8_t>(c), 0});
  link.on_interrupt();
  std::uint8_t out[32] = {};
  ASSERT_EQ(link.read(out, sizeof(out)), 5u);
  EXPECT_EQ(std::string(reinterpret_cast<char*>(out), 5), "hello");
  for (int i = 0; i < 20; ++i) hw.rx_fifo.push_back({static_cast<std::uint8_t>(i), 0});
  link.on_interrupt();
  EXPECT_EQ(link.read(out, sizeof(out)), 16u);  // the ring holds 16
  EXPECT_EQ(out[15], 15);
  EXPECT_EQ(link.counters().rx_dropped, 4u);
}

TEST_F(UartTest, LineErrorsAreCountedAndBadBytesDiscarded) {
  hw.overrun = true;
  hw.rx_fifo.push_back({0x61, 0});
  hw.rx_fifo.push_back({0x62, uart::kLsrFraming});
  hw.rx_fifo.push_back({0x63, uart::kLsrParity});
  hw.rx_fifo.push_back({0, uart::kLsrBreak | uart::kLsrFraming});
  hw.rx_fifo.push_back({0x64, 0});
  link.on_interrupt();
  std::uint8_t out[8] = {};
  ASSERT_EQ(link.read(out, sizeof(out)), 2u);
  EXPECT_EQ(out[0], 0x61);
  EXPECT_EQ(out[1], 0x64);
  EXPECT_EQ(link.counters().overruns, 1u);
  EXPECT_EQ(link.counters().framing_errors, 1u);
  EXPECT_EQ(link.counters().parity_errors, 1u);
  EXPECT_EQ(link.counters().breaks, 1u);
}

TEST_F(UartTest, FlowControlSetsAutoRtsCts) {
  FakeUart hw2;
  TestUart link2{hw2, tx_storage, 64, rx_storage, 16};
  ASSERT_TRUE(link2.init(lpc::UartConfig{25'000'000, 115'200, true}));
  EXPECT_EQ(hw2.mcr, uart::kMcrAutoRts | uart::kMcrAutoCts);
}

TEST_F(UartTest, UnreachableRateIsRefused) {
  FakeUart hw2;
  TestUart link2{hw2, tx_storage, 64, rx_storage, 16};
  EXPECT_FALSE(link2.init(lpc::UartConfig{1'000'000, 115'200, false}));  // below 16 x baud
  EXPECT_FALSE(link2.init(lpc::UartConfig{4'000'000, 230'400, false}));  // 8.5 % off at best
}

// Crystal/PCLK and baud combinations a WIMU might meet: every one within 1.5 % of the target,
// with legal register values.
TEST(UartDivisor, TableOfClocksAndRatesWithin1Point5Percent) {
  const std::uint32_t pclks[] = {100'000'000, 50'000'000, 25'000'000, 12'500'000,  // 100 MHz CCLK
                                 12'000'000, 3'000'000,                            // crystal
                                 14'745'600, 18'432'000, 4'000'000};                // UART xtals, IRC
  const std::uint32_t bauds[] = {9600, 19200, 38400, 57600, 115200, 230400, 460800, 921600};
  int checked = 0;
  for (const std::uint32_t pclk : pclks) {
    for (const std::uint32_t baud : bauds) {
      // Reachable at all: 16 x baud x 3 (smallest DL with a fraction) <= PCLK / 1.07 or plain.
      if (static_cast<std::uint64_t>(baud) * 16u * 3u > pclk) continue;
      const lpc::UartDivisor d = lpc::compute_uart_divisor(pclk, baud);
      ASSERT_TRUE(d.ok) << pclk << " " << baud;
      EXPECT_GE(d.mulval, 1u);
      EXPECT_LE(d.mulval, 15u);
      EXPECT_LT(d.divaddval, d.mulval);
      EXPECT_GE(d.dl, d.divaddval > 0 ? 3u : 1u);
      EXPECT_LE(d.dl, 0xFFFFu);
      const double actual = baud_of(pclk, d.dl, d.divaddval, d.mulval);
      const double error = std::fabs(actual - baud) / baud;
      EXPECT_LT(error, 0.015) << pclk << " Hz, " << baud << " baud: " << actual;
      EXPECT_NEAR(d.error_ppm, error * 1e6, 1.0);
      ++checked;
    }
  }
  EXPECT_GE(checked, 50);
}

TEST(UartDivisor, UserManualExampleQuality) {
  // UM10360's example: PCLK 12 MHz, 115200 baud -> DL 4, DIVADDVAL 5, MULVAL 8 -> 115384.6
  // (0.16 %). The search must do at least as well.
  const lpc::UartDivisor d = lpc::compute_uart_divisor(12'000'000, 115'200);
  ASSERT_TRUE(d.ok);
  EXPECT_LE(std::fabs(baud_of(12'000'000, d.dl, d.divaddval, d.mulval) - 115200.0),
            115384.62 - 115200.0 + 0.01);
  EXPECT_FALSE(lpc::compute_uart_divisor(0, 9600).ok);
  EXPECT_FALSE(lpc::compute_uart_divisor(12'000'000, 0).ok);
}
