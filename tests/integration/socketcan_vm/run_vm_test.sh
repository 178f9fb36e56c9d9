#!/usr/bin/env bash
# SocketCAN on a real kernel: boots Debian's amd64 kernel under QEMU with an initramfs holding
# busybox, the CAN modules, can-utils and our binaries, and checks inside it that
#   1. a frame set sent by can-utils' cansend is read correctly by `wimu can-dump vcan0`,
#   2. hostsim's SocketCanBus round-trips 1000 samples and reports missing/down interfaces,
#   3. `wimu can-dump` fails with one line, quickly, for a missing interface, a down
#      interface and a bus without the unit,
#   4. when `wimu sim` has `--can`: `wimu sim --can vcan0` (stairs) received by
#      `wimu can-dump vcan0` gives the samples `wimu decode` gives for the UART capture of the
#      same seed (compared on the host by compare_samples.py).
# Everything it builds goes under --work (the kernel .deb is cached there). Any step that
# cannot be done is a FAILURE with its reason: this test is never skipped.
#
# The binaries put into the VM are optimised and not sanitized (what a user runs; a sanitized
# wimu is 27 MB and starts many times slower under TCG emulation). With --build-release DIR
# the script first configures (preset release) and builds them there, so they are never stale;
# --reference-wimu (default: --wimu) makes the UART reference on the host.
#
# Nothing waits for a fixed delay: each background receiver announces that it listens
# (`wimu can-dump --ready-file`) and the sender starts when the file exists. Every bound inside
# the VM is multiplied by the VM's slowness, measured at boot (10 starts of wimu against a
# native start), and by WIMU_TEST_TIMEOUT_SCALE (default 1), which also scales the bound on
# the whole VM run.
#
# usage: run_vm_test.sh --work DIR --wimu PATH --roundtrip PATH [--reference-wimu PATH]
#                       [--build-release DIR]
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
source_root=$(cd "$here/../../.." && pwd)
work= wimu= roundtrip= reference_wimu= build_release=
while (($#)); do
  case $1 in
    --work) work=$2; shift 2 ;;
    --wimu) wimu=$2; shift 2 ;;
    --roundtrip) roundtrip=$2; shift 2 ;;
    --reference-wimu) reference_wimu=$2; shift 2 ;;
    --build-release) build_release=$2; shift 2 ;;
    *) echo "socketcan_vm: FAILED: unknown argument $1" >&2; exit 2 ;;
  esac
done
started=$(date +%s.%N)
step="checking arguments"
trap 'echo "socketcan_vm: FAILED while ${step} (line ${LINENO})" >&2' ERR
die() { echo "socketcan_vm: FAILED: $*" >&2; exit 1; }

[[ -n $work && -n $wimu && -n $roundtrip ]] ||
  die "usage: --work DIR --wimu PATH --roundtrip PATH [--reference-wimu PATH] [--build-release DIR]"
reference_wimu=${reference_wimu:-$wimu}
scale_text=${WIMU_TEST_TIMEOUT_SCALE:-1}
# The VM's shell has integer arithmetic only: the scale is rounded up to a whole number.
scale=$(awk -v s="$scale_text" 'BEGIN { if (s + 0 > 0 && s + 0 <= 1000) print int(s + 0.999999); else print 0 }')
((scale > 0)) || die "WIMU_TEST_TIMEOUT_SCALE='$scale_text' is not a number in (0, 1000]"
mkdir -p "$work/cache"
work=$(cd "$work" && pwd)

if [[ -n $build_release ]]; then
  step="building the release wimu and socketcan_roundtrip in $build_release"
  build_log="$work/release-build.log"
  {
    if [[ ! -f $build_release/CMakeCache.txt ]]; then
      (cd "$source_root" && cmake --preset release -B "$build_release")
    fi
    cmake --build "$build_release" -j "${WIMU_JOBS:-$(nproc)}" --target wimu socketcan_roundtrip
  } >"$build_log" 2>&1 ||
    die "cannot build the release wimu and socketcan_roundtrip in $build_release (cmake --preset release && cmake --build --preset release --target wimu socketcan_roundtrip): $(grep -m 1 -E 'error|Error' "$build_log" || tail -n 1 "$build_log") (log: $build_log)"
fi
[[ -x $wimu ]] || die "wimu binary '$wimu' not built (cmake --preset release && cmake --build --preset release --target wimu socketcan_roundtrip)"
[[ -x $roundtrip ]] || die "socketcan_roundtrip binary '$roundtrip' not built (cmake --build --preset release --target socketcan_roundtrip)"
[[ -x $reference_wimu ]] || die "reference wimu '$reference_wimu' not built"
for bin in "$wimu" "$roundtrip"; do
  if ldd "$bin" 2>/dev/null | grep -q -E 'lib(asan|ubsan)'; then
    die "$bin is built with sanitizers: the VM needs the release build (preset release)"
  fi
done
for tool in qemu-system-x86_64 apt-get apt-cache dpkg-deb cpio gzip ldd timeout python3 awk; do
  command -v "$tool" >/dev/null || die "'$tool' not found (Debian packages: qemu-system-x86 cpio can-utils busybox-static)"
done
busybox=$(command -v busybox || true)
[[ -n $busybox ]] || die "busybox not found (Debian package busybox-static)"
if ldd "$busybox" >/dev/null 2>&1; then die "$busybox is dynamically linked: install busybox-static"; fi
cansend=$(command -v cansend || true)
candump=$(command -v candump || true)
[[ -n $cansend && -n $candump ]] || die "cansend/candump not found (Debian package can-utils)"

# --- the kernel: version from the linux-image-amd64 metapackage, the -unsigned package ------
step="resolving the kernel version"
image_pkg=$(apt-cache depends linux-image-amd64 2>/dev/null |
            awk '/Depends: linux-image-[0-9]/ {print $2; exit}')
[[ -n $image_pkg ]] || die "cannot resolve linux-image-amd64 (apt-get update?)"
kver=${image_pkg#linux-image-}
unsigned_pkg="${image_pkg}-unsigned"
step="downloading $unsigned_pkg"
deb=$(ls "$work/cache/${unsigned_pkg}"_*.deb 2>/dev/null | head -n 1 || true)
if [[ -z $deb ]]; then
  (cd "$work/cache" && apt-get download "$unsigned_pkg" >/dev/null 2>"$work/cache/download.log") ||
    die "apt-get download $unsigned_pkg failed: $(tail -n 1 "$work/cache/download.log")"
  deb=$(ls "$work/cache/${unsigned_pkg}"_*.deb | head -n 1)
fi
kroot="$work/cache/kernel-$kver"
step="unpacking $deb"
if [[ ! -f $kroot/.unpacked ]]; then
  rm -rf "$kroot"
  dpkg-deb -x "$deb" "$kroot"
  touch "$kroot/.unpacked"
fi
vmlinuz="$kroot/boot/vmlinuz-$kver"
[[ -f $vmlinuz ]] || die "no $vmlinuz in $deb"

# --- the initramfs ----------------------------------------------------------------------------
step="building the initramfs"
root="$work/initramfs"
rm -rf "$root"
mkdir -p "$root"/{bin,sbin,proc,sys,dev,tmp,modules,wimu}
cp "$busybox" "$root/bin/busybox"

for m in can can-dev can-raw vcan; do
  src=$(find "$kroot/lib/modules/$kver/kernel" -name "$m.ko" -o -name "$m.ko.xz" -o -name "$m.ko.zst" | head -n 1)
  [[ -n $src ]] || die "module $m not in $deb"
  case $src in
    *.xz) xz -dc "$src" > "$root/modules/$m.ko" ;;
    *.zst) zstd -q -dc "$src" > "$root/modules/$m.ko" ;;
    *) cp "$src" "$root/modules/$m.ko" ;;
  esac
done

# A dynamically linked program with every library ldd lists and the loader, at their paths.
copy_with_libs() {
  local bin=$1 dest=$2
  cp -L "$bin" "$root/$dest"
  local lib
  for lib in $(ldd "$bin" | awk '$2 == "=>" && $3 ~ /^\// {print $3} $1 ~ /^\// {print $1}'); do
    [[ -e $root$lib ]] && continue
    mkdir -p "$root$(dirname "$lib")"
    cp -L "$lib" "$root$lib"
  done
}
copy_with_libs "$wimu" wimu/wimu
copy_with_libs "$roundtrip" wimu/socketcan_roundtrip
copy_with_libs "$cansend" bin/cansend
copy_with_libs "$candump" bin/candump

# The simulator comparison runs when `wimu sim` offers --can (the application's wiring). Its
# UART reference is made first: its sample count tells can-dump when it has them all, so the
# receiver ends on the last sample instead of on a silence timeout.
sim_args="--scenario stairs --seconds 20 --seed 7"
run_sim=0
sim_samples=0
# (The help is read whole first: grep -q ending the pipe early would make pipefail say no.)
sim_help=$("$wimu" sim --help 2>/dev/null || true)
if grep -q -- '--can' <<<"$sim_help"; then
  run_sim=1
  step="making the UART reference with $reference_wimu"
  "$reference_wimu" sim $sim_args --out "$work/sim_uart.bin"
  "$reference_wimu" decode "$work/sim_uart.bin" --out "$work/sim_uart.csv"
  sim_samples=$(grep -v '^#' "$work/sim_uart.csv" | tail -n +2 | wc -l)
  ((sim_samples > 0)) || die "wimu decode of the UART capture gave no sample"
  step="building the initramfs"
fi

cat > "$root/wimu/test.conf" <<CONF
sim_args="$sim_args"
run_sim=$run_sim
sim_samples=$sim_samples
outside_scale=$scale
CONF

cat > "$root/init" <<'INIT'
#!/bin/busybox sh
/bin/busybox --install -s /bin
export PATH=/bin:/wimu
mount -t proc proc /proc; mount -t sysfs sys /sys; mount -t devtmpfs dev /dev
. /wimu/test.conf
echo  # the BIOS leaves an escape sequence on the current console line: checks start a new one
result=PASS
bad() { echo "VM-CHECK FAIL: $*"; result=FAIL; }

# Centiseconds since boot (busybox date has no %N; /proc/uptime reads e.g. "12.34 40.10").
now_cs() {
  local up rest
  read up rest < /proc/uptime
  echo $(( ${up%.*} * 100 + 1${up#*.} - 100 ))
}

# How slow this VM is (TCG emulation, a loaded host): 10 starts of the release wimu, which
# take a few ms each on an idle native machine, after one start that fills the page cache.
# slowness = the time of one start in units of 10 ms (at least 1), times the scale given from
# outside; the bounds on the waits below are multiples of it.
wimu --help >/dev/null || bad "wimu --help"
t0=$(now_cs)
i=0
while [ $i -lt 10 ]; do wimu --help >/dev/null || bad "wimu --help"; i=$((i + 1)); done
starts_cs=$(( $(now_cs) - t0 ))
slowness=$(( (starts_cs + 9) / 10 ))
[ $slowness -ge 1 ] || slowness=1
slowness=$(( slowness * outside_scale ))
export WIMU_TEST_TIMEOUT_SCALE=$slowness
echo "VM-CHECK slowness: 10 starts of wimu took ${starts_cs}0 ms: bounds x$slowness"

for m in can can-dev can-raw vcan; do insmod /modules/$m.ko || bad "insmod $m"; done
ip link set lo up
ip link add dev vcan0 type vcan && ip link set vcan0 up || bad "vcan0"
ip link add dev vcan1 type vcan || bad "vcan1"   # stays down

# alive PID: the process runs (an ended child stays a zombie until waited for: not alive).
alive() {
  local pid comm state rest
  read pid comm state rest 2>/dev/null < /proc/$1/stat && [ "$state" != Z ]
}

# wait_ready FILE PID LIMIT_S: true once FILE exists (the receiver is listening); false when
# PID ended first or after LIMIT_S seconds. The poll interval only sets how soon the file is
# seen; the ordering comes from the file.
wait_ready() {
  local deadline=$(( $(now_cs) + $3 * 100 ))
  while [ ! -e "$1" ]; do
    alive "$2" || return 1
    [ "$(now_cs)" -lt $deadline ] || return 1
    sleep 0.05
  done
}

# The bounds, which only turn a hang into a failure: a receiver binds within 2 s per unit of
# slowness (200 times the length of one start), a sender's first frame comes within 5 s per
# unit (can-dump --timeout).

# 1. cansend -> wimu can-dump: the frames of the hand-written vector in
# tests/firmware/can/test_can_codec.cpp, after a frame of some other node that can-dump must
# ignore. --count 1 ends it on the sample; the timeout only bounds a failure.
rm -f /tmp/cansend.ready
wimu can-dump vcan0 --count 1 --timeout $((5 * slowness)) --out /tmp/cansend.csv \
  --ready-file /tmp/cansend.ready 2>/tmp/cansend.err &
dump=$!
if wait_ready /tmp/cansend.ready $dump $((2 * slowness)); then
  cansend vcan0 123#DEADBEEF
  cansend vcan0 190#780080FEFF010C0A
  cansend vcan0 290#7800407B00CD8B01
  cansend vcan0 390#787856341285FF00
else
  bad "can-dump ended or did not report listening within $((2 * slowness)) s: $(cat /tmp/cansend.err)"
  kill $dump 2>/dev/null
fi
wait $dump || bad "can-dump after cansend: $(cat /tmp/cansend.err)"
# Flags 3073 include kRelativeNotValid: relative_m (-1.5 m on the wire) is written empty.
grep -qx ',6108397.92,2,,,-12.3,101325,123.250000,,C,3073' /tmp/cansend.csv ||
  bad "cansend frames decoded as: $(tail -n 1 /tmp/cansend.csv)"
echo "VM-CHECK cansend: $(tail -n 1 /tmp/cansend.csv)"
[ "$(cat /tmp/cansend.ready)" = vcan0 ] || bad "ready file holds '$(cat /tmp/cansend.ready)'"

# 2. hostsim SocketCanBus round trip and its errors (its bounds read WIMU_TEST_TIMEOUT_SCALE)
socketcan_roundtrip vcan0 vcan1 || bad "socketcan_roundtrip"

# 3. can-dump errors: one line, non-zero, quick. An interface error must come at once, the
# "no unit" error after the --timeout given; starting and ending may take the time of 20
# starts of wimu as measured above (an error takes about 2), times the scale from outside.
expect_error() {  # expect_error TEXT WAIT_S ARGS...: WAIT_S, the wait the error comes after
  local text=$1 wait_s=$2; shift 2
  local t0=$(now_cs)
  if wimu can-dump "$@" --out /tmp/none.csv 2>/tmp/err.txt; then
    bad "can-dump $* succeeded"
  fi
  local took=$(( $(now_cs) - t0 ))
  local limit=$(( wait_s * 100 + 2 * starts_cs * outside_scale ))
  grep -q "$text" /tmp/err.txt || bad "can-dump $*: '$(cat /tmp/err.txt)'"
  [ "$(wc -l < /tmp/err.txt)" -eq 1 ] || bad "can-dump $*: not one line"
  [ $took -le $limit ] || bad "can-dump $* took ${took}0 ms, more than ${limit}0 ms"
  echo "VM-CHECK error (${took}0 ms): $(cat /tmp/err.txt)"
}
expect_error "no network interface 'nocan0'" 0 nocan0 --timeout 30
expect_error "is down" 0 vcan1 --timeout 30
expect_error "no WIMU unit on vcan0: no frame within 1 s" 1 vcan0 --timeout 1

# 4. wimu sim --can vcan0 -> wimu can-dump vcan0, ended by the sample count of the UART
# reference; the timeout only bounds a failure.
if [ "$run_sim" = 1 ]; then
  rm -f /tmp/simdump.ready
  wimu can-dump vcan0 --count $sim_samples --timeout $((5 * slowness)) --out /tmp/sim_can.csv \
    --ready-file /tmp/simdump.ready 2>/tmp/simdump.err &
  dump=$!
  if wait_ready /tmp/simdump.ready $dump $((2 * slowness)); then
    wimu sim $sim_args --can vcan0 --out /dev/null 2>/tmp/sim.err || bad "wimu sim --can: $(cat /tmp/sim.err)"
  else
    bad "can-dump ended or did not report listening within $((2 * slowness)) s: $(cat /tmp/simdump.err)"
    kill $dump 2>/dev/null
  fi
  wait $dump || bad "can-dump of sim: $(cat /tmp/simdump.err)"
  echo "VM-CHECK sim: $(cat /tmp/simdump.err)"
  echo "==BEGIN sim_can.csv=="
  cat /tmp/sim_can.csv
  echo "==END sim_can.csv=="
fi
echo "WIMU-VM-RESULT: $result"
poweroff -f
INIT
chmod +x "$root/init"
initrd="$work/initrd.gz"
(cd "$root" && find . | cpio -o -H newc --quiet | gzip -1 > "$initrd")

# --- boot -------------------------------------------------------------------------------------
step="booting the VM"
accel=()
if [[ -w /dev/kvm ]]; then accel=(-enable-kvm -cpu host); fi
log="$work/console.log"
vm_limit_s=$((900 * scale))
boot_started=$(date +%s.%N)
timeout "$vm_limit_s" qemu-system-x86_64 "${accel[@]}" -m 512 -nographic -no-reboot \
  -kernel "$vmlinuz" -initrd "$initrd" -append "console=ttyS0 quiet panic=-1" \
  </dev/null >"$log" 2>&1 || echo "socketcan_vm: qemu exit status $? (see $log; 124: not done within $vm_limit_s s)" >&2
boot_ended=$(date +%s.%N)
tr -d '\r' < "$log" > "$log.txt"
grep -E '^(VM-CHECK|ROUNDTRIP)' "$log.txt" || true
grep -q '^WIMU-VM-RESULT: PASS' "$log.txt" ||
  die "the VM did not report PASS (console log: $log.txt)"

if ((run_sim)); then
  step="comparing with wimu decode of the UART capture"
  sed -n '/^==BEGIN sim_can.csv==$/,/^==END sim_can.csv==$/p' "$log.txt" | sed '1d;$d' > "$work/sim_can.csv"
  python3 "$here/compare_samples.py" "$work/sim_can.csv" "$work/sim_uart.csv" ||
    die "CAN and UART samples differ"
else
  echo "socketcan_vm: NOTE: 'wimu sim' has no --can option yet; the sim-over-CAN comparison was not run"
fi
ended=$(date +%s.%N)
awk -v a="$started" -v b="$boot_started" -v c="$boot_ended" -v d="$ended" -v k="$kver" 'BEGIN {
  printf "socketcan_vm: PASS (VM boot to power-off %.1f s, whole test %.1f s, kernel %s)\n", c - b, d - a, k }'
