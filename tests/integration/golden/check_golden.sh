#!/usr/bin/env bash
# check_golden.sh WIMU WORKDIR DIGESTS [--update]
# Same seed, same bytes: a short run of each scenario must produce exactly the capture whose
# SHA-256 is committed in DIGESTS. Regenerate only on purpose (a change to the noise model,
# the protocol or the DSP), with the reason in the commit message:
#   tests/integration/golden/check_golden.sh build/host/wimu /tmp/golden \
#       tests/integration/golden/digests.txt --update
set -euo pipefail
wimu=$1 work=$2 digests=$3 mode=${4:-check}
mkdir -p "$work"
status=0
new=$(mktemp)
while read -r scenario seconds seed expected; do
  [[ -z "$scenario" || "$scenario" == \#* ]] && continue
  cap="$work/$scenario-$seconds-$seed.cap"
  "$wimu" sim --scenario "$scenario" --seconds "$seconds" --seed "$seed" --out "$cap" 2>/dev/null
  again="$work/$scenario-$seconds-$seed.again.cap"
  "$wimu" sim --scenario "$scenario" --seconds "$seconds" --seed "$seed" --out "$again" 2>/dev/null
  got=$(sha256sum "$cap" | cut -d' ' -f1)
  if ! cmp -s "$cap" "$again"; then
    echo "FAIL $scenario: two runs with seed $seed differ" >&2
    status=1
  fi
  echo "$scenario $seconds $seed $got" >>"$new"
  if [[ "$mode" != "--update" && "$got" != "$expected" ]]; then
    echo "FAIL $scenario: capture digest $got, committed $expected" >&2
    status=1
  else
    echo "ok   $scenario $seconds s seed $seed $got"
  fi
done <"$digests"
if [[ "$mode" == "--update" ]]; then
  { grep '^#' "$digests"; cat "$new"; } >"$digests.tmp" && mv "$digests.tmp" "$digests"
  echo "updated $digests"
fi
rm -f "$new"
exit $status
