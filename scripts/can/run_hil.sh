#!/usr/bin/env bash
# CAN hardware-in-the-loop harness (docs/can-wiring.md "The harness").
#
# Runs a test suite (tests/can/suite_<name>.sh) against virtual CAN interfaces vcan0..vcan4:
#   - natively, inside a private network namespace, when this kernel has CAN (vcan can be created);
#   - otherwise in a qemu guest: a stock Debian kernel (apt-get download linux-image-<version>-amd64, unpacked
#     with dpkg -x, never installed; cached under <build>/can-kernel/) booted under qemu-system-x86_64 (TCG)
#     with a busybox initramfs that loads can, can-raw, can-dev and vcan, creates the interfaces and runs the
#     suite; results come back over the guest's second serial port and qemu's isa-debug-exit device.
# It FAILS (exit 1, with the reason) whenever it cannot run the suite: there is no silent skip.
#
#   scripts/can/run_hil.sh --build-dir build --suite drivers [--mode auto|native|qemu] [--timeout 300]
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build_dir="$root/build"
suite="drivers"
mode="auto"
timeout_s=300
memory_mb=1024

die() {
  echo "run_hil: FAILED: $*" >&2
  exit 1
}

while [ $# -gt 0 ]; do
  case "$1" in
    --build-dir) build_dir="$(cd "$2" && pwd)"; shift 2 ;;
    --suite) suite="$2"; shift 2 ;;
    --mode) mode="$2"; shift 2 ;;
    --timeout) timeout_s="$2"; shift 2 ;;
    --timeout-s) die "--timeout-s was renamed --timeout" ;;
    -h|--help) sed -n '2,15p' "${BASH_SOURCE[0]}"; exit 0 ;;
    *) die "unknown argument $1" ;;
  esac
done

suite_script="$root/tests/can/suite_${suite}.sh"
[ -f "$suite_script" ] || die "no suite script $suite_script"
bin_dir="$build_dir/bin"
[ -d "$bin_dir" ] || die "no build at $build_dir (bin/ missing): build first"
work="$build_dir/can-hil/$suite"
rm -rf "$work"
mkdir -p "$work"

# Binaries the suites use; each suite lists its own (first comment line "# needs: a b c").
needs="$(sed -n 's/^# needs: //p' "$suite_script" | head -1)"
for b in $needs; do
  [ -x "$bin_dir/$b" ] || die "suite $suite needs $bin_dir/$b, which is not built"
done
for tool in cansend candump; do
  command -v "$tool" >/dev/null || die "$tool not found (Debian package can-utils, scripts/install_deps.sh)"
done

# Checks a result file: the plan line, one PASS line per planned case, SUITE-DONE 0.
check_results() {
  local results="$1"
  [ -s "$results" ] || die "suite $suite produced no results (see $work/console.log)"
  echo "---- results of suite $suite ----"
  cat "$results"
  echo "---------------------------------"
  local planned passed failed
  planned="$(sed -n 's/^SUITE-PLAN \([0-9]*\).*/\1/p' "$results" | tail -1)"
  passed="$(grep -c '^CASE .* PASS' "$results" || true)"
  failed="$(grep -c '^CASE .* FAIL' "$results" || true)"
  [ -n "$planned" ] || die "suite $suite never announced its plan"
  grep -q '^SUITE-DONE' "$results" || die "suite $suite did not finish ($passed of $planned passed so far)"
  [ "$failed" -eq 0 ] || die "suite $suite: $failed case(s) failed"
  [ "$passed" -eq "$planned" ] || die "suite $suite: $passed of $planned planned cases passed"
  echo "run_hil: suite $suite: all $passed cases passed ($run_mode)"
}

# ---------------------------------------------------------------------------------------------------------
# Native: this kernel has CAN. Everything happens in a private network namespace.
native_possible() {
  command -v unshare >/dev/null || return 1
  modprobe -q vcan 2>/dev/null || true
  unshare -n sh -c 'ip link add dev vcan_probe type vcan' >/dev/null 2>&1
}

run_native() {
  run_mode="native"
  echo "run_hil: this kernel has CAN: running suite $suite natively in a network namespace"
  local results="$work/results.log"
  unshare -n bash -c '
    set -e
    ip link set lo up
    for i in 0 1 2 3 4; do ip link add dev vcan$i type vcan; ip link set vcan$i up; done
    JUMP_BIN="$1" JUMP_RESULTS="$2" JUMP_WORK="$3" sh "$4"
  ' run_hil "$bin_dir" "$results" "$work" "$suite_script" 2>&1 | tee "$work/console.log" || true
  check_results "$results"
}

# ---------------------------------------------------------------------------------------------------------
# qemu: fetch (once) and unpack a stock Debian kernel with CAN modules.
kernel_cache="$build_dir/can-kernel"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"

fetch_kernel() {
  mkdir -p "$kernel_cache"
  local ready
  ready="$(ls -d "$kernel_cache"/*/READY 2>/dev/null | head -1 || true)"
  if [ -n "$ready" ]; then
    kernel_dir="$(dirname "$ready")"
    echo "run_hil: cached kernel $(basename "$kernel_dir")"
    return
  fi
  command -v apt-get >/dev/null || die "apt-get not found: cannot fetch a CAN-capable kernel"
  local pkg attempt
  # Stale or empty package lists: resolve again after apt-get update (old kernel versions leave the mirror).
  for attempt in 1 2; do
    pkg="$(apt-cache depends linux-image-amd64 2>/dev/null | awk '/Depends: linux-image-[0-9]/{print $2; exit}' || true)"
    if [ -n "$pkg" ]; then
      case "$pkg" in *cloud*) die "linux-image-amd64 resolved to $pkg, a cloud kernel without CAN" ;; esac
      kernel_dir="$kernel_cache/$pkg"
      rm -rf "$kernel_dir"
      mkdir -p "$kernel_dir"
      echo "run_hil: downloading $pkg (once; cached in $kernel_cache)"
      if (cd "$kernel_dir" && apt-get download "$pkg" >download.log 2>&1); then break; fi
      echo "run_hil: apt-get download $pkg failed ($kernel_dir/download.log)"
    fi
    [ "$attempt" -eq 1 ] || die "cannot download a CAN-capable kernel package (linux-image-amd64 -> '${pkg:-nothing}')"
    echo "run_hil: apt-get update"
    $SUDO apt-get update -q >"$kernel_cache/apt-update.log" 2>&1 || die "apt-get update failed ($kernel_cache/apt-update.log)"
  done
  local deb
  deb="$(ls "$kernel_dir"/*.deb | head -1)"
  dpkg -x "$deb" "$kernel_dir/root" || die "dpkg -x $deb failed"
  rm -f "$deb"
  extract_vmlinux "$kernel_dir"
  touch "$kernel_dir/READY"
}

# The uncompressed ELF boots through the PVH entry (about twice as fast as the bzImage under TCG).
extract_vmlinux() {
  local dir="$1" vmlinuz off
  vmlinuz="$(ls "$dir"/root/boot/vmlinuz-* | head -1)"
  [ -f "$vmlinuz" ] || die "no vmlinuz in the kernel package"
  for magic in $'\xfd7zXZ' $'\x28\xb5\x2f\xfd' $'\x1f\x8b\x08'; do
    for off in $(LC_ALL=C grep -obUa "$magic" "$vmlinuz" 2>/dev/null | cut -d: -f1 | head -3); do
      case "$magic" in
        $'\xfd7zXZ') tail -c +$((off + 1)) "$vmlinuz" | xz -dc --single-stream >"$dir/vmlinux" 2>/dev/null || true ;;
        $'\x28\xb5\x2f\xfd') tail -c +$((off + 1)) "$vmlinuz" | zstd -dcq >"$dir/vmlinux" 2>/dev/null || true ;;
        *) tail -c +$((off + 1)) "$vmlinuz" | gzip -dc >"$dir/vmlinux" 2>/dev/null || true ;;
      esac
      if [ -s "$dir/vmlinux" ] && head -c 4 "$dir/vmlinux" | grep -q 'ELF'; then
        echo "run_hil: extracted the uncompressed kernel (PVH boot)"
        return
      fi
    done
  done
  rm -f "$dir/vmlinux"
  echo "run_hil: could not extract vmlinux; booting the bzImage"
}

# Copies an ELF and every shared library it needs to the same paths under $1.
copy_with_libs() {
  local dest="$1" elf="$2" lib
  mkdir -p "$dest$(dirname "$elf")"
  cp -L "$elf" "$dest$elf"
  for lib in $(ldd "$elf" 2>/dev/null | awk '/=> \//{print $3} /^\t\/[^ ]*ld-linux/{print $1}'); do
    if [ ! -e "$dest$lib" ]; then
      mkdir -p "$dest$(dirname "$lib")"
      cp -L "$lib" "$dest$lib"
    fi
  done
}

# Finds a module file by name in the unpacked tree (names use - and _ interchangeably).
module_file() {
  local name="$1" alt
  alt="$(echo "$name" | tr '_-' '-_')"
  find "$kernel_dir/root/lib/modules" \( -name "$name.ko*" -o -name "$alt.ko*" \) | head -1
}

# Adds a module and its dependencies (depends= in its modinfo) in load order to the initramfs.
declare -A module_added=()
module_order=()
add_module() {
  local name="$1" file deps dep tmp
  [ -n "${module_added[$name]:-}" ] && return
  file="$(module_file "$name")"
  [ -n "$file" ] || die "kernel module $name not in $(basename "$kernel_dir")"
  tmp="$work/modules/$name.ko"
  mkdir -p "$work/modules"
  case "$file" in
    *.ko.xz) xz -dc "$file" >"$tmp" ;;
    *.ko.zst) zstd -dcq "$file" >"$tmp" ;;
    *.ko.gz) gzip -dc "$file" >"$tmp" ;;
    *) cp "$file" "$tmp" ;;
  esac
  deps="$(LC_ALL=C grep -a -o 'depends=[A-Za-z0-9_,-]*' "$tmp" | head -1 | cut -d= -f2 | tr ',' ' ' || true)"
  module_added[$name]=1
  for dep in $deps; do add_module "$dep"; done
  module_order+=("$name")
}

build_initramfs() {
  local ir="$work/initramfs" b
  rm -rf "$ir"
  mkdir -p "$ir"/{bin,dev,proc,sys,tmp,etc,lib/modules}
  local busybox
  busybox="$(command -v busybox || true)"
  [ -n "$busybox" ] || die "busybox not found (Debian package busybox-static)"
  case "$(ldd "$busybox" 2>&1 || true)" in
    *"not a dynamic"*) ;;
    *) die "$busybox is not statically linked (Debian package busybox-static)" ;;
  esac
  cp "$busybox" "$ir/bin/busybox"
  for m in can can-raw can-dev vcan; do add_module "$m"; done
  for m in "${module_order[@]}"; do cp "$work/modules/$m.ko" "$ir/lib/modules/"; done
  printf '%s\n' "${module_order[@]}" >"$ir/lib/modules/order"
  copy_with_libs "$ir" "$(command -v ip)"
  copy_with_libs "$ir" "$(command -v cansend)"
  copy_with_libs "$ir" "$(command -v candump)"
  for b in $needs; do copy_with_libs "$ir" "$bin_dir/$b"; done
  # Sources the suites read, at their absolute paths (the source tree's config/ is the build's default of
  # jump::configDir(), common/include/jump/config_dir.h).
  mkdir -p "$ir$root/tests/can" "$ir$root/scripts/can"
  cp -r "$root/config" "$ir$root/config"
  cp "$root"/tests/can/*.sh "$ir$root/tests/can/"
  for extra in $(sed -n 's/^# data: //p' "$suite_script" | head -1); do
    [ -e "$root/$extra" ] || die "suite $suite needs $root/$extra"
    mkdir -p "$ir$(dirname "$root/$extra")"
    cp -r "$root/$extra" "$ir$root/$extra"
  done
  sed -e "s|@BIN@|$bin_dir|g" -e "s|@SUITE@|$suite_script|g" "$root/scripts/can/guest_init.sh" >"$ir/init"
  chmod +x "$ir/init"
  (cd "$ir" && find . | cpio -o -H newc --quiet >"$work/initramfs.cpio") || die "cpio failed"
  echo "run_hil: initramfs $(du -h "$work/initramfs.cpio" | cut -f1) (modules: ${module_order[*]})"
}

run_qemu() {
  run_mode="qemu guest, TCG"
  command -v qemu-system-x86_64 >/dev/null || die "qemu-system-x86_64 not found (Debian package qemu-system-x86)"
  command -v cpio >/dev/null || die "cpio not found"
  fetch_kernel
  build_initramfs
  local kernel="$kernel_dir/vmlinux"
  [ -f "$kernel" ] || kernel="$(ls "$kernel_dir"/root/boot/vmlinuz-* | head -1)"
  local results="$work/results.log"
  : >"$results"
  echo "run_hil: booting $(basename "$kernel_dir") under qemu (TCG) for suite $suite (timeout ${timeout_s}s)"
  local start rc=0
  start=$(date +%s)
  timeout --kill-after=10 "$timeout_s" qemu-system-x86_64 \
    -machine q35 -accel tcg -cpu max -m "$memory_mb" -smp 1 \
    -nographic -no-reboot -monitor none \
    -kernel "$kernel" -initrd "$work/initramfs.cpio" \
    -append "console=ttyS0 quiet loglevel=3 panic=-1" \
    -serial "file:$work/console.log" -serial "file:$results" \
    -device isa-debug-exit,iobase=0xf4,iosize=0x04 || rc=$?
  echo "run_hil: guest ran $(( $(date +%s) - start )) s, qemu exit code $rc"
  if [ "$rc" -eq 124 ] || [ "$rc" -eq 137 ]; then
    tail -20 "$work/console.log" >&2 || true
    die "qemu timed out after ${timeout_s}s"
  fi
  # isa-debug-exit: the guest writes 0 (all passed) or 1, qemu exits with (value << 1) | 1.
  if [ "$rc" -ne 1 ] && [ "$rc" -ne 3 ]; then
    tail -30 "$work/console.log" >&2 || true
    die "the guest did not exit through isa-debug-exit (qemu exit code $rc; console: $work/console.log)"
  fi
  grep -v '^$' "$work/console.log" | tail -40 | sed 's/^/guest| /'
  check_results "$results"
  [ "$rc" -eq 1 ] || die "guest reported failure"
}

run_mode=""
case "$mode" in
  native) native_possible || die "--mode native but this kernel cannot create vcan interfaces"; run_native ;;
  qemu) run_qemu ;;
  auto) if native_possible; then run_native; else run_qemu; fi ;;
  *) die "--mode must be auto, native or qemu" ;;
esac
