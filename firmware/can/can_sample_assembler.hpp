// Receiver side: joins the three frames of a sample (same node, same seq byte) into a
// CanSample. Frames may arrive interleaved with other samples' frames or be lost; a sample that
// never completes is dropped and counted, never completed with another sample's fields.
// Portable (no heap): the host tools use it and a unit could listen to another unit with it.
#pragma once

#include <cstdint>

#include "firmware/can/can_codec.hpp"

namespace wimu::fw::can {

class CanSampleAssembler {
 public:
  static constexpr std::uint8_t kSlots = 4;  // samples in flight at once

  struct Counters {
    std::uint32_t completed = 0;
    std::uint32_t incomplete = 0;  // parts of a sample were lost: the others were discarded
    std::uint32_t duplicates = 0;  // a part arrived twice for a sample still open
  };

  // Feeds one decoded frame; true (and `out` set) when it completed a sample. Status and info
  // frames are ignored here (false).
  bool push(const CanDecoded& decoded, CanSample& out);
  // Discards the open samples (end of the recording) and counts them incomplete; returns how
  // many there were.
  std::uint32_t flush();
  [[nodiscard]] const Counters& counters() const { return counters_; }

 private:
  struct Slot {
    bool used = false;
    std::uint8_t node_id = 0;
    std::uint8_t seq = 0;
    std::uint8_t parts = 0;  // bit per CanMessage::sample_*
    std::uint32_t opened = 0;
    CanSample sample{};
  };
  Slot* slot_for(std::uint8_t node_id, std::uint8_t seq, std::uint8_t part_bit);

  Slot slots_[kSlots]{};
  std::uint32_t opened_count_ = 0;
  Counters counters_{};
};

}  // namespace wimu::fw::can
