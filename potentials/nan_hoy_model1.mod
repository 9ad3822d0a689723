# Nan & Hoy model 1: Hertzian repulsion with viscoelastic damping, no
# cohesion, no friction.  Paper: phi_settled = 0.646 (random close packing).
# Include after the atoms exist:  include ${potentials}/nan_hoy_model1.mod
# Overrides (give them with -var before the include): gc_kn, gc_damp.
variable        gc_kn    index 1000.0
variable        gc_damp  index 5.0

pair_style      granular/rognon
pair_coeff      * * kn ${gc_kn} damp ${gc_damp}
