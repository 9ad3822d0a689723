# Nan & Hoy model 3: Hertz + viscoelastic damping with Rognon cohesion
# (pull-off force F_c, range D), no friction.  Paper: phi_settled ~ 0.52.
# Include after the atoms exist:  include ${potentials}/nan_hoy_model3.mod
# Overrides: gc_kn, gc_damp, gc_Fc, gc_D.
variable        gc_kn    index 1000.0
variable        gc_damp  index 5.0
variable        gc_Fc    index 0.3
variable        gc_D     index 0.01

pair_style      granular/rognon
pair_coeff      * * kn ${gc_kn} damp ${gc_damp} cohesion ${gc_Fc} ${gc_D}
