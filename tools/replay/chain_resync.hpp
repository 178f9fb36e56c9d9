// Gives the replay the unit's relative altitude back after lost frames.
//
// Altitude, pressure and temperature depend on the calibration, p0 and the raw values only;
// relative_m also depends on the method chain's state, which the missing samples (or a lost
// re-zero reply, or a capture that began after the unit's start) left unknown. No frame
// carries that state, so it is rebuilt from the stream:
//   1. the moving average is a window of the last M inputs: after M received samples have
//      gone into it (one for method A, which has none), its output is the unit's;
//   2. method C's whitening filter is an IIR, its state y[n-1] unknown but bounded; its
//      update is monotone in y[n-1], so two copies started from the two bounds enclose the
//      unit's state at every step, and once they agree the unit's state is that one (each
//      step shrinks the gap by |a1|: a few hundred samples for the paper's filter);
//   3. the bias is a constant once captured, and relative = output - bias: the first sample
//      after that with a valid, unsaturated relative_m gives the unit's bias back, and every
//      sample after it is compared in full; a re-zero acknowledged from then on is captured
//      exactly, as the unit does it.
// The stages are the firmware's own classes (dsp/), chained as dsp::MethodChain chains them.
#pragma once

#include <cstdint>

#include "dsp/bias_capture.hpp"
#include "dsp/method_chain.hpp"
#include "dsp/moving_average.hpp"
#include "dsp/whitening_filter.hpp"
#include "tools/replay/verify_tally.hpp"

namespace wimu::tools::replay {

class ChainResync {
 public:
  struct Step {
    bool comparable = false;  // false: relative_m is not known; `reason` says why
    PartialReason reason = PartialReason::chain_refilling;
    std::int32_t relative_q16_m = 0;
    bool relative_valid = false;
  };

  // The unit's chain state is unknown from here on (a loss): start rebuilding it. `config` is
  // one the unit's pipeline accepted.
  void start(const dsp::ChainConfig& config);
  // The unit acknowledged a re-zero: its bias capture starts again.
  void rezero();
  // One altitude the chain took (a sample with a reading), with what the unit sent for it.
  Step push(std::int32_t altitude_q16_m, std::int32_t unit_relative_q16_m,
            bool unit_relative_valid);

 private:
  enum class State { refilling, filter_converging, bias_unknown, in_step };

  dsp::ChainConfig config_{};
  dsp::MovingAverage moving_average_{};
  dsp::WhiteningFilter whitening_{};        // method C: the lower copy, then the unit's
  dsp::WhiteningFilter whitening_upper_{};  // method C, while converging: the upper copy
  dsp::BiasCapture bias_{};
  std::uint32_t pushes_ = 0;
  State state_ = State::refilling;
};

}  // namespace wimu::tools::replay
