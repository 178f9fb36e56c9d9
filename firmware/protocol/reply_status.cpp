#include "firmware/protocol/reply_status.hpp"

namespace wimu::fw::protocol {

const char* to_string(ReplyStatus status) {
  switch (status) {
    case ReplyStatus::ok:
      return "ok";
    case ReplyStatus::unknown_command:
      return "unknown command";
    case ReplyStatus::malformed:
      return "malformed command";
    case ReplyStatus::out_of_range:
      return "argument out of range";
    case ReplyStatus::oss_exceeds_sample_period:
      return "oss does not fit the sample period";
    case ReplyStatus::storage_failed:
      return "settings store failed";
    case ReplyStatus::not_applied:
      return "not applied";
    case ReplyStatus::filter_gain_out_of_range:
      return "filter DC gain (b0 + b1)/(1 + a1) outside 1/64..1.99";
  }
  return "invalid status";
}

}  // namespace wimu::fw::protocol
