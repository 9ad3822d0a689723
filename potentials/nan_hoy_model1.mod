# Nan & Hoy model 1: Hertzian repulsion with viscoelastic damping, no
# cohesion, no friction.  Paper: phi_settled = 0.646 (random close packing).
# Include after the atoms exist:  include ${potentials}/nan_hoy_model1.mod
# Overrides (give them with -var before the include): gc_fast, gc_kscale, gc_dtscale,
# gc_kn, gc_damp.
# Stiffness scale (doc/Speed_benchmarks.rst): k_n = 1000 gc_kscale; the other
# stiffnesses and the damping scale as gc_kscale^(2/3) and the cohesion range
# as gc_kscale^(-2/3), which keeps every contact's force law and damping ratio
# at its characteristic load (F_c, or P_targ d^2 without cohesion) and only
# makes it slower by gc_kscale^(-1/3); gc_dt, the suggested time step, is
# 0.01 gc_dtscale gc_kscale^(-1/3).
# gc_fast 1: keeps the reference: the stiffness and time-step study
# (doc/Speed_benchmarks.rst) has model 1 at tau_ramp 1000 only so far
variable        gc_fast  index 0
variable        gc_kscale index 1.0
variable        gc_dtscale index 1.0
variable        gc_dt    index $(0.01*v_gc_dtscale/v_gc_kscale^(1.0/3.0):%.15g)
variable        gc_kn    index $(1000.0*v_gc_kscale:%.15g)
variable        gc_damp  index $(5.0*v_gc_kscale^(2.0/3.0):%.15g)

pair_style      granular/rognon
pair_coeff      * * kn ${gc_kn} damp ${gc_damp}
