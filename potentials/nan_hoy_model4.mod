# Nan & Hoy model 4: Hertz + viscoelastic damping, Rognon cohesion and
# sliding, rolling and twisting friction (mu = 0.5 each).  Paper: phi_settled
# falls with the ramp time, 0.135 + 0.300 / (1 + 0.098 ln(1 + tau_ramp/2.2e4)).
# Include after the atoms exist:  include ${potentials}/nan_hoy_model4.mod
# Overrides: gc_kn, gc_damp, gc_Fc, gc_D, gc_kt, gc_xgt, gc_mu, gc_kr, gc_gr, gc_mur,
# gc_fncrit, gc_twisting (gc_mu: sliding and marshall twisting; gc_mur: rolling,
# default gc_mu; gc_fncrit: shifted or net; gc_twisting: marshall or "sds K G MU").
variable        gc_kn    index 1000.0
variable        gc_damp  index 5.0
variable        gc_Fc    index 0.3
variable        gc_D     index 0.01
variable        gc_kt    index 285.7
variable        gc_xgt   index 0.5
variable        gc_mu    index 0.5
variable        gc_kr    index ${gc_kt}
variable        gc_gr    index 0.5
variable        gc_mur   index ${gc_mu}
variable        gc_fncrit index net
variable        gc_twisting index marshall

pair_style      granular/rognon fncrit ${gc_fncrit}
pair_coeff      * * kn ${gc_kn} damp ${gc_damp} cohesion ${gc_Fc} ${gc_D} &
                tangential ${gc_kt} ${gc_xgt} ${gc_mu}
fix             gc_roll all friction/rolling ${gc_kr} ${gc_gr} ${gc_mur}
fix             gc_twist all friction/twisting ${gc_twisting}
