#!/usr/bin/env bash
# impossible_info.sh WIMU WORKDIR
# A crafted info frame (valid CRC) with sample_rate_hz 0, ma_length 0 or p0_pa 0: `replay`
# and `decode` name its byte offset, skip it and go on; no NaN or infinity is written.
set -euo pipefail
wimu=$1 work=$2
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }
"$wimu" sim --scenario static --seconds 5 --seed 3 --out "$work/good.cap"
for spoil in "sample_rate_hz 0" "ma_length 0" "p0_pa 0"; do
  read -r field value <<<"$spoil"
  cap="$work/$field.cap"
  offset=$(python3 "$here/spoil_info.py" "$work/good.cap" "$cap" "$field" "$value")
  expected="byte $offset: info frame \\(sequence [0-9]+\\) skipped: $field is $value"
  "$wimu" replay "$cap" --verify --out "$work/$field.replay.csv" 2>"$work/$field.replay.err" ||
    fail "$field $value: replay --verify failed: $(cat "$work/$field.replay.err")"
  grep -qE "$expected" "$work/$field.replay.err" || fail "$field: replay did not name byte $offset"
  "$wimu" decode "$cap" --out "$work/$field.decode.csv" 2>"$work/$field.decode.err"
  grep -qE "$expected" "$work/$field.decode.err" || fail "$field: decode did not name byte $offset"
  for csv in "$work/$field.replay.csv" "$work/$field.decode.csv"; do
    if grep -qiE 'nan|inf' "$csv"; then fail "$csv holds a NaN or infinity"; fi
    (( $(grep -vc '^#' "$csv") == 251 )) || fail "$csv: not one row per sample"
  done
done
