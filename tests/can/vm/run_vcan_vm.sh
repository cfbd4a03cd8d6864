#!/usr/bin/env bash
# tests/can/vm/run_vcan_vm.sh — the CAN driver on a real kernel CAN stack.
#
# Boots Debian's kernel (linux-image-amd64) under qemu-system-x86_64 with
# software emulation, on an initramfs built here from busybox-static, the
# kernel's can, can-raw, can-dev and vcan modules, can-utils' candump, and
# the project's binaries with the shared libraries ldd lists. The guest
# creates vcan0..vcan4, records every bus with `candump -L` (error frames
# included), runs hrp2-vdrives with an EMCY and a bus-off scheduled, and
# can-vm-selftest (the driver through --hal=can:vcan0,...) over them. The
# outputs come back base64 on the second serial port; the host then checks
# the selftest's verdict and the log (can-log-check).
#
# Usage: run_vcan_vm.sh HRP2_VDRIVES CAN_VM_SELFTEST CAN_LOG_CHECK WORKDIR
# Exit 77 (ctest: skipped) only when qemu or a CAN-capable kernel is absent.
set -euo pipefail
VDRIVES=$1 SELFTEST=$2 LOGCHECK=$3 WORK=$4
# 100 Hz in the guest: software emulation on a shared host cannot keep the
# robot's 200 Hz for three processes; the protocol is the same at any rate.
PERIOD_MS=10
IFACES=(vcan0 vcan1 vcan2 vcan3 vcan4)
# Faults at a SYNC count: the EMCY after 2.5 s of SYNCs (1.5 s of tracking
# first), the bus-off after 5 s (after the recovery).
EMCY_JOINT=RARM_JOINT3 EMCY_BUS=3 EMCY_NODE=4 EMCY_CODE=0x2310 EMCY_AT_SYNC=$((2500 / PERIOD_MS))
BUSOFF_BUS=4 BUSOFF_AT_SYNC=$((5000 / PERIOD_MS))

skip() {
  echo "************************************************************************" >&2
  echo "* SKIPPED: the vcan VM test cannot run here: $*" >&2
  echo "* (make deps installs qemu-system-x86, linux-image-amd64, busybox-static, can-utils)" >&2
  echo "************************************************************************" >&2
  exit 77
}

QEMU=$(command -v qemu-system-x86_64 || true)
[ -n "$QEMU" ] || skip "qemu-system-x86_64 not found"
"$QEMU" -version >/dev/null 2>&1 || skip "qemu-system-x86_64 does not start"
KVER=""
for k in $(ls -1 /boot/vmlinuz-* 2>/dev/null | sort -V -r); do
  v=${k#/boot/vmlinuz-}
  if ls /lib/modules/"$v"/kernel/net/can/can.ko* >/dev/null 2>&1; then KVER=$v; break; fi
done
[ -n "$KVER" ] || skip "no /boot/vmlinuz-* with CAN modules in /lib/modules"
BUSYBOX=""
for b in /bin/busybox /usr/bin/busybox; do
  if [ -x "$b" ] && ! ldd "$b" >/dev/null 2>&1; then BUSYBOX=$b; break; fi  # static only
done
[ -n "$BUSYBOX" ] || { echo "FAIL: no static busybox (package busybox-static)" >&2; exit 1; }
CANDUMP=$(command -v candump || true)
[ -n "$CANDUMP" ] || { echo "FAIL: candump not found (package can-utils)" >&2; exit 1; }

rm -rf "$WORK"
mkdir -p "$WORK/root"/{bin,dev,proc,sys,tmp,out,lib/modules}
R=$WORK/root
cp "$BUSYBOX" "$R/bin/busybox"
cp "$CANDUMP" "$VDRIVES" "$SELFTEST" "$R/bin/"

# Modules and what they depend on, dependencies first.
order=()
add_module() {
  local m=$1 dep
  for seen in "${order[@]:-}"; do [ "$seen" = "$m" ] && return; done
  for dep in $(modinfo -k "$KVER" -F depends "$m" | tr ',' ' '); do add_module "$dep"; done
  order+=("$m")
}
for m in can can-raw can-dev vcan; do add_module "$m"; done
: > "$R/modules.order"
for m in "${order[@]}"; do
  f=$(modinfo -k "$KVER" -n "$m")
  case "$f" in
    *.ko) cp "$f" "$R/lib/modules/$m.ko" ;;
    *.ko.xz) xz -dc "$f" > "$R/lib/modules/$m.ko" ;;
    *.ko.zst) zstd -dqc "$f" > "$R/lib/modules/$m.ko" ;;
    *) echo "FAIL: module file $f" >&2; exit 1 ;;
  esac
  echo "$m.ko" >> "$R/modules.order"
done

# Shared libraries of the binaries, at the paths the loader expects.
for bin in "$CANDUMP" "$VDRIVES" "$SELFTEST"; do
  for lib in $(ldd "$bin" | awk '/=>/ {print $3} !/=>/ && $1 ~ /^\// {print $1}'); do
    [ -f "$lib" ] || continue
    mkdir -p "$R$(dirname "$lib")"
    cp -L "$lib" "$R$lib"
  done
done

cat > "$R/init" <<INIT
#!/bin/busybox sh
/bin/busybox --install -s /bin
export PATH=/bin
mount -t proc proc /proc
mount -t sysfs sys /sys
mount -t devtmpfs dev /dev
echo VM-INIT-STARTED
for m in \$(cat /modules.order); do insmod /lib/modules/\$m || echo "VM: insmod \$m failed"; done
for i in ${IFACES[*]}; do ip link add dev \$i type vcan && ip link set \$i up || echo "VM: \$i failed"; done
ip -d link show > /out/links.txt 2>&1
# candump must not drop frames in the SDO bursts of a starved guest: a big
# receive buffer, and -d so any drop still shows (as DROPCOUNT lines).
echo 33554432 > /proc/sys/net/core/rmem_max
candump -d -r 16777216 -L any,0:0,#FFFFFFFF > /out/candump.log 2> /out/candump.err &
CD=\$!
sleep 0.5
/bin/$(basename "$VDRIVES") --fault $EMCY_JOINT:emcy:$EMCY_CODE@$EMCY_AT_SYNC --fault bus$BUSOFF_BUS:bus-off@$BUSOFF_AT_SYNC ${IFACES[*]} > /out/vdrives.log 2>&1 &
VD=\$!
sleep 0.5
/bin/$(basename "$SELFTEST") --period-ms $PERIOD_MS --emcy $EMCY_JOINT:$EMCY_CODE --bus-off $BUSOFF_BUS ${IFACES[*]} > /out/selftest.log 2>&1
echo \$? > /out/selftest.rc
kill \$VD; wait \$VD
sleep 0.5
kill \$CD; wait \$CD
echo VM-TEST-DONE rc=\$(cat /out/selftest.rc)
stty -F /dev/ttyS1 raw 2>/dev/null
(cd /out && tar cf - . | gzip -c | base64) > /dev/ttyS1
echo VM-OUTPUT-SENT
sync
poweroff -f
INIT
chmod +x "$R/init"
(cd "$R" && find . | cpio -o -H newc --quiet | gzip -1) > "$WORK/initrd.gz"
echo "vcan-vm: kernel $KVER, initramfs $(du -h "$WORK/initrd.gz" | cut -f1), modules: ${order[*]}"

# TCG (software emulation): this machine's /dev/kvm does not run guests.
start=$(date +%s)
set +e
timeout 400 "$QEMU" -accel tcg,thread=multi -m 768 -smp 2 -no-reboot -display none -monitor none -net none \
  -kernel "/boot/vmlinuz-$KVER" -initrd "$WORK/initrd.gz" \
  -append "console=ttyS0 quiet panic=-1 rdinit=/init" \
  -serial "file:$WORK/console.log" -serial "file:$WORK/output.b64" > "$WORK/qemu.out" 2>&1
qrc=$?
set -e
echo "vcan-vm: qemu exited $qrc after $(( $(date +%s) - start )) s"
grep -a "VM-\|SELFTEST" "$WORK/console.log" || true
if ! grep -aq VM-INIT-STARTED "$WORK/console.log"; then
  echo "FAIL: the guest never started its init (qemu rc $qrc):" >&2
  tail -30 "$WORK/console.log" "$WORK/qemu.out" >&2
  exit 1
fi
mkdir -p "$WORK/out"
tr -d '\r' < "$WORK/output.b64" | base64 -d | tar xzf - -C "$WORK/out" || { echo "FAIL: no output from the guest" >&2; tail -30 "$WORK/console.log" >&2; exit 1; }
echo "--- hrp2-vdrives (guest)"; cat "$WORK/out/vdrives.log"
echo "--- can-vm-selftest (guest)"; cat "$WORK/out/selftest.log"
echo "--- candump: $(wc -l < "$WORK/out/candump.log") lines recorded"
rc=0
if grep -q DROPCOUNT "$WORK/out/candump.log"; then
  echo "FAIL: candump dropped frames, the log is incomplete:" >&2
  grep DROPCOUNT "$WORK/out/candump.log" | tail -3 >&2
  rc=1
fi
[ "$(cat "$WORK/out/selftest.rc")" = 0 ] || { echo "FAIL: can-vm-selftest failed in the guest" >&2; rc=1; }
# Answers within their period: a timing property of an emulated guest on a
# shared host (89% seen at load 5 on 2 cores), so only a gross failure
# (answers in one period of two) fails the test; every SYNC being answered
# in order is checked at 98%.
"$LOGCHECK" "$WORK/out/candump.log" --period-ms $PERIOD_MS --emcy $EMCY_BUS:$EMCY_NODE:${EMCY_CODE#0x} \
  --bus-off $BUSOFF_BUS --min-in-period 0.5 "${IFACES[@]}" || rc=1
exit $rc
