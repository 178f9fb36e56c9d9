// The CAN1 driver against a simulated LPC17xx CAN register block: the simulation implements
// what UM10360 says the registers do (command register actions, per-buffer TBS/TCS, TPM
// priority order, reset-mode-only BTR/GSR writes, bus-off entering reset mode and recovering
// after RM is cleared, one receive buffer with data overrun) and plays the bus.
#include <gtest/gtest.h>

#include <deque>
#include <vector>

#include "bsp/lpc1768/drivers/can_controller.hpp"
#include "firmware/can/can_sample_assembler.hpp"
#include "firmware/can/can_telemetry.hpp"

namespace wimu::bsp::lpc1768 {
namespace {

class SimCan;

// A register: reads and writes go to the simulation.
class SimReg {
 public:
  SimReg(SimCan* sim, int index) : sim_(sim), index_(index) {}
  operator std::uint32_t() const;  // NOLINT: behaves like a volatile uint32_t
  SimReg& operator=(std::uint32_t value);
  SimReg(const SimReg&) = delete;

 private:
  SimCan* sim_;
  int index_;
};

enum Reg { kMod, kCmr, kGsr, kIcr, kIer, kBtr, kEwl, kSr, kRfs, kRid, kRda, kRdb,
           kTfi0, kTid0, kTda0, kTdb0 };

struct SimTxBuffer {
  SimReg tfi, tid, tda, tdb;
};

class SimCan {
 public:
  SimReg mod{this, kMod}, cmr{this, kCmr}, gsr{this, kGsr}, icr{this, kIcr}, ier{this, kIer},
      btr{this, kBtr}, ewl{this, kEwl}, sr{this, kSr}, rfs{this, kRfs}, rid{this, kRid},
      rda{this, kRda}, rdb{this, kRdb};
  SimTxBuffer tx[3] = {{{this, kTfi0}, {this, kTid0}, {this, kTda0}, {this, kTdb0}},
                       {{this, kTfi0 + 4}, {this, kTid0 + 4}, {this, kTda0 + 4}, {this, kTdb0 + 4}},
                       {{this, kTfi0 + 8}, {this, kTid0 + 8}, {this, kTda0 + 8}, {this, kTdb0 + 8}}};

  // Hardware state.
  std::uint32_t mod_ = 1;  // reset value: RM = 1
  std::uint32_t btr_ = 0x1C0000u;
  std::uint32_t ier_ = 0;
  std::uint32_t tx_regs_[3][4] = {};
  bool pending_[3] = {};
  bool released_[3] = {true, true, true};
  bool complete_[3] = {};
  std::uint8_t tec_ = 0, rec_ = 0;
  bool bus_off_ = false;
  int recovery_left_ = -1;  // service reads until recovery completes, -1: not recovering
  bool rx_full_ = false, overrun_ = false;
  std::uint32_t rx_[4] = {};
  std::deque<bsp::CanFrame> rx_queue_;
  int btr_writes_outside_reset = 0;
  int gsr_writes_outside_reset = 0;
  int tx_requests_while_pending = 0;
  std::vector<bsp::CanFrame> wire;
  std::vector<std::uint32_t> wire_priorities;

  bool reset_mode() const { return (mod_ & 1u) != 0; }

  std::uint32_t read(int r) {
    switch (r) {
      case kMod: return mod_;
      case kGsr: {
        tick_recovery();
        const bool all_free = released_[0] && released_[1] && released_[2];
        return (rx_full_ ? 1u : 0u) | (overrun_ ? 2u : 0u) | (all_free ? 4u : 0u) |
               ((tec_ >= 96 || rec_ >= 96) ? 0x40u : 0u) | (bus_off_ ? 0x80u : 0u) |
               (static_cast<std::uint32_t>(rec_) << 16) | (static_cast<std::uint32_t>(tec_) << 24);
      }
      case kSr: {
        std::uint32_t v = 0;
        for (unsigned b = 0; b < 3; ++b) {
          if (released_[b]) v |= 1u << (8 * b + 2);
          if (complete_[b]) v |= 1u << (8 * b + 3);
        }
        return v | (rx_full_ ? 1u : 0u) | (bus_off_ ? 0x80u : 0u);
      }
      case kBtr: return btr_;
      case kIer: return ier_;
      case kRfs: return rx_[0];
      case kRid: return rx_[1];
      case kRda: return rx_[2];
      case kRdb: return rx_[3];
      default:
        if (r >= kTfi0) return tx_regs_[(r - kTfi0) / 4][(r - kTfi0) % 4];
        return 0;
    }
  }

  void write(int r, std::uint32_t v) {
    switch (r) {
      case kMod:
        if (bus_off_ && reset_mode() && (v & 1u) == 0) recovery_left_ = 3;
        mod_ = v;
        return;
      case kBtr:
        if (!reset_mode()) ++btr_writes_outside_reset;
        else btr_ = v;
        return;
      case kGsr:
        if (!reset_mode()) {
          ++gsr_writes_outside_reset;
          return;
        }
        tec_ = static_cast<std::uint8_t>(v >> 24);
        rec_ = static_cast<std::uint8_t>(v >> 16);
        return;
      case kIer: ier_ = v; return;
      case kCmr:
        if ((v & 4u) != 0) load_rx();        // RRB
        if ((v & 8u) != 0) overrun_ = false;  // CDO
        if ((v & 1u) != 0) {
          for (unsigned b = 0; b < 3; ++b) {
            if ((v & (1u << (5 + b))) == 0) continue;
            if (!released_[b]) {
              ++tx_requests_while_pending;
              continue;
            }
            pending_[b] = true;
            released_[b] = false;
            complete_[b] = false;
          }
        }
        return;
      default:
        if (r >= kTfi0) {
          const unsigned b = static_cast<unsigned>(r - kTfi0) / 4;
          if (!released_[b]) ++tx_requests_while_pending;  // writing a locked buffer
          tx_regs_[b][(r - kTfi0) % 4] = v;
        }
        return;
    }
  }

  // The bus sends the highest-priority pending frame (TPM: lowest PRIO; else lowest id).
  bool transmit_one() {
    if (reset_mode() || bus_off_) return false;
    int chosen = -1;
    for (int b = 0; b < 3; ++b) {
      if (!pending_[b]) continue;
      if (chosen < 0) {
        chosen = b;
        continue;
      }
      const bool tpm = (mod_ & 8u) != 0;
      const std::uint32_t key_b = tpm ? (tx_regs_[b][0] & 0xFFu) : tx_regs_[b][1];
      const std::uint32_t key_c = tpm ? (tx_regs_[chosen][0] & 0xFFu) : tx_regs_[chosen][1];
      if (key_b < key_c) chosen = b;
    }
    if (chosen < 0) return false;
    const auto* t = tx_regs_[chosen];
    bsp::CanFrame f;
    f.extended = (t[0] & (1u << 31)) != 0;
    f.id = t[1];
    f.dlc = static_cast<std::uint8_t>((t[0] >> 16) & 0xF);
    for (unsigned i = 0; i < 4; ++i) {
      f.data[i] = static_cast<std::uint8_t>(t[2] >> (8 * i));
      f.data[4 + i] = static_cast<std::uint8_t>(t[3] >> (8 * i));
    }
    wire.push_back(f);
    wire_priorities.push_back(t[0] & 0xFFu);
    pending_[chosen] = false;
    released_[chosen] = true;
    complete_[chosen] = true;
    return true;
  }
  void drain_bus() {
    while (transmit_one()) {
    }
  }

  void force_bus_off() {
    bus_off_ = true;
    tec_ = 255;
    mod_ |= 1u;  // the controller enters reset mode by itself
    for (unsigned b = 0; b < 3; ++b) {
      if (pending_[b]) {
        pending_[b] = false;
        released_[b] = true;
        complete_[b] = false;
      }
    }
  }
  void tick_recovery() {
    if (recovery_left_ > 0 && --recovery_left_ == 0) {
      bus_off_ = false;
      tec_ = rec_ = 0;
      recovery_left_ = -1;
    }
  }

  void inject_rx(const bsp::CanFrame& f, bool rtr = false) {
    rx_queue_.push_back(f);
    if (rtr) rx_queue_.back().dlc = static_cast<std::uint8_t>(rx_queue_.back().dlc | 0x80u);
    if (!rx_full_) load_rx();
  }
  void overflow_rx() { overrun_ = true; }
  void load_rx() {
    rx_full_ = false;
    if (rx_queue_.empty()) return;
    bsp::CanFrame f = rx_queue_.front();
    rx_queue_.pop_front();
    const bool rtr = (f.dlc & 0x80u) != 0;
    f.dlc &= 0x0Fu;
    rx_[0] = (static_cast<std::uint32_t>(f.dlc) << 16) | (rtr ? 1u << 30 : 0u) |
             (f.extended ? 1u << 31 : 0u);
    rx_[1] = f.id;
    rx_[2] = rx_[3] = 0;
    for (unsigned i = 0; i < 4; ++i) {
      rx_[2] |= static_cast<std::uint32_t>(f.data[i]) << (8 * i);
      rx_[3] |= static_cast<std::uint32_t>(f.data[4 + i]) << (8 * i);
    }
    rx_full_ = true;
  }
};

SimReg::operator std::uint32_t() const { return sim_->read(index_); }
SimReg& SimReg::operator=(std::uint32_t value) {
  sim_->write(index_, value);
  return *this;
}

using Driver = CanController<SimCan, std::uint32_t, 8>;

bsp::CanFrame frame(std::uint32_t id, std::uint8_t tag) {
  bsp::CanFrame f;
  f.id = id;
  f.dlc = 8;
  for (std::uint8_t i = 0; i < 8; ++i) f.data[i] = static_cast<std::uint8_t>(tag + i);
  return f;
}

struct Fixture : ::testing::Test {
  SimCan sim;
  std::uint32_t afmr = can::kAfmrOff;
  Driver driver{sim, afmr};
  void SetUp() override {
    CanConfig config;
    config.pclk_hz = 50'000'000;
    ASSERT_TRUE(driver.init(config));
  }
};

TEST_F(Fixture, InitProgramsTimingInResetModeAndJoinsTheBus) {
  EXPECT_EQ(sim.btr_, compute_can_bit_timing(50'000'000, 500'000).btr());
  EXPECT_EQ(sim.btr_writes_outside_reset, 0);
  EXPECT_EQ(sim.gsr_writes_outside_reset, 0);
  EXPECT_FALSE(sim.reset_mode());
  EXPECT_EQ(sim.mod_ & can::kModTxPriority, can::kModTxPriority);
  EXPECT_EQ(afmr, can::kAfmrBypass);
  EXPECT_EQ(driver.bit_timing().sample_point_permille, 850);
}

TEST(CanControllerInit, ImpossibleClockLeavesTheControllerOffTheBus) {
  SimCan sim;
  std::uint32_t afmr = 0;
  Driver driver{sim, afmr};
  CanConfig config;
  config.pclk_hz = 25'000'001;
  EXPECT_FALSE(driver.init(config));
  EXPECT_TRUE(sim.reset_mode());
  EXPECT_FALSE(driver.send(frame(0x190, 0)));
  EXPECT_EQ(driver.driver_counters().frames_dropped, 1u);
}

TEST_F(Fixture, FramesGoOutInSendOrderEvenWhenIdsWouldReorderThem) {
  // Ids descending: identifier priority would send them backwards.
  for (std::uint8_t i = 0; i < 6; ++i) {
    ASSERT_TRUE(driver.send(frame(0x700u - i, static_cast<std::uint8_t>(i * 10))));
  }
  EXPECT_EQ(driver.queued(), 3u);  // three in the hardware, three in the ring
  for (int round = 0; round < 4; ++round) {
    sim.drain_bus();
    driver.service();
  }
  ASSERT_EQ(sim.wire.size(), 6u);
  for (std::uint8_t i = 0; i < 6; ++i) {
    EXPECT_EQ(sim.wire[i].id, 0x700u - i);
    EXPECT_EQ(sim.wire[i].data[0], i * 10);
    EXPECT_EQ(sim.wire[i].data[7], i * 10 + 7);
  }
  EXPECT_EQ(sim.tx_requests_while_pending, 0);
  EXPECT_EQ(driver.driver_counters().frames_sent, 6u);
}

TEST_F(Fixture, InterleavedSendingAndBusKeepsFifoAcrossThePriorityWrap) {
  // 2000 frames with the bus sending one frame per send(): PRIO values pass 255 many times.
  std::uint32_t next_tag = 0;
  for (int i = 0; i < 2000; ++i) {
    bsp::CanFrame f = frame(0x7FFu - static_cast<std::uint32_t>(i % 5), 0);
    f.data[0] = static_cast<std::uint8_t>(next_tag & 0xFF);
    f.data[1] = static_cast<std::uint8_t>(next_tag >> 8);
    ++next_tag;
    ASSERT_TRUE(driver.send(f)) << i;
    if (i % 3 != 0) sim.transmit_one();  // on average as fast as the sender, in bursts
    if (i % 3 == 2) sim.transmit_one();
  }
  for (int round = 0; round < 2000 && sim.wire.size() < 2000; ++round) {
    sim.drain_bus();
    driver.service();
  }
  ASSERT_EQ(sim.wire.size(), 2000u);
  for (std::uint32_t i = 0; i < 2000; ++i) {
    const std::uint32_t tag = sim.wire[i].data[0] | (static_cast<std::uint32_t>(sim.wire[i].data[1]) << 8);
    ASSERT_EQ(tag, i) << "frame " << i << " out of order";
  }
  EXPECT_EQ(driver.driver_counters().frames_dropped, 0u);
}

TEST_F(Fixture, AFullRingDropsAndCountsWithoutWaiting) {
  // Nothing leaves (bus silent): 3 hardware buffers + 8 ring slots, then drops.
  int accepted = 0;
  for (int i = 0; i < 20; ++i) accepted += driver.send(frame(0x190, 0)) ? 1 : 0;
  EXPECT_EQ(accepted, 11);
  EXPECT_EQ(driver.driver_counters().frames_dropped, 9u);
  EXPECT_EQ(driver.counters().frames_dropped, 9);
  bsp::CanFrame bad = frame(0x800, 0);  // beyond 11 bits
  EXPECT_FALSE(driver.send(bad));
  bad = frame(0x100, 0);
  bad.dlc = 9;
  EXPECT_FALSE(driver.send(bad));
  EXPECT_EQ(driver.driver_counters().frames_dropped, 11u);
}

TEST_F(Fixture, ErrorCountersComeFromGsr) {
  sim.tec_ = 0;
  sim.mod_ |= 1u;  // the test sets the counters the way the hardware would
  sim.write(kGsr, (17u << 24) | (5u << 16));
  sim.mod_ &= ~1u;
  const bsp::CanErrorCounters c = driver.counters();
  EXPECT_EQ(c.transmit_errors, 17);
  EXPECT_EQ(c.receive_errors, 5);
}

TEST_F(Fixture, BusOffIsCountedRecoveredAndTheQueueResumes) {
  for (std::uint8_t i = 0; i < 5; ++i) ASSERT_TRUE(driver.send(frame(0x190, i)));
  sim.force_bus_off();
  EXPECT_EQ(driver.counters().transmit_errors, 255);
  driver.service();  // sees BS: counts, clears RM to start the recovery
  EXPECT_TRUE(driver.bus_off());
  EXPECT_EQ(driver.driver_counters().bus_off_events, 1u);
  EXPECT_EQ(driver.driver_counters().frames_dropped, 3u);  // the three in hardware
  EXPECT_FALSE(sim.reset_mode());
  // While recovering nothing is loaded; new frames queue.
  ASSERT_TRUE(driver.send(frame(0x190, 100)));
  sim.drain_bus();
  EXPECT_TRUE(sim.wire.empty());
  for (int i = 0; i < 5; ++i) driver.service();  // recovery completes (128 x 11 bits)
  EXPECT_FALSE(driver.bus_off());
  EXPECT_EQ(driver.counters().transmit_errors, 0);
  for (int round = 0; round < 4; ++round) {
    sim.drain_bus();
    driver.service();
  }
  ASSERT_EQ(sim.wire.size(), 3u);  // frames 3, 4 and 100, in order
  EXPECT_EQ(sim.wire[0].data[0], 3);
  EXPECT_EQ(sim.wire[1].data[0], 4);
  EXPECT_EQ(sim.wire[2].data[0], 100);
  EXPECT_EQ(driver.counters().bus_off_events, 1);
  // A second bus-off counts again.
  ASSERT_TRUE(driver.send(frame(0x190, 7)));
  sim.force_bus_off();
  driver.service();
  EXPECT_EQ(driver.driver_counters().bus_off_events, 2u);
}

TEST_F(Fixture, ReceiveReadsFramesSkipsRemoteAndCountsOverruns) {
  bsp::CanFrame f;
  EXPECT_FALSE(driver.receive(f));
  bsp::CanFrame a = frame(0x123, 0x40);
  a.dlc = 5;
  bsp::CanFrame e = frame(0x1ABCDEF0, 0x50);
  e.extended = true;
  sim.inject_rx(frame(0x321, 0), true);  // remote frame
  sim.inject_rx(a);
  sim.inject_rx(e);
  ASSERT_TRUE(driver.receive(f));
  EXPECT_EQ(f.id, 0x123u);
  EXPECT_FALSE(f.extended);
  EXPECT_EQ(f.dlc, 5);
  EXPECT_EQ(f.data[0], 0x40);
  EXPECT_EQ(f.data[4], 0x44);
  ASSERT_TRUE(driver.receive(f));
  EXPECT_TRUE(f.extended);
  EXPECT_EQ(f.id, 0x1ABCDEF0u);
  EXPECT_EQ(f.data[7], 0x57);
  EXPECT_FALSE(driver.receive(f));
  sim.overflow_rx();
  EXPECT_FALSE(driver.receive(f));
  EXPECT_EQ(driver.driver_counters().rx_overruns, 1u);
  EXPECT_FALSE(sim.overrun_);
  EXPECT_EQ(driver.driver_counters().rx_frames, 2u);
}

TEST_F(Fixture, TheUnitsTelemetryGoesOutAsDecodableSamples) {
  fw::can::CanTelemetry tx{driver};
  for (std::uint32_t i = 0; i < 100; ++i) {
    fw::can::CanSample s;
    s.sample_index = i;
    s.relative_q16_m = static_cast<std::int32_t>(i) * 100;
    s.method = dsp::Method::b;
    ASSERT_TRUE(tx.publish_sample(s));
    sim.drain_bus();  // the bus is fast compared with 50 Hz
  }
  driver.service();
  ASSERT_EQ(sim.wire.size(), 300u);
  fw::can::CanSampleAssembler assembler;
  std::uint32_t next = 0;
  for (const auto& f : sim.wire) {
    fw::can::CanDecoded d;
    ASSERT_EQ(fw::can::decode_frame(f, d), fw::can::DecodeResult::ok);
    fw::can::CanSample s;
    if (assembler.push(d, s)) {
      EXPECT_EQ(s.sample_index, next);
      EXPECT_EQ(s.relative_q16_m, static_cast<std::int32_t>(next) * 100);
      ++next;
    }
  }
  EXPECT_EQ(next, 100u);
}

}  // namespace
}  // namespace wimu::bsp::lpc1768
