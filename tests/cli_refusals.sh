#!/usr/bin/env bash
# Bad input to `nlgran run`, `fit-local` and `predict` gives one line on stderr, a non-zero exit,
# and no output file.
set -u
nlgran=$1
data=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
check() {  # name, expected text, args...
  local name=$1 expect=$2
  shift 2
  "$nlgran" "$@" >"$work/out" 2>"$work/err"
  local rc=$? lines bad=0
  lines=$(wc -l <"$work/err")
  if [[ $rc -eq 0 ]]; then echo "FAIL $name: exit 0"; bad=1; fi
  if [[ $lines -ne 1 ]]; then echo "FAIL $name: $lines lines on stderr"; cat "$work/err"; bad=1; fi
  if ! grep -q -- "$expect" "$work/err"; then echo "FAIL $name: no '$expect' in: $(cat "$work/err")"; bad=1; fi
  if ls "$work"/*.h5* >/dev/null 2>&1; then echo "FAIL $name: output file left behind"; bad=1; fi
  if ((bad)); then fail=1; else echo "ok   $name: $(cat "$work/err")"; fi
}
check misspelt "did you mean 'friction'" run "$data/misspelt.toml" -o "$work/run.h5" --quiet
check range "out of range" run "$data/dt_too_large.toml" -o "$work/run.h5" --quiet
check walled_missing "drive.wall_velocity" run "$data/psg_no_velocity.toml" -o "$work/run.h5" --quiet
check broken "invalid TOML" run "$data/broken.toml" -o "$work/run.h5" --quiet
check missing_file "File does not exist" run "$data/does_not_exist.toml" -o "$work/run.h5"
check bad_threads "not in range 1 to" run "$data/misspelt.toml" -o "$work/run.h5" --threads 0
# With OpenMP's thread binding on (OMP_PROC_BIND, common on clusters) every CPU of the process is
# still there for --threads (libgomp binds the first thread to one place before main; nlgran once
# re-executed itself keeping only that place's CPUs, and --threads allowed 1).
cpus=$(nproc)
for env in OMP_PROC_BIND=true OMP_PROC_BIND=close OMP_PROC_BIND=spread "OMP_PROC_BIND=true OMP_WAIT_POLICY=passive"; do
  range=$(env $env "$nlgran" run --help | grep -o -- "--threads INT:INT in \[1 - [0-9]*\]")
  if [[ "$range" == *"[1 - $cpus]" ]]; then echo "ok   $env: $range"; else echo "FAIL $env: '$range' with $cpus CPUs"; fail=1; fi
done
check unknown_command "unknown command 'frobnicate'" frobnicate
check fit_not_hdf5 "not an HDF5 file" fit-local "$data/misspelt.toml" "$data/broken.toml"
check predict_model "unknown model 'frob' (allowed: local, ngf, ngf-dynamic, scaling, gradient)" \
  predict "$data/psg_quick.toml" --models ngf,frob -o "$work/pred.h5"
check predict_grid "not in range" predict "$data/psg_quick.toml" --grid 1 -o "$work/pred.h5"
check predict_not_hdf5 "not an HDF5 file" predict "$data/psg_quick.toml" --from "$data/broken.toml" -o "$work/pred.h5"
# A run file without the stress profiles, and one of another geometry.
/usr/bin/python3 - "$work" <<'PY'
import sys, h5py
for name, geometry in (("nostress", "plane_shear_gravity"), ("ps", "plane_shear")):
    with h5py.File(f"{sys.argv[1]}/{name}.run", "w") as f:
        f.attrs["format"] = "nlgran-run-1"
        f.attrs["geometry"] = geometry
        f.attrs["scene"] = ""
        r = f.create_group("run")
        for key in ("steps", "grains", "wall_grains", "dt", "simulated_time", "wall_seconds", "threads",
                    "particle_steps_per_second"):
            r.attrs[key] = 1.0
        f.create_dataset("profiles/y", data=[0.5, 1.5, 2.5])
        f.create_dataset("profiles/sigma_yy", data=[1.0, 1.0, 1.0])
        f.create_dataset("profiles/sigma_yy_err", data=[0.01, 0.01, 0.01])
        f.create_dataset("profiles/sigma_yy_count", data=[10, 10, 10])
PY
check predict_missing_dataset "missing dataset /profiles/sigma_xy" \
  predict "$data/psg_quick.toml" --from "$work/nostress.run" -o "$work/pred.h5"
check predict_geometry "geometry 'plane_shear' differs from the scene's 'plane_shear_gravity'" \
  predict "$data/psg_quick.toml" --from "$work/ps.run" -o "$work/pred.h5"
exit $fail
