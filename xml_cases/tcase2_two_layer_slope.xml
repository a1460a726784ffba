<?xml version="1.0" encoding="UTF-8"?>
<!-- A two-layer slope: T-Case 2's 45 deg, 10 m slope (tcase2_cohesive_slope.xml, the same
     geometry, walls and soil configuration) with a firm crust over its clay. Below y = 4 m the
     clay of T-Case 2 (rho 2100 kg/m^3, c 11 kPa, phi 20 deg); above it a crust of rho 2000 kg/m^3,
     c 20 kPa, phi 25 deg. Each material has its own parameters; a pair of particles across the
     interface couples the two. Bishop (talus fos, layered slices) gives FoS 1.081 on this lattice,
     against 0.929 for the clay alone: the slope stands, and its critical circle, tangent to the
     base, passes through both layers. SPH strength reduction gives 1.007 +- 0.007 (docs/validation.md,
     "A two-layer slope"). The geostatic start sums the weight of the layers above.
     talus fos xml_cases/tcase2_two_layer_slope.xml
     talus gencase xml_cases/tcase2_two_layer_slope.xml out/two_layer && talus run out/two_layer -->
<talus version="1" name="tcase2_two_layer_slope" dim="2">
  <constants dp="0.25" hdp="1.5" kernel="wendland" cfl="0.2" gravity="0 -9.81"/>
  <materials>
    <soil name="crust" rho="2000" E="15e6" nu="0.25" c="20e3" phi="25" psi="0" cone="plane-strain-flow"
          plasticity="bui-rate" visco="0.1" hourglass="0.05" k0="jaky" damping="0.02" damping_until="1"/>
    <soil name="clay" rho="2100" E="15e6" nu="0.25" c="11e3" phi="20" psi="0" cone="plane-strain-flow"
          plasticity="bui-rate" visco="0.1" hourglass="0.05" k0="jaky" damping="0.02" damping_until="1"/>
    <wall name="base" slip="noslip"/>
    <wall name="roller" slip="freeslip"/>
  </materials>
  <geometry>
    <box material="base" min="0 0" max="55 12" fill="shell" layers="3" open="top,right"/>
    <box material="roller" min="0 0" max="55 12" fill="shell" layers="3" open="top,right,bottom"/>
    <polygon material="clay" points="0 0  25 0  21 4  0 4"/>
    <polygon material="crust" points="0 4  21 4  15 10  0 10"/>
  </geometry>
  <execution tmax="5.0" tout="0.25" integrator="symplectic"/>
  <probes every="0.01">
    <material name="crest" pos="15 9.875" radius="0.3"/>
    <material name="toe" pos="24.75 0.125" radius="0.3"/>
    <front name="front" material="clay" dir="+x"/>
    <energy name="soil" material="clay"/>
    <energy name="crust" material="crust"/>
  </probes>
</talus>
