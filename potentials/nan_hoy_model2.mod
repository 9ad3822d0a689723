# Nan & Hoy model 2: Hertz + viscoelastic damping with sliding, rolling and
# twisting friction (mu = 0.5 each), no cohesion.  Paper: phi_settled ~ 0.60.
# Include after the atoms exist:  include ${potentials}/nan_hoy_model2.mod
# Overrides: gc_fast, gc_kscale, gc_dtscale, gc_kn, gc_damp, gc_kt, gc_xgt, gc_mu,
# gc_kr, gc_gr, gc_mur, gc_twisting
# (gc_mu: sliding and marshall twisting; gc_mur: rolling, default gc_mu;
# gc_twisting: marshall or "sds K G MU").
# Stiffness scale (doc/Speed_benchmarks.rst): k_n = 1000 gc_kscale, default 3
# (k_n 3000, calibrated; 1 gives the k_n 1000 of before 16 Dec 2026); the other
# stiffnesses and the damping scale as gc_kscale^(2/3) and the cohesion range
# as gc_kscale^(-2/3), which keeps every contact's force law and damping ratio
# at its characteristic load (F_c, or P_targ d^2 without cohesion) and only
# makes it slower by gc_kscale^(-1/3); gc_dt, the suggested time step, is
# 0.01 gc_dtscale gc_kscale^(-1/3).
# gc_fast 1: dt twice the reference's (gc_dtscale 2), within 0.002 of it at
# tau_ramp 100, 1000 and 1e4 with the barostat gc_pdamp (doc/Speed_benchmarks.rst);
# 4 times was within 0.003 with pdamp 20 but settles 0.006 denser at 1e4 with
# it; softer grains (k_n 100) settle 0.009 denser at 1e4
variable        gc_fast  index 0
if "${gc_fast} == 1" then "variable gc_dtscale index 2"
variable        gc_kscale index 3.0
variable        gc_dtscale index 1.0
variable        gc_dt    index $(0.01*v_gc_dtscale/v_gc_kscale^(1.0/3.0):%.15g)
# the hold in.settle uses unless -var hold
variable        gc_hold  index 1000.0
# the cohesionless packing rings under a lighter barostat after short
# ramps (fix nh mass (N+1) ptemp pdamp^2): the barostat damping time
# in.settle uses unless -var pdamp
variable        gc_pdamp index 63.2456
variable        gc_kn    index $(1000.0*v_gc_kscale:%.15g)
variable        gc_damp  index $(5.0*v_gc_kscale^(2.0/3.0):%.15g)
variable        gc_kt    index $(285.7*v_gc_kscale^(2.0/3.0):%.15g)
variable        gc_xgt   index 0.5
variable        gc_mu    index 0.5
variable        gc_kr    index ${gc_kt}
variable        gc_gr    index 0.5
variable        gc_mur   index ${gc_mu}
variable        gc_twisting index marshall

pair_style      granular/rognon
# the contact law in pair_coeff syntax, also for walls:
#   fix floor all wall/rognon ${gc_law} zplane 0 NULL
variable        gc_law string "kn ${gc_kn} damp ${gc_damp} tangential ${gc_kt} ${gc_xgt} ${gc_mu}"
pair_coeff      * * ${gc_law}
fix             gc_roll all friction/rolling ${gc_kr} ${gc_gr} ${gc_mur}
fix             gc_twist all friction/twisting ${gc_twisting}
