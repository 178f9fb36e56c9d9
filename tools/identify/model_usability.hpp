// Whether an identification gave a noise model the whitening design can use, and why not. The
// paper's ARMA(1,1) model describes a recording at rest: a Gauss-Markov part plus white noise.
// Data it does not describe still give numbers, so the result is judged on what the windows
// say about themselves:
//   - the chosen map's tau, sigma_c and sigma_u must be finite and positive;
//   - the chosen map must be defined in at least half of the windows (the exact map is
//     undefined where b/a <= 0: often the bilinear map is still defined there);
//   - at least half of the windows must be identifiable (|a - b| >= 2 SE): otherwise pole and
//     zero cancel, the data are white noise with no correlated part to whiten;
//   - at least half of the windows must pass Bartlett's whiteness test: otherwise the model
//     leaves structure in the innovations (a trend, a periodic signal, the unit moving).
// identify writes the verdict into the model JSON ("usable", "problems", "advice") and exits
// with kExitNoUsableModel when it is false; design refuses such a model with the advice.
#pragma once

#include <string>
#include <vector>

#include "tools/identify/identification.hpp"
#include "tools/identify/model_json.hpp"

namespace wimu::tools::identify {

// Exit status of `wimu identify` when it ran but no usable model came out (1 is bad input).
inline constexpr int kExitNoUsableModel = 3;

struct ModelUsability {
  bool usable = true;
  std::vector<std::string> problems;  // one sentence each
  std::string advice;                 // what to try; empty when usable
};

ModelUsability assess_model(const IdentifySummary& summary, MapChoice map);

}  // namespace wimu::tools::identify
