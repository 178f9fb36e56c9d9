#!/usr/bin/env bash
# verify_scenario.sh WIMU WORKDIR SCENARIO SECONDS [sim options...]
# Simulates SCENARIO, then `wimu replay --verify` must recompute every sample bit for bit, and
# `wimu decode` must turn the capture into a samples CSV with one row per sample.
# With VERIFY_NOT_READY_ALLOWED=1 (fault plans that take the sensor away) samples the unit
# flagged "sensor not ready" may stay unchecked (`--allow-unchecked`), but no other reason,
# and every other sample must be fully recomputed.
set -euo pipefail
wimu=$1 work=$2 scenario=$3 seconds=$4
shift 4
mkdir -p "$work"
cap="$work/$scenario.cap"
"$wimu" sim --scenario "$scenario" --seconds "$seconds" --seed 7 --out "$cap" "$@"
replay_opts=()
if [[ "${VERIFY_NOT_READY_ALLOWED:-0}" == 1 ]]; then replay_opts+=(--allow-unchecked); fi
out=$("$wimu" replay "$cap" --verify "${replay_opts[@]}")
echo "$out"
line1='^([0-9]+) samples, ([0-9]+) mismatches$'
line2='^([0-9]+) fully recomputed, ([0-9]+) partly checked, ([0-9]+) not checkable \(of ([0-9]+) samples in the capture\)$'
compared=$(sed -nE "s/$line1/\1/p" <<<"$out")
mismatches=$(sed -nE "s/$line1/\2/p" <<<"$out")
full=$(sed -nE "s/$line2/\1/p" <<<"$out")
partly=$(sed -nE "s/$line2/\2/p" <<<"$out")
unchecked=$(sed -nE "s/$line2/\3/p" <<<"$out")
total=$(sed -nE "s/$line2/\4/p" <<<"$out")
expected=$(awk -v s="$seconds" 'BEGIN { printf "%d", s * 50 - 1 }')
if [[ -z "$compared" || -z "$total" || "$mismatches" != 0 || "$total" -lt "$expected" ||
      "$partly" != 0 || $((full + unchecked)) != "$total" || "$compared" != "$full" ]]; then
  echo "FAIL: expected at least $expected samples, all fully recomputed, 0 mismatches" >&2
  exit 1
fi
if (( unchecked != 0 )); then
  if [[ "${VERIFY_NOT_READY_ALLOWED:-0}" != 1 ]] ||
     ! grep -qxE "not checkable: $unchecked sensor not ready \(the unit computed nothing\)" <<<"$out"; then
    echo "FAIL: $unchecked samples not checkable" >&2
    exit 1
  fi
fi
"$wimu" decode "$cap" --out "$work/$scenario.csv"
rows=$(grep -vc '^#' "$work/$scenario.csv")
if (( rows - 1 != total )); then
  echo "FAIL: decode wrote $((rows - 1)) rows for $total samples" >&2
  exit 1
fi
