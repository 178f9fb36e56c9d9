#!/usr/bin/env bash
# verify_scenario.sh WIMU WORKDIR SCENARIO SECONDS [sim options...]
# Simulates SCENARIO, then `wimu replay --verify` must recompute every sample bit for bit, and
# `wimu decode` must turn the capture into a samples CSV with one row per sample.
set -euo pipefail
wimu=$1 work=$2 scenario=$3 seconds=$4
shift 4
mkdir -p "$work"
cap="$work/$scenario.cap"
"$wimu" sim --scenario "$scenario" --seconds "$seconds" --seed 7 --out "$cap" "$@"
out=$("$wimu" replay "$cap" --verify)
echo "$out"
samples=$(sed -nE 's/^([0-9]+) samples, ([0-9]+) mismatches$/\1/p' <<<"$out")
mismatches=$(sed -nE 's/^([0-9]+) samples, ([0-9]+) mismatches$/\2/p' <<<"$out")
expected=$(awk -v s="$seconds" 'BEGIN { printf "%d", s * 50 - 1 }')
if [[ -z "$samples" || "$mismatches" != 0 || "$samples" -lt "$expected" ]]; then
  echo "FAIL: expected at least $expected samples and 0 mismatches" >&2
  exit 1
fi
"$wimu" decode "$cap" --out "$work/$scenario.csv"
rows=$(grep -vc '^#' "$work/$scenario.csv")
if (( rows - 1 != samples )); then
  echo "FAIL: decode wrote $((rows - 1)) rows for $samples samples" >&2
  exit 1
fi
