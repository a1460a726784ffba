<?xml version="1.0" encoding="UTF-8"?>
<!-- T-Case 1 (E = 0.84 MPa) with the mu(I) friction of dense granular flow instead of the
     validated soil configuration of tcase1_granular_collapse_E084.xml: tan(phi) grows with the
     inertial number I = |gamma_dot| d / sqrt(p / rho) as mu_s + dmu / (1 + I0 / I) (Jop,
     Forterre & Pouliquen 2006), from tan(19.8 deg) at rest, with Jop et al.'s glass-bead
     dmu = 0.26 and I0 = 0.279 taken as published and d = 1.2 mm, the rods' mean diameter; the
     seed's Eq. 8 cone and no hourglass control. With those the run-out met the experiment at
     dp 2 mm, but the same numerics carry 24 % too little under a footing (particle-scale
     velocity modes; docs/validation.md, "The soil configuration"). An alternative friction law,
     not the validated configuration.
     talus gencase xml_cases/tcase1_granular_collapse_E084_mu_i.xml out/tcase1_E084_mu_i -->
<talus version="1" name="tcase1_granular_collapse_E084_mu_i" dim="2">
  <constants dp="0.002" hdp="1.5" kernel="wendland" cfl="0.4" gravity="0 -9.81"/>
  <materials>
    <soil name="rods" rho="2650" E="0.84e6" nu="0.3" c="0" phi="19.8" psi="0"
          plasticity="bui-rate" visco="0.1" k0="jaky"
          model="mu-i" grain_d="0.0012" dmu="0.26" i0="0.279"/>
    <wall name="floor" slip="noslip"/>
    <wall name="backwall" slip="noslip"/>
  </materials>
  <geometry>
    <!-- Floor from the back wall to x = 0.6 m (with the corner below the wall), then the back
         wall up to 0.15 m: both shells of the same box, 3 layers each, so that their normals
         face the soil (free-slip variants use them). -->
    <box material="floor" min="0 0" max="0.6 0.15" fill="shell" layers="3" open="top,right"/>
    <box material="backwall" min="0 0" max="0.6 0.15" fill="shell" layers="3" open="top,right,bottom"/>
    <box material="rods" min="0 0" max="0.2 0.1"/>
  </geometry>
  <execution tmax="1.0" tout="0.05" integrator="symplectic"/>
  <probes every="0.001">
    <front name="tip" material="rods" dir="+x"/>
    <material name="corner" pos="0.199 0.099" radius="0.003"/>
    <material name="top_wall" pos="0.001 0.099" radius="0.003"/>
  </probes>
</talus>
