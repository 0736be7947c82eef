#!/bin/sh
# The envelope campaign of issue 14: every bound for cases 1-5 x {NeuroFuzzyController, PidController},
# Jacobi, the FMUs' default physical parameters and exchange step; one JSON file per bound and
# controller. Run from the repository root after `cargo xtask dist` and a release build.
set -e
B=./target/release/spine-cosim
O=results/envelope
for c in NeuroFuzzyController PidController; do
  C="--controller dist/$c.fmu --case 1,2,3,4,5 --algorithm jacobi --json"
  $B envelope $C --vary plant.load.L1.extra --from 10 --to 10000 --hold 20,0.5 --stop 22 > $O/load-$c.json
  $B envelope $C --vary plant.load.L1.moment --from 100 --to 1000000 --hold 20,0.5 --stop 22 > $O/moment-$c.json
  $B envelope $C --vary plant.beam.stiffness_factor --from 1 --to 0.001 --stop 20 > $O/stiffness-$c.json
  $B envelope $C --vary delay.delay --delay-fmu dist/TransportDelay.fmu --from 1e-4 --to 0.1 --stop 20 > $O/delay-$c.json
done
