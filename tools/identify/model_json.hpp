// The model JSON of the file contract (`wimu identify --json`, read by `wimu design`):
// top-level numbers tau_s, sigma_c_m, sigma_u_m, s_m, a, b, ho, ts_s, windows (10 % trimmed
// means; the noise-model numbers from the map named by "map"), sigma_u_period_s, the SDs
// (*_sd), both maps in "bilinear" and "exact", the pre-processing, and the per-window table;
// "usable" (tools/identify/model_usability.hpp), "problems" and, when not usable, "advice".
#pragma once

#include <string>
#include <vector>

#include "dsp/design/noise_model.hpp"
#include "tools/identify/identification.hpp"

namespace wimu::tools::identify {

enum class MapChoice { exact, bilinear };

std::string model_json(const IdentifyResult& result, const Preprocessed& data, const std::string& input,
                       MapChoice top_level);

// Reads the noise model from a model JSON: tau_s, sigma_c_m, sigma_u_m and sigma_u_period_s
// (or ts_s). Throws wimu::tools::Error naming the file and the key on bad content, and with
// the problems and the advice when the model says it is not usable.
dsp::design::NoiseModel read_model_json(const std::string& path);

}  // namespace wimu::tools::identify
