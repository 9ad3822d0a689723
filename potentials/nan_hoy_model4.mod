# Nan & Hoy model 4: Hertz + viscoelastic damping, Rognon cohesion and
# sliding, rolling and twisting friction (mu = 0.5 each).  Paper: phi_settled
# falls with the ramp time, 0.135 + 0.300 / (1 + 0.098 ln(1 + tau_ramp/2.2e4)).
# Include after the atoms exist:  include ${potentials}/nan_hoy_model4.mod
# Overrides: gc_fast, gc_kscale, gc_dtscale, gc_kn, gc_damp, gc_Fc, gc_D, gc_kt,
# gc_xgt, gc_mu, gc_kr, gc_gr, gc_mur, gc_fncrit, gc_gap_friction, gc_twisting
# (gc_mu: sliding and marshall twisting; gc_mur: rolling, default gc_mu;
# gc_fncrit: net, elastic, shifted or "shift A"; gc_gap_friction: yes lets
# every friction term act across the cohesive gap; gc_twisting: marshall or
# "sds K G MU").
# Stiffness scale (doc/Speed_benchmarks.rst): k_n = 1000 gc_kscale, default 3
# (k_n 3000, calibrated; 1 gives the k_n 1000 of before 16 Dec 2026); the other
# stiffnesses and the damping scale as gc_kscale^(2/3) and the cohesion range
# as gc_kscale^(-2/3), which keeps every contact's force law and damping ratio
# at its characteristic load (F_c, or P_targ d^2 without cohesion) and only
# makes it slower by gc_kscale^(-1/3); gc_dt, the suggested time step, is
# 0.01 gc_dtscale gc_kscale^(-1/3).
# gc_fast 1: keeps the reference: the stiffness and time-step study
# (doc/Speed_benchmarks.rst) found no cheaper setting within 0.005 (dt twice
# the reference's: +0.001 and +0.000 at tau_ramp 100 and 1000, +0.006 +- 0.002
# at 1e4; softer grains settle denser)
variable        gc_fast  index 0
variable        gc_kscale index 3.0
variable        gc_dtscale index 1.0
variable        gc_dt    index $(0.01*v_gc_dtscale/v_gc_kscale^(1.0/3.0):%.15g)
# the hold in.settle uses unless -var hold
variable        gc_hold  index 1000.0
# the barostat damping time in.settle uses unless -var pdamp (friction
# calms the packing; 63.2456 as for models 1 - 3 changes phi_settled by less
# than the seed scatter)
variable        gc_pdamp index 20.0
variable        gc_kn    index $(1000.0*v_gc_kscale:%.15g)
variable        gc_damp  index $(5.0*v_gc_kscale^(2.0/3.0):%.15g)
variable        gc_Fc    index 0.3
variable        gc_D     index $(0.01/v_gc_kscale^(2.0/3.0):%.15g)
variable        gc_kt    index $(285.7*v_gc_kscale^(2.0/3.0):%.15g)
variable        gc_xgt   index 0.5
variable        gc_mu    index 0.5
variable        gc_kr    index ${gc_kt}
variable        gc_gr    index 0.5
variable        gc_mur   index ${gc_mu}
variable        gc_fncrit index net
variable        gc_gap_friction index no
variable        gc_twisting index marshall

pair_style      granular/rognon fncrit ${gc_fncrit} gap_friction ${gc_gap_friction}
# the contact law in pair_coeff syntax, also for walls:
#   fix floor all wall/rognon ${gc_law} zplane 0 NULL
variable        gc_law string "kn ${gc_kn} damp ${gc_damp} cohesion ${gc_Fc} ${gc_D} tangential ${gc_kt} ${gc_xgt} ${gc_mu}"
pair_coeff      * * ${gc_law}
fix             gc_roll all friction/rolling ${gc_kr} ${gc_gr} ${gc_mur}
fix             gc_twist all friction/twisting ${gc_twisting}
