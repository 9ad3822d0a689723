#!/usr/bin/env bash
# The map of the knobs in doc/Howto_settling.rst ("The map of the knobs"):
# this round's sweep folders (build/mech/..., with their runs, for the creep)
# and the last round's tables in doc/results/kinetics/.  Run from the top folder.
set -euo pipefail
K=doc/results/kinetics
M=build/mech
entries=(
  "default and conventions|net (default)|$M/t0:gc_fncrit=net,T0=0"
  "default and conventions|net, F_c 0.05|$K/net_results.tsv"
  "default and conventions|elastic, F_c 0.05|$K/pdamp_results.tsv:pdamp=20"
  "default and conventions|stiffer, k_n 10000|$K/m4_k10_results.tsv"
  "start temperature T0 (net)|T0 1e-6 (1e5: seed 1)|$M/t0:gc_fncrit=net,T0=1e-06 + $M/long:gc_fncrit=net,T0=1e-06"
  "start temperature T0 (net)|T0 1e-5|$M/t0:gc_fncrit=net,T0=1e-05"
  "start temperature T0 (net)|T0 1e-4|$M/t0:gc_fncrit=net,T0=0.0001"
  "start temperature T0 (net)|elastic, T0 1e-4|$M/t0:gc_fncrit=elastic,T0=0.0001"
  "friction across the gap (net)|gap_friction|$M/gap:gc_gap_friction=yes,T0=0"
  "friction across the gap (net)|gap_friction, T0 1e-6|$M/gap:gc_gap_friction=yes,T0=1e-06"
  "the shift A (package option)|A 0.01|$M/shift:gc_fncrit=shift_0.01,T0=0"
  "the shift A (package option)|A 0.01, T0 1e-4|$M/shift:gc_fncrit=shift_0.01,T0=0.0001"
  "the shift A (package option)|A 0.01, gap_friction|$M/shiftgap:gc_fncrit=shift_0.01,gc_gap_friction=yes"
  "cohesion (elastic)|F_c 0.01|$K/fc_results.tsv:gc_Fc=0.01"
  "cohesion (elastic)|F_c 0.02|$K/fc_results.tsv:gc_Fc=0.02"
  "cohesion (elastic)|F_c 0.01, D 0.03|$K/fcd_results.tsv:gc_Fc=0.01"
  "cohesion (elastic)|F_c 0.02, D 0.03|$K/fcd_results.tsv:gc_Fc=0.02"
  "barostat, damping (elastic, F_c 0.05)|pdamp 6.3|$K/pdamp_results.tsv:pdamp=6.32456"
  "barostat, damping (elastic, F_c 0.05)|pdamp 63|$K/pdamp_results.tsv:pdamp=63.2456"
  "barostat, damping (elastic, F_c 0.05)|pdamp_unloaded 2|$K/unloaded_results.tsv"
  "barostat, damping (elastic, F_c 0.05)|eta_n0 1.04|$K/damp_results.tsv:gc_damp=1.04"
  "barostat, damping (elastic, F_c 0.05)|eta_n0 3.29|$K/damp_results.tsv:gc_damp=3.29"
  "start density, rolling (elastic, F_c 0.05)|phi_init 0.10|$K/phiinit10_results.tsv"
  "start density, rolling (elastic, F_c 0.05)|phi_init 0.15|$K/phiinit_results.tsv"
  "start density, rolling (elastic, F_c 0.05)|mu_r 0.1|$K/mur_results.tsv"
  "models 1 - 3 with T0|models 2, 3: T0 1e-4|$M/flat:T0=0.0001"
  "models 1 - 3 with T0|model 2, default (pdamp 63)|$K/default_m12_pdamp63_results.tsv:model=2"
  "models 1 - 3 with T0|model 3, default (pdamp 63)|$K/default_pdamp63_results.tsv:model=3"
)
args=()
for entry in "${entries[@]}"; do
  folder=${entry##*|}; folder=${folder%%[: ]*}
  # a sweep folder counts once its table is written
  if [ -f "$folder" ] || [ -f "$folder/results.tsv" ]; then args+=(--entry "$entry"); fi
done
/usr/bin/python3 tools/knob_map.py "${args[@]}" --out doc/results/mechanisms
