#!/bin/sh
# The envelope campaign: every bound for cases 1-5 x {NeuroFuzzyController, PidController}, the
# FMUs' default physical parameters and exchange step; one JSON file per bound and controller,
# holding the one command that repeats it, where it ran (commit, FMU hashes, wall time) and the
# searches of `spine-cosim envelope --json`.
#
# The exchange order is the first argument: jacobi (the default: <bound>-<controller>.json) or
# gauss-seidel (plant first: <bound>-<controller>.gauss-seidel.json). BOUNDS and CONTROLLERS
# (space-separated) restrict the campaign to a subset, ENVELOPE_OUT writes elsewhere. Run from the
# repository root after `cargo xtask dist` and a release build (`cargo xtask envelope` does all of
# it).
set -e
ALG=${1:-jacobi}
case $ALG in
  jacobi) SUFFIX= ;;
  gauss-seidel) SUFFIX=.$ALG ;;
  *) echo "campaign.sh: unknown exchange order '$ALG' (allowed: jacobi, gauss-seidel)" >&2; exit 2 ;;
esac
B=${SPINE_COSIM:-./target/release/spine-cosim}
O=${ENVELOPE_OUT:-results/envelope}
COMMIT=$(git rev-parse HEAD)
# Whether the tree has uncommitted changes, the campaign's own outputs aside.
if [ -z "$(git status --porcelain -- . ':!results/envelope')" ]; then CLEAN=true; else CLEAN=false; fi

# The JSON object of FMU file name -> SHA-256 for the files given.
hashes() {
  sep=
  for f in "$@"; do
    printf '%s"%s": "%s"' "$sep" "$(basename "$f")" "$(sha256sum "$f" | cut -d' ' -f1)"
    sep=', '
  done
}

# bound NAME ARGS...: the searches of one bound for the five cases, into its file.
bound() {
  name=$1; shift
  file=$O/$name-$c$SUFFIX.json
  fmus="dist/SpinePlant.fmu dist/$c.fmu"
  [ "$name" = delay ] && fmus="$fmus dist/TransportDelay.fmu"
  t0=$(date +%s)
  $B envelope $C "$@" > "$file.cases"
  wall=$(( $(date +%s) - t0 ))
  {
    printf '{\n  "bound": "%s",\n  "controller": "%s",\n  "order": "%s",\n' "$name" "$c" "$ALG"
    printf '  "command": "spine-cosim envelope %s %s",\n' "$C" "$*"
    printf '  "provenance": {"commit": "%s", "tree_clean": %s, "fmus": {%s}, "wall_s": %s, "finished": "%s"},\n' \
      "$COMMIT" "$CLEAN" "$(hashes $fmus)" "$wall" "$(date -u +%FT%TZ)"
    printf '  "cases": '
    cat "$file.cases"
    printf '}\n'
  } > "$file.part"
  rm "$file.cases"
  mv "$file.part" "$file"
  echo "campaign.sh: $file ($wall s)"
}

for c in ${CONTROLLERS:-NeuroFuzzyController PidController}; do
  C="--controller dist/$c.fmu --case 1,2,3,4,5 --algorithm $ALG --json"
  for b in ${BOUNDS:-load moment stiffness delay}; do
    case $b in
      load) bound load --vary plant.load.L1.extra --from 10 --to 10000 --hold 20,0.5 --stop 22 ;;
      moment) bound moment --vary plant.load.L1.moment --from 100 --to 1000000 --hold 20,0.5 --stop 22 ;;
      stiffness) bound stiffness --vary plant.beam.stiffness_factor --from 1 --to 0.001 --stop 20 ;;
      delay) bound delay --vary delay.delay --delay-fmu dist/TransportDelay.fmu --from 1e-4 --to 0.1 --stop 20 ;;
      *) echo "campaign.sh: unknown bound '$b' (allowed: load moment stiffness delay)" >&2; exit 2 ;;
    esac
  done
done
