<?xml version="1.0" encoding="UTF-8"?>
<!-- T-Case 1: collapse of a column of aluminium rods (Bui et al. 2008; the seed paper's T-Case 1),
     E = 0.84 MPa (bulk modulus 0.7 MPa with nu = 0.3), the value Bui et al. 2008 used for this
     experiment; tcase1_granular_collapse.xml has the 8.4 MPa printed in the work we follow.
     A column 0.2 m long x 0.1 m high against a fixed wall at x = 0 collapses towards +x on a
     rigid floor. Cohesionless soil: rho 2650 kg/m^3, nu 0.3, c 0, phi 19.8 deg, psi 0. Both
     walls no-slip. The soil runs Talus' validated configuration (docs/validation.md, "The soil
     configuration"), the same as T-Case 2 and the slope study: a constant friction angle, the
     cone that is Mohr-Coulomb in plane strain under psi = 0 (plane-strain-flow), Bui's rate
     form, artificial viscosity 0.1, hourglass control 0.05, a Jaky K0 start.
     The P-wave speed is sqrt(10) times lower than with 8.4 MPa, so the time step is about 3x
     larger; this case also runs at CFL 0.4 instead of 0.2: from 0.1 to 0.4 its figures move no
     more than from dp 2 to 1 mm (docs/validation.md, "Time step").
     The mu(I) friction on the same case: tcase1_granular_collapse_E084_mu_i.xml.
     talus gencase xml_cases/tcase1_granular_collapse_E084.xml out/tcase1_granular_collapse_E084
     talus run out/tcase1_granular_collapse_E084 -->
<talus version="1" name="tcase1_granular_collapse_E084" dim="2">
  <constants dp="0.002" hdp="1.5" kernel="wendland" cfl="0.4" gravity="0 -9.81"/>
  <materials>
    <soil name="rods" rho="2650" E="0.84e6" nu="0.3" c="0" phi="19.8" psi="0"
          cone="plane-strain-flow" plasticity="bui-rate" visco="0.1" hourglass="0.05" k0="jaky"/>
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
