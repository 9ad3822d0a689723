# Nan & Hoy model 2: Hertz + viscoelastic damping with sliding, rolling and
# twisting friction (mu = 0.5 each), no cohesion.  Paper: phi_settled ~ 0.60.
# Include after the atoms exist:  include ${potentials}/nan_hoy_model2.mod
# Overrides: gc_kn, gc_damp, gc_kt, gc_xgt, gc_mu, gc_kr, gc_gr, gc_mur, gc_twisting
# (gc_mu: sliding and marshall twisting; gc_mur: rolling, default gc_mu;
# gc_twisting: marshall or "sds K G MU").
variable        gc_kn    index 1000.0
variable        gc_damp  index 5.0
variable        gc_kt    index 285.7
variable        gc_xgt   index 0.5
variable        gc_mu    index 0.5
variable        gc_kr    index ${gc_kt}
variable        gc_gr    index 0.5
variable        gc_mur   index ${gc_mu}
variable        gc_twisting index marshall

pair_style      granular/rognon
pair_coeff      * * kn ${gc_kn} damp ${gc_damp} tangential ${gc_kt} ${gc_xgt} ${gc_mu}
fix             gc_roll all friction/rolling ${gc_kr} ${gc_gr} ${gc_mur}
fix             gc_twist all friction/twisting ${gc_twisting}
