// Throughput of the sample path on the host: pack + frame + COBS, and byte-at-a-time decode +
// unpack. Read it from build/release/bench/bench_protocol (preset release).
#include <benchmark/benchmark.h>

#include <cstdint>
#include <vector>

#include "firmware/protocol/frame_decoder.hpp"
#include "firmware/protocol/sample_message.hpp"

namespace fp = wimu::fw::protocol;

namespace {

fp::SampleMessage sample(std::uint32_t i) {
  fp::SampleMessage s;
  s.sample_index = i;
  s.ut = static_cast<std::uint16_t>(27000 + (i & 0xFF));
  s.up = 23843 + (i & 0x3FF);
  s.temperature_dc = 150;
  s.pressure_pa = 69964 + static_cast<std::int32_t>(i & 0x3F);
  s.altitude_q16_m = static_cast<std::int32_t>(i * 977u);
  s.relative_q16_m = -static_cast<std::int32_t>(i * 13u);
  s.flags = static_cast<std::uint16_t>(i & 0x0800);
  return s;
}

void BM_EncodeSampleFrame(benchmark::State& state) {
  std::uint8_t wire[fp::kSampleWireBytes];
  std::uint32_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(fp::encode_sample_frame(static_cast<std::uint16_t>(i), sample(i), wire, sizeof wire));
    benchmark::ClobberMemory();
    ++i;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_EncodeSampleFrame);

void BM_DecodeSampleFrames(benchmark::State& state) {
  std::vector<std::uint8_t> stream;
  constexpr std::uint32_t kFrames = 4096;
  std::uint8_t wire[fp::kSampleWireBytes];
  for (std::uint32_t i = 0; i < kFrames; ++i) {
    const std::size_t n = fp::encode_sample_frame(static_cast<std::uint16_t>(i), sample(i), wire, sizeof wire);
    stream.insert(stream.end(), wire, wire + n);
  }
  fp::FrameDecoder decoder(fp::kUnitToHostTypes);
  for (auto _ : state) {
    std::uint32_t decoded = 0;
    for (const std::uint8_t b : stream) {
      if (decoder.push(b) == fp::DecodeResult::frame) {
        fp::SampleMessage s;
        decoded += fp::unpack(decoder.frame().payload, decoder.frame().payload_length, s) ? 1u : 0u;
      }
    }
    benchmark::DoNotOptimize(decoded);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * kFrames);
}
BENCHMARK(BM_DecodeSampleFrames);

}  // namespace
