#include "tools/replay/chain_resync.hpp"

#include <limits>

namespace wimu::tools::replay {

void ChainResync::start(const dsp::ChainConfig& config) {
  config_ = config;
  // The caller's configuration is one the unit's pipeline accepted, so this cannot fail.
  chain_.configure(config);
  pushes_ = 0;
  state_ = config.method == dsp::Method::c ? State::filter_lost : State::refilling;
}

void ChainResync::rezero() {
  // Only once the filter output is the unit's can a new capture be followed sample by sample;
  // before that the bias is taken from the stream as for a capture whose start was lost.
  if (state_ == State::bias_unknown || state_ == State::in_step) {
    bias_.set_samples(config_.bias_samples);
    state_ = State::in_step;
  }
}

ChainResync::Step ChainResync::push(std::int32_t altitude_q16_m,
                                    std::int32_t unit_relative_q16_m, bool unit_relative_valid) {
  const std::int32_t filtered_q16_m = chain_.push(altitude_q16_m).filtered_q16_m;
  if (pushes_ < std::numeric_limits<std::uint32_t>::max()) ++pushes_;
  Step step;
  switch (state_) {
    case State::filter_lost:
      step.reason = PartialReason::filter_state_lost;
      return step;
    case State::refilling: {
      const std::uint32_t needed = config_.method == dsp::Method::a ? 1u : config_.ma_length;
      if (pushes_ < needed) {
        step.reason = PartialReason::chain_refilling;
        return step;
      }
      state_ = State::bias_unknown;
      [[fallthrough]];
    }
    case State::bias_unknown: {
      // A saturated difference does not give the bias back; neither does a bias that would
      // not fit (the unit's is a mean of int32 values).
      constexpr std::int32_t kMin = std::numeric_limits<std::int32_t>::min();
      constexpr std::int32_t kMax = std::numeric_limits<std::int32_t>::max();
      const std::int64_t bias = std::int64_t{filtered_q16_m} - unit_relative_q16_m;
      if (!unit_relative_valid || unit_relative_q16_m == kMin || unit_relative_q16_m == kMax ||
          bias < kMin || bias > kMax) {
        step.reason = PartialReason::bias_unknown;
        return step;
      }
      // A one-sample capture of the bias itself holds it in the firmware's own BiasCapture,
      // which then gives relative = filtered - bias exactly as the unit computes it.
      bias_.set_samples(1);
      bias_.push(static_cast<std::int32_t>(bias));
      state_ = State::in_step;
      step.reason = PartialReason::bias_resynchronised;
      return step;
    }
    case State::in_step:
      break;
  }
  step.relative_q16_m = bias_.push(filtered_q16_m);
  step.relative_valid = bias_.valid();
  step.comparable = true;
  return step;
}

}  // namespace wimu::tools::replay
