#!/usr/bin/env bash
# make-fixtures.sh WIMU: (re)generates the recorded static traces of this folder, once, on
# purpose. Each is 10 minutes of the simulated unit lying still (`wimu sim --scenario static`),
# decoded and cut down to a raw CSV (calibration comment + t_s,oss,ut,up): the project's
# "recorded static traces" for the pipeline, replay and identification tests.
set -euo pipefail
wimu=$1
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for spec in "0 11" "1 12" "2 13"; do
  read -r oss seed <<<"$spec"
  name="static-oss$oss-seed$seed-600s.raw.csv"
  "$wimu" sim --scenario static --seconds 600 --seed "$seed" --oss "$oss" --out "$tmp/s.cap"
  "$wimu" decode "$tmp/s.cap" --out "$tmp/s.csv"
  {
    echo "# recorded static trace: wimu sim --scenario static --seconds 600 --seed $seed --oss $oss"
    awk -F, '
      /^#/ { print; next }
      !header { for (i = 1; i <= NF; i++) col[$i] = i; header = 1; print "t_s,oss,ut,up"; next }
      { print $col["t_s"] "," $col["oss"] "," $col["ut"] "," $col["up"] }' "$tmp/s.csv"
  } >"$here/$name"
  echo "wrote $name"
done
