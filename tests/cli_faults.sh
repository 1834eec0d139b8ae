#!/usr/bin/env bash
# Faults and hostile inputs: a full disk at the final write (run, predict, compare), damaged run
# files and checkpoints, outputs that are inputs or not files, a scene over 64 KiB, Ctrl-C during
# the compaction, in-range scenes that cannot run, and command-line limits. Each must end in one
# line on stderr and exit 2 (or 130 for a stop), leave no output file, and lose nothing that was
# safely written before.
set -u
nlgran=$1
data=$2
disk_full=$3  # LD_PRELOAD library: writes to paths containing $NLGRAN_FULL_PATH fail with ENOSPC
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
py=/usr/bin/python3
say() { echo "$@"; }
# refused: name, expected text, args... (exit 2, one line, no output named by $out)
out=""
refused() {
  local name=$1 expect=$2
  shift 2
  "$nlgran" "$@" >"$work/stdout" 2>"$work/err"
  local rc=$? bad=0
  if [[ $rc -ne 2 ]]; then say "FAIL $name: exit $rc (expected 2): $(cat "$work/err")"; bad=1; fi
  if [[ $(grep -vc '^nlgran: warning' "$work/err") -ne 1 ]]; then say "FAIL $name: not one line:"; cat "$work/err"; bad=1; fi
  if ! grep -q -- "$expect" "$work/err"; then say "FAIL $name: no '$expect' in: $(cat "$work/err")"; bad=1; fi
  if [[ -n $out && -e $out ]]; then say "FAIL $name: output $out left behind"; bad=1; fi
  if ((bad)); then fail=1; else say "ok   $name: $(grep -v '^nlgran: warning' "$work/err")"; fi
}
same_profiles() {  # two run files with identical profiles and MSD
  $py - "$1" "$2" <<'PY'
import sys, h5py, numpy as np
a, b = h5py.File(sys.argv[1], "r"), h5py.File(sys.argv[2], "r")
bad = [f"/{g}/{k}" for g in ("profiles", "msd", "series") for k in a[g]
       if not np.array_equal(a[g][k][()], b[g][k][()], equal_nan=True)]
sys.exit(1 if bad else 0)
PY
}

# a small PS and its unbroken run
sed 's/^duration = .*/duration = 20.0/; s/^warmup = .*/warmup = 2.0/' "$data/ps_resume.toml" >"$work/ps.toml"
"$nlgran" run "$work/ps.toml" -o "$work/ref.h5" --quiet --threads 1 2>/dev/null || { say "FAIL reference run"; exit 1; }

# --- a full disk at the final write: the finished simulation is kept as a checkpoint
out=$work/full.h5
NLGRAN_FULL_PATH=full.h5.tmp LD_PRELOAD=$disk_full refused disk_full_run "No space left on device" \
  run "$work/ps.toml" -o "$out" --quiet --threads 1
if [[ -s $out.checkpoint ]] && grep -q "resume" "$work/err"; then
  if "$nlgran" run "$work/ps.toml" -o "$out" --quiet --resume 2>/dev/null && same_profiles "$work/ref.h5" "$out" &&
     [[ ! -e $out.checkpoint ]]; then
    say "ok   disk_full_run: the kept checkpoint resumes to the run file of the unbroken run"
  else say "FAIL disk_full_run: resuming the kept checkpoint"; fail=1; fi
else say "FAIL disk_full_run: no checkpoint kept"; fail=1; fi
rm -f "$out" "$out.checkpoint"
# run file and checkpoint both fail: one line, no file, no crash
NLGRAN_FULL_PATH=full.h5 LD_PRELOAD=$disk_full refused disk_full_everything "No space left on device" \
  run "$work/ps.toml" -o "$out" --quiet --threads 1
out=$work/pred.h5
NLGRAN_FULL_PATH=pred.h5.tmp LD_PRELOAD=$disk_full refused disk_full_predict "pred.h5: cannot write the HDF5 file (write: No space left" \
  predict "$data/psg_quick.toml" --models local -o "$out" --quiet
out=""
NLGRAN_FULL_PATH=report.json.tmp LD_PRELOAD=$disk_full refused disk_full_compare "No space left on device" \
  compare "$work/ref.h5" --models local -o "$work/report" --quiet

# --- damaged run files: lengths checked against each other, checksums on every dataset
$py - "$work" "$here" <<'PY'
import sys, shutil, h5py, numpy as np
w = sys.argv[1]
sys.path.insert(0, sys.argv[2])
import h5seal
def damaged(name, edit):
    shutil.copy(f"{w}/ref.h5", f"{w}/{name}.h5")
    with h5py.File(f"{w}/{name}.h5", "r+") as f:
        edit(f)
    h5seal.reseal(f"{w}/{name}.h5")  # a consistent file whose content is wrong
def drop(path): return lambda f: f.__delitem__(path)
def replace(path, value):
    def edit(f):
        del f[path]
        f[path] = value
    return edit
damaged("no_err", drop("profiles/mu_err"))
damaged("short_err", replace("profiles/mu_err", np.ones(3)))
damaged("long_t", replace("msd/t", np.arange(1, 200, dtype=float)))
damaged("msd_shape", replace("msd/value", np.ones(7)))
damaged("series_short", replace("series/mu_contact", np.ones(2)))
# one flipped bit in a dataset's stored values (found by its Fletcher32 checksum)
shutil.copy(f"{w}/ref.h5", f"{w}/flipped.h5")
with h5py.File(f"{w}/ref.h5", "r") as f:
    offset = f["profiles/mu"].id.get_offset() if f["profiles/mu"].chunks is None else \
        f["profiles/mu"].id.get_chunk_info(0).byte_offset
    offset += f.userblock_size  # HDF5's addresses start after the user block
with open(f"{w}/flipped.h5", "r+b") as f:
    f.seek(offset + 3)
    b = f.read(1)
    f.seek(offset + 3)
    f.write(bytes([b[0] ^ 0x10]))
# the same flip with its checksum recorded: left to the dataset's Fletcher32
shutil.copy(f"{w}/flipped.h5", f"{w}/flipped_sealed.h5")
h5seal.reseal(f"{w}/flipped_sealed.h5")
PY
out=$work/p.h5
refused missing_err "missing dataset /profiles/mu_err" predict "$work/ps.toml" --from "$work/no_err.h5" -o "$out"
refused short_err "/profiles/mu_err has 3 values" predict "$work/ps.toml" --from "$work/short_err.h5" -o "$out"
refused long_msd_t "/msd/value" predict "$work/ps.toml" --from "$work/long_t.h5" -o "$out"
refused msd_shape "/msd/value" predict "$work/ps.toml" --from "$work/msd_shape.h5" -o "$out"
refused series_short "/series/mu_contact has 2 values" predict "$work/ps.toml" --from "$work/series_short.h5" -o "$out"
refused flipped_bit "checksum does not match" predict "$work/ps.toml" --from "$work/flipped.h5" -o "$out"
refused flipped_bit_sealed "cannot read dataset mu" predict "$work/ps.toml" --from "$work/flipped_sealed.h5" -o "$out"
out=$work/cmp
refused compare_no_err "missing dataset /profiles/mu_err" compare "$work/no_err.h5" -o "$out"

# --- damaged checkpoints: CRC-32 over the whole state, every index checked
# (stopped about 0.8 s in: 4000 t_i keep it running well past that on a fast core, where 400 t_i took
# 1.5 s; the damaged copies are all refused, none runs on)
sed 's/^duration = .*/duration = 4000.0/; s/^warmup = .*/warmup = 2.0/' "$data/ps_resume.toml" >"$work/long.toml"
"$nlgran" run "$work/long.toml" -o "$work/long.h5" --quiet --threads 1 2>/dev/null &
pid=$!
for _ in $(seq 100); do [[ -s $work/long.h5.checkpoint ]] && break; sleep 0.1; done
sleep 0.5
kill -INT $pid
wait $pid
cp "$work/long.h5.checkpoint" "$work/good.checkpoint"
$py - "$work" <<'PY'
import sys, zlib, struct
w = sys.argv[1]
good = open(f"{w}/good.checkpoint", "rb").read()
def save(name, data): open(f"{w}/{name}.h5.checkpoint", "wb").write(data)
def fixed(body): return body + zlib.crc32(body).to_bytes(4, "little")
flip = bytearray(good); flip[len(flip) // 2] ^= 1; save("flip", bytes(flip))
save("short", good[: len(good) // 3])
# the thread count in the header (after the format and scene strings), CRC recomputed
pos = 0
for _ in range(3):
    n = struct.unpack_from("<Q", good, pos)[0]; pos += 8 + n
forged = bytearray(good[:-4]); struct.pack_into("<q", forged, pos, 64); save("threads", fixed(bytes(forged)))
# a neighbour index out of range (the list's partner array), CRC recomputed
body = bytearray(good[:-4])
tag = b"neighbor_list"
at = body.find(tag) + len(tag)
at += 8                                     # immobile_begin
rows = struct.unpack_from("<Q", body, at)[0]; at += 8 + 4 * rows
pairs = struct.unpack_from("<Q", body, at)[0]; at += 8
struct.pack_into("<I", body, at, 4000000000)
save("partner", fixed(bytes(body)))
PY
for name in flip short threads partner; do
  cp "$work/$name.h5.checkpoint" "$work/c-$name.h5.checkpoint"
  out=$work/c-$name.h5
  case $name in flip) expect="CRC-32";; short) expect="CRC-32";; threads) expect="64 threads";; partner) expect="neighbour index";; esac
  refused "checkpoint_$name" "$expect" run "$work/long.toml" -o "$out" --resume --quiet
done

# --- outputs that must not be written
out=""
refused output_is_input "is also an input" run "$work/ps.toml" -o "$work/ps.toml"
refused predict_output_is_input "is also an input" predict "$work/ps.toml" --from "$work/ref.h5" -o "$work/ref.h5"
refused fit_output_is_input "is also an input" fit-local "$work/ref.h5" -o "$work/ref.h5"
mkfifo "$work/fifo"
refused output_fifo "not a regular file" run "$work/ps.toml" -o "$work/fifo"
refused output_empty "path is empty" run "$work/ps.toml" -o ""
mkdir "$work/dir"
refused output_directory "is a directory" run "$work/ps.toml" -o "$work/dir"
refused output_no_directory "does not exist" run "$work/ps.toml" -o "$work/nowhere/r.h5"
[[ -e $work/ref.h5 && -p $work/fifo && -d $work/dir ]] || { say "FAIL an input or a refused output was touched"; fail=1; }

# --- a scene over 64 KiB is stored whole
{ cat "$work/ps.toml"; for i in $(seq 1200); do echo "# a long comment line $i ...................................................."; done; } >"$work/big.toml"
sed -i 's/^duration = .*/duration = 2.0/' "$work/big.toml"
if "$nlgran" run "$work/big.toml" -o "$work/big.h5" --quiet --threads 1 2>/dev/null &&
   $py -c "import sys,h5py; t=h5py.File(sys.argv[1]).attrs['scene']; sys.exit(0 if len(t)==len(open(sys.argv[2],'rb').read()) else 1)" \
      "$work/big.h5" "$work/big.toml"; then
  say "ok   big_scene: $(wc -c <"$work/big.toml") bytes of scene stored whole"
else say "FAIL big_scene"; fail=1; fi

# --- Ctrl-C during the compaction of stiff grains stops within a second
sed 's/^\[run\]/[grains]\nstiffness = 1e8\n[run]/' "$work/ps.toml" >"$work/stiff.toml"
"$nlgran" run "$work/stiff.toml" -o "$work/stiff.h5" --quiet --threads 1 2>"$work/err" &
pid=$!
sleep 1.5
kill -INT $pid
start=$(date +%s.%N)
wait $pid
rc=$?
took=$(echo "$(date +%s.%N) - $start" | bc)
if [[ $rc -eq 130 ]] && (($(echo "$took < 1.0" | bc))); then
  say "ok   stop_in_compaction: exit 130 after ${took} s: $(cat "$work/err")"
else say "FAIL stop_in_compaction: exit $rc after $took s: $(cat "$work/err")"; fail=1; fi

# --- in-range values that cannot be simulated: refused up front naming their keys
scene_with() {  # file, sed expression applied to ps.toml
  sed "$2" "$work/ps.toml" >"$work/$1.toml"
}
out=$work/x.h5
# (a 5 x 5 d box was refused here while its packing jammed; a jammed placement is now drawn
# again and it packs: the refusal of a packing that cannot be made is packing_084's)
scene_with dense 's/^\[box\]/[box]\npacking_fraction = 0.84/'
refused packing_084 "box.packing_fraction = 0.84" run "$work/dense.toml" -o "$out" --quiet
scene_with loose 's/^\[box\]/[box]\npacking_fraction = 0.1/'
refused ps_packing_01 "box.height" run "$work/loose.toml" -o "$out" --quiet
scene_with e 's/^\[box\]/[grains]\nrestitution = 0.001\n[box]/'
refused restitution "grains.restitution" run "$work/e.toml" -o "$out" --quiet
scene_with dt 's/^\[run\]/[run]\ndt_fraction = 1e-300/'
refused dt_overflow "run.dt_fraction" run "$work/dt.toml" -o "$out" --quiet
scene_with huge 's/^height = .*/height = 1e5/; s/^length = .*/length = 1e5/'
refused huge_box "box.length" run "$work/huge.toml" -o "$out" --quiet
scene_with strips 's/^height = .*/height = 2000.0/; s/^\[measure\]/[measure]\nbin_width = 0.05/'
refused too_many_strips "measure.bin_width" run "$work/strips.toml" -o "$out" --quiet

# --- fit-local and command-line limits
$py - "$work" "$here" <<'PY'
import sys, shutil, h5py, numpy as np
w = sys.argv[1]
sys.path.insert(0, sys.argv[2])
import h5seal
shutil.copy(f"{w}/ref.h5", f"{w}/nan.h5")
with h5py.File(f"{w}/nan.h5", "r+") as f:
    del f["bulk/mu"]
    f["bulk/mu"] = np.nan
h5seal.reseal(f"{w}/nan.h5")
PY
out=""
refused fit_nan "not a finite value" fit-local "$work/nan.h5" "$work/ref.h5"
refused fit_twice "listed twice" fit-local "$work/ref.h5" "$work/ref.h5"
out=$work/x.h5
refused threads_beyond_hardware "not in range 1 to $(nproc)" run "$work/ps.toml" -o "$out" --threads 1000
out=$work/p.h5
refused grid_huge "not in range 2 to 100000" predict "$data/psg_quick.toml" --grid 10000000 -o "$out"
refused transient_huge "--transient 1e+308 is out of range" predict "$data/psg_quick.toml" --transient 1e308 -o "$out"
refused transient_nan "out of range" predict "$data/psg_quick.toml" --transient nan -o "$out"
refused models_twice "listed twice" predict "$data/psg_quick.toml" --models local,local -o "$out"
exit $fail
