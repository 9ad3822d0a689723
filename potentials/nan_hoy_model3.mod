# Nan & Hoy model 3: Hertz + viscoelastic damping with Rognon cohesion
# (pull-off force F_c, range D), no friction.  Paper: phi_settled ~ 0.52.
# Include after the atoms exist:  include ${potentials}/nan_hoy_model3.mod
# Overrides: gc_fast, gc_kscale, gc_dtscale, gc_kn, gc_damp, gc_Fc, gc_D.
# Stiffness scale (doc/Speed_benchmarks.rst): k_n = 1000 gc_kscale; the other
# stiffnesses and the damping scale as gc_kscale^(2/3) and the cohesion range
# as gc_kscale^(-2/3), which keeps every contact's force law and damping ratio
# at its characteristic load (F_c, or P_targ d^2 without cohesion) and only
# makes it slower by gc_kscale^(-1/3); gc_dt, the suggested time step, is
# 0.01 gc_dtscale gc_kscale^(-1/3).
# gc_fast 1: the cheapest setting of the stiffness and time-step study
# (doc/Speed_benchmarks.rst) whose phi_settled stays within 0.005 of the
# reference at tau_ramp 100 and 1000 and within the seed scatter at 1e4 (k_n
# 1000, dt 0.02: 2 times fewer steps)
variable        gc_fast  index 0
if "${gc_fast} == 1" then "variable gc_kscale index 1.0" "variable gc_dtscale index 2"
variable        gc_kscale index 1.0
variable        gc_dtscale index 1.0
variable        gc_dt    index $(0.01*v_gc_dtscale/v_gc_kscale^(1.0/3.0):%.15g)
variable        gc_kn    index $(1000.0*v_gc_kscale:%.15g)
variable        gc_damp  index $(5.0*v_gc_kscale^(2.0/3.0):%.15g)
variable        gc_Fc    index 0.3
variable        gc_D     index $(0.01/v_gc_kscale^(2.0/3.0):%.15g)

pair_style      granular/rognon
pair_coeff      * * kn ${gc_kn} damp ${gc_damp} cohesion ${gc_Fc} ${gc_D}
