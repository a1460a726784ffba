<?xml version="1.0" encoding="UTF-8"?>
<!-- T-Case 2, the stable twin: the same cohesive soil and 45 deg slope as
     tcase2_cohesive_slope.xml, but 5 m high (crest 15 m back to the roller wall at x = 0, toe at
     x = 20 m, base to x = 45 m), the same soil configuration. Bishop (talus fos) gives FoS 1.30 on this
     lattice (1.31 on the drawn geometry): after the damped settling
     to t = 1 s the slope must stand (maximum displacement from t = 1 s to 4 s under 2 cm).
     talus gencase xml_cases/tcase2_cohesive_slope_H5.xml out/tcase2_H5 && talus run out/tcase2_H5 -->
<talus version="1" name="tcase2_cohesive_slope_H5" dim="2">
  <constants dp="0.25" hdp="1.5" kernel="wendland" cfl="0.2" gravity="0 -9.81"/>
  <materials>
    <soil name="clay" rho="2100" E="15e6" nu="0.25" c="11e3" phi="20" psi="0" cone="plane-strain-flow"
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
