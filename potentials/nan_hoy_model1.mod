# Nan & Hoy model 1: Hertzian repulsion with viscoelastic damping, no
# cohesion, no friction.  Paper: phi_settled = 0.646 (random close packing).
# Include after the atoms exist:  include ${potentials}/nan_hoy_model1.mod
# Overrides (give them with -var before the include): gc_fast, gc_kscale, gc_dtscale,
# gc_kn, gc_damp.
# Stiffness scale (doc/Speed_benchmarks.rst): k_n = 1000 gc_kscale, default 3
# (k_n 3000, calibrated; 1 gives the k_n 1000 of before 16 Dec 2026); the other
# stiffnesses and the damping scale as gc_kscale^(2/3) and the cohesion range
# as gc_kscale^(-2/3), which keeps every contact's force law and damping ratio
# at its characteristic load (F_c, or P_targ d^2 without cohesion) and only
# makes it slower by gc_kscale^(-1/3); gc_dt, the suggested time step, is
# 0.01 gc_dtscale gc_kscale^(-1/3).
# gc_fast 1: dt 4 times the reference's (gc_dtscale 4), within 0.002 of it at
# tau_ramp 100, 1000 and 1e4 (doc/Speed_benchmarks.rst)
variable        gc_fast  index 0
if "${gc_fast} == 1" then "variable gc_dtscale index 4"
variable        gc_kscale index 3.0
variable        gc_dtscale index 1.0
variable        gc_dt    index $(0.01*v_gc_dtscale/v_gc_kscale^(1.0/3.0):%.15g)
# the frictionless, cohesionless grains reach their settled phi about 2500
# after short ramps (weak damping): the hold in.settle uses unless -var hold
variable        gc_hold  index 3000.0
# the frictionless packing rings under a lighter barostat after short
# ramps (fix nh mass (N+1) ptemp pdamp^2): the barostat damping time
# in.settle uses unless -var pdamp
variable        gc_pdamp index 63.2456
variable        gc_kn    index $(1000.0*v_gc_kscale:%.15g)
variable        gc_damp  index $(5.0*v_gc_kscale^(2.0/3.0):%.15g)

pair_style      granular/rognon
# the contact law in pair_coeff syntax, also for walls:
#   fix floor all wall/rognon ${gc_law} zplane 0 NULL
variable        gc_law string "kn ${gc_kn} damp ${gc_damp}"
pair_coeff      * * ${gc_law}
