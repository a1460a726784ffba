<?xml version="1.0" encoding="UTF-8"?>
<!-- T-Case 2's stable slope (tcase2_cohesive_slope_H5.xml: 5 m high, 45 deg, the same soil and
     the validated configuration) with strain softening: model="drucker-prager-softening", c and
     phi fall linearly from the peak 11 kPa and 20 deg to the residual 5.5 kPa and 15 deg as the
     accumulated plastic strain grows from 0 to 0.1 (docs/case-format.md). Bishop (talus fos)
     gives FoS 1.297 with the peak strength and 0.782 with the residual one on this lattice, so
     the SPH factor of safety by strength reduction, which divides peak and residual alike, must
     lie between them (docs/validation.md, "T-Case 2 with strain softening").
     The factor of safety: tools/talus_tools/srf_sweep.py on this case, bisecting from 0.75 to 1.35 (docs/validation.md). -->
<talus version="1" name="tcase2_cohesive_slope_H5_softening" dim="2">
  <constants dp="0.25" hdp="1.5" kernel="wendland" cfl="0.2" gravity="0 -9.81"/>
  <materials>
    <soil name="clay" rho="2100" E="15e6" nu="0.25" c="11e3" phi="20" psi="0" cone="plane-strain-flow"
          model="drucker-prager-softening" c_res="5.5e3" phi_res="15" eps_soft_start="0" eps_soft_end="0.1"
          plasticity="bui-rate" visco="0.1" hourglass="0.05" k0="jaky" damping="0.02" damping_until="1"/>
    <wall name="base" slip="noslip"/>
    <wall name="roller" slip="freeslip"/>
  </materials>
  <geometry>
    <!-- Base from the roller wall to x = 45 m (with the corner below the wall), then the roller
         wall up to 7 m: both shells of the same box, 3 layers each. -->
    <box material="base" min="0 0" max="45 7" fill="shell" layers="3" open="top,right"/>
    <box material="roller" min="0 0" max="45 7" fill="shell" layers="3" open="top,right,bottom"/>
    <polygon material="clay" points="0 0  20 0  15 5  0 5"/>
  </geometry>
  <execution tmax="5.0" tout="0.25" integrator="symplectic"/>
  <probes every="0.01">
    <material name="crest" pos="15 4.875" radius="0.3"/>
    <material name="toe" pos="19.75 0.125" radius="0.3"/>
    <front name="front" material="clay" dir="+x"/>
    <energy name="soil" material="clay"/>
  </probes>
</talus>
