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
# usage: run_vm_test.sh --work DIR --wimu PATH --roundtrip PATH [--keep]
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
work= wimu= roundtrip=
while (($#)); do
  case $1 in
    --work) work=$2; shift 2 ;;
    --wimu) wimu=$2; shift 2 ;;
    --roundtrip) roundtrip=$2; shift 2 ;;
    *) echo "socketcan_vm: FAILED: unknown argument $1" >&2; exit 2 ;;
  esac
done
started=$(date +%s.%N)
step="checking arguments"
trap 'echo "socketcan_vm: FAILED while ${step} (line ${LINENO})" >&2' ERR
die() { echo "socketcan_vm: FAILED: $*" >&2; exit 1; }

[[ -n $work && -n $wimu && -n $roundtrip ]] || die "usage: --work DIR --wimu PATH --roundtrip PATH"
[[ -x $wimu ]] || die "wimu binary '$wimu' not built"
[[ -x $roundtrip ]] || die "socketcan_roundtrip binary '$roundtrip' not built"
for tool in qemu-system-x86_64 apt-get apt-cache dpkg-deb cpio gzip ldd timeout python3; do
  command -v "$tool" >/dev/null || die "'$tool' not found (Debian packages: qemu-system-x86 cpio can-utils busybox-static)"
done
busybox=$(command -v busybox || true)
[[ -n $busybox ]] || die "busybox not found (Debian package busybox-static)"
if ldd "$busybox" >/dev/null 2>&1; then die "$busybox is dynamically linked: install busybox-static"; fi
cansend=$(command -v cansend || true)
candump=$(command -v candump || true)
[[ -n $cansend && -n $candump ]] || die "cansend/candump not found (Debian package can-utils)"

mkdir -p "$work/cache"
work=$(cd "$work" && pwd)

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

# The simulator comparison runs when `wimu sim` offers --can (the application's wiring).
sim_args="--scenario stairs --seconds 20 --seed 7"
run_sim=0
if "$wimu" sim --help 2>/dev/null | grep -q -- '--can'; then run_sim=1; fi

cat > "$root/init" <<INIT
#!/bin/busybox sh
/bin/busybox --install -s /bin
export PATH=/bin:/wimu
export ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 UBSAN_OPTIONS=halt_on_error=1
mount -t proc proc /proc; mount -t sysfs sys /sys; mount -t devtmpfs dev /dev
result=PASS
bad() { echo "VM-CHECK FAIL: \$*"; result=FAIL; }
for m in can can-dev can-raw vcan; do insmod /modules/\$m.ko || bad "insmod \$m"; done
ip link set lo up
ip link add dev vcan0 type vcan && ip link set vcan0 up || bad "vcan0"
ip link add dev vcan1 type vcan || bad "vcan1"   # stays down

# 1. cansend -> wimu can-dump
wimu can-dump vcan0 --count 1 --timeout 10 --out /tmp/cansend.csv 2>/tmp/cansend.err &
dump=\$!
sleep 1
INIT
# The frames of the hand-written vector in tests/firmware/can/test_can_codec.cpp, after a
# frame of some other node that can-dump must ignore.
cat >> "$root/init" <<'INIT'
cansend vcan0 123#DEADBEEF
cansend vcan0 190#780080FEFF010C0A
cansend vcan0 290#7800407B00CD8B01
cansend vcan0 390#787856341285FF00
wait $dump || bad "can-dump after cansend: $(cat /tmp/cansend.err)"
# Flags 3073 include kRelativeNotValid: relative_m (-1.5 m on the wire) is written empty.
grep -qx ',6108397.92,2,,,-12.3,101325,123.250000,,C,3073' /tmp/cansend.csv ||
  bad "cansend frames decoded as: $(tail -n 1 /tmp/cansend.csv)"
echo "VM-CHECK cansend: $(tail -n 1 /tmp/cansend.csv)"

# 2. hostsim SocketCanBus round trip and its errors
socketcan_roundtrip vcan0 vcan1 || bad "socketcan_roundtrip"

# 3. can-dump errors: one line, non-zero, quick
expect_error() {  # expect_error TEXT ARGS...
  local text=$1; shift
  local t0=$(date +%s)
  if wimu can-dump "$@" --out /tmp/none.csv 2>/tmp/err.txt; then bad "can-dump $* succeeded"; fi
  local t1=$(date +%s)
  grep -q "$text" /tmp/err.txt || bad "can-dump $*: '$(cat /tmp/err.txt)'"
  [ "$(wc -l < /tmp/err.txt)" -eq 1 ] || bad "can-dump $*: not one line"
  [ $((t1 - t0)) -le 4 ] || bad "can-dump $* took $((t1 - t0)) s"
  echo "VM-CHECK error: $(cat /tmp/err.txt)"
}
expect_error "no network interface 'nocan0'" nocan0
expect_error "is down" vcan1
expect_error "no WIMU unit on vcan0" vcan0 --timeout 1
INIT
if ((run_sim)); then
  cat >> "$root/init" <<INIT
# 4. wimu sim --can vcan0 -> wimu can-dump vcan0
wimu can-dump vcan0 --timeout 5 --out /tmp/sim_can.csv 2>/tmp/simdump.err &
dump=\$!
sleep 1
wimu sim $sim_args --can vcan0 --out /dev/null 2>/tmp/sim.err || bad "wimu sim --can: \$(cat /tmp/sim.err)"
wait \$dump || bad "can-dump of sim: \$(cat /tmp/simdump.err)"
echo "VM-CHECK sim: \$(cat /tmp/simdump.err)"
echo "==BEGIN sim_can.csv=="
cat /tmp/sim_can.csv
echo "==END sim_can.csv=="
INIT
fi
cat >> "$root/init" <<'INIT'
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
boot_started=$(date +%s.%N)
timeout 300 qemu-system-x86_64 "${accel[@]}" -m 512 -nographic -no-reboot \
  -kernel "$vmlinuz" -initrd "$initrd" -append "console=ttyS0 quiet panic=-1" \
  </dev/null >"$log" 2>&1 || echo "socketcan_vm: qemu exit status $? (see $log)" >&2
boot_ended=$(date +%s.%N)
tr -d '\r' < "$log" > "$log.txt"
grep -E '^(VM-CHECK|ROUNDTRIP)' "$log.txt" || true
grep -q '^WIMU-VM-RESULT: PASS' "$log.txt" ||
  die "the VM did not report PASS (console log: $log.txt)"

if ((run_sim)); then
  step="comparing with wimu decode of the UART capture"
  sed -n '/^==BEGIN sim_can.csv==$/,/^==END sim_can.csv==$/p' "$log.txt" | sed '1d;$d' > "$work/sim_can.csv"
  "$wimu" sim $sim_args --out "$work/sim_uart.bin"
  "$wimu" decode "$work/sim_uart.bin" --out "$work/sim_uart.csv"
  python3 "$here/compare_samples.py" "$work/sim_can.csv" "$work/sim_uart.csv" ||
    die "CAN and UART samples differ"
else
  echo "socketcan_vm: NOTE: 'wimu sim' has no --can option yet; the sim-over-CAN comparison was not run"
fi
ended=$(date +%s.%N)
awk -v a="$started" -v b="$boot_started" -v c="$boot_ended" -v d="$ended" -v k="$kver" 'BEGIN {
  printf "socketcan_vm: PASS (VM boot to power-off %.1f s, whole test %.1f s, kernel %s)\n", c - b, d - a, k }'
