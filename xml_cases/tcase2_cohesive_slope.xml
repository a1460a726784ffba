<?xml version="1.0" encoding="UTF-8"?>
<!-- T-Case 2: failure of a uniform cohesive slope under gravity (Bui et al. 2008; the seed
     paper's T-Case 2). A 45 deg slope 10 m high on a rigid base at toe level: the crest runs
     15 m back to a roller wall at x = 0, the toe is at x = 25 m and the base extends 30 m in
     front of it for the run-out. Soil: rho 2100 kg/m^3, E 15 MPa, nu 0.25, c 11 kPa, phi 20 deg,
     psi 0. Limit equilibrium (Bishop, talus fos) gives FoS 0.93 on this lattice (0.94 on the
     drawn geometry): the slope fails. The Drucker-Prager cone is matched to Mohr-Coulomb in
     plane strain at the flow rule's psi = 0 (cone="plane-strain-flow": alpha = sin(phi)/3,
     k = c cos(phi)), the cone that has Bishop's Mohr-Coulomb strength in this flow; the seed
     paper's Eq. 8 cone (cone="plane-strain") is about 2 % weaker for psi = 0.
     The soil runs Talus' validated configuration (docs/validation.md, "The soil configuration"),
     with hourglass control 0.05. Stages: K0 = 1 - sin phi initial stress, damped settling to t = 1 s (Bui & Fukagawa,
     xi = 0.02), then free motion. Strength reduction: srf="F" srf_from="1" srf_ramp="1" on
     <soil>, or tools/talus_tools/srf_sweep.py for a series and the factor of safety.
     The stable twin (H = 5 m, FoS 1.31) is tcase2_cohesive_slope_H5.xml.
     talus gencase xml_cases/tcase2_cohesive_slope.xml out/tcase2 && talus run out/tcase2 -->
<talus version="1" name="tcase2_cohesive_slope" dim="2">
  <constants dp="0.25" hdp="1.5" kernel="wendland" cfl="0.2" gravity="0 -9.81"/>
  <materials>
    <soil name="clay" rho="2100" E="15e6" nu="0.25" c="11e3" phi="20" psi="0" cone="plane-strain-flow"
          plasticity="bui-rate" visco="0.1" hourglass="0.05" k0="jaky" damping="0.02" damping_until="1"/>
    <wall name="base" slip="noslip"/>
    <wall name="roller" slip="freeslip"/>
  </materials>
  <geometry>
    <!-- Base from the roller wall to x = 55 m (with the corner below the wall), then the roller
         wall up to 12 m: both shells of the same box, 3 layers each. -->
    <box material="base" min="0 0" max="55 12" fill="shell" layers="3" open="top,right"/>
    <box material="roller" min="0 0" max="55 12" fill="shell" layers="3" open="top,right,bottom"/>
    <polygon material="clay" points="0 0  25 0  15 10  0 10"/>
  </geometry>
  <execution tmax="5.0" tout="0.25" integrator="symplectic"/>
  <probes every="0.01">
    <material name="crest" pos="15 9.875" radius="0.3"/>
    <material name="toe" pos="24.75 0.125" radius="0.3"/>
    <front name="front" material="clay" dir="+x"/>
    <energy name="soil" material="clay"/>
  </probes>
</talus>
