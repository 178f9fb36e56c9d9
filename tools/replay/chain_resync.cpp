#include "tools/replay/chain_resync.hpp"

#include <limits>

namespace wimu::tools::replay {

namespace {

using dsp::WhiteningFilter;

// What the unit's filter keeps as x[n-1]: its input after the clamp.
std::int32_t clamped_input(std::int32_t x_q16_m) {
  return x_q16_m > dsp::kWhiteningInputLimitQ16    ? dsp::kWhiteningInputLimitQ16
         : x_q16_m < -dsp::kWhiteningInputLimitQ16 ? -dsp::kWhiteningInputLimitQ16
                                                   : x_q16_m;
}

// A bracketing copy may step beyond the bound no real run reaches; the unit's state is within
// it, so the bracket stays one after the clamp (which also keeps push() from overflowing).
void clamp_to_bound(WhiteningFilter& filter) {
  WhiteningFilter::State s = filter.state();
  if (s.previous_output_wide > WhiteningFilter::kMaxStateWide) {
    s.previous_output_wide = WhiteningFilter::kMaxStateWide;
  } else if (s.previous_output_wide < -WhiteningFilter::kMaxStateWide) {
    s.previous_output_wide = -WhiteningFilter::kMaxStateWide;
  } else {
    return;
  }
  filter.set_state(s);
}

}  // namespace

void ChainResync::start(const dsp::ChainConfig& config) {
  config_ = config;
  // Accepted by the unit's pipeline, so neither can fail.
  moving_average_.set_length(config.ma_length);
  whitening_.set_coefficients(config.whitening);
  whitening_upper_.set_coefficients(config.whitening);
  pushes_ = 0;
  state_ = State::refilling;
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
  Step step;
  std::int32_t filtered_q16_m = altitude_q16_m;
  if (config_.method != dsp::Method::a) {
    filtered_q16_m = moving_average_.push(altitude_q16_m);
  }
  if (pushes_ < std::numeric_limits<std::uint32_t>::max()) ++pushes_;

  if (state_ == State::refilling) {
    const std::uint32_t needed = config_.method == dsp::Method::a ? 1u : config_.ma_length;
    if (pushes_ < needed) {
      step.reason = PartialReason::chain_refilling;
      return step;
    }
    if (config_.method == dsp::Method::c) {
      // This output is the unit's filter input; its y[n-1] is anywhere within the bound.
      // The two copies take this input as x[n-1] and enclose y from the next sample on.
      const std::int32_t x = clamped_input(filtered_q16_m);
      whitening_.set_state({x, -WhiteningFilter::kMaxStateWide});
      whitening_upper_.set_state({x, WhiteningFilter::kMaxStateWide});
      state_ = State::filter_converging;
      step.reason = PartialReason::filter_state_lost;
      return step;
    }
    state_ = State::bias_unknown;
  } else if (config_.method == dsp::Method::c) {
    const std::int32_t lower_q16_m = whitening_.push(filtered_q16_m);
    if (state_ == State::filter_converging) {
      whitening_upper_.push(filtered_q16_m);
      clamp_to_bound(whitening_);
      clamp_to_bound(whitening_upper_);
      if (!(whitening_.state() == whitening_upper_.state())) {
        step.reason = PartialReason::filter_state_lost;
        return step;
      }
      state_ = State::bias_unknown;
    }
    filtered_q16_m = lower_q16_m;
  }

  if (state_ == State::bias_unknown) {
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
  step.relative_q16_m = bias_.push(filtered_q16_m);
  step.relative_valid = bias_.valid();
  step.comparable = true;
  return step;
}

}  // namespace wimu::tools::replay
