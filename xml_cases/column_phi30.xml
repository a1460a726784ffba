<?xml version="1.0" encoding="UTF-8"?>
<!-- A column of cohesionless soil with phi = 30 deg collapsing on a rough floor: the convergence
     check of flowing soil (docs/validation.md, "A phi = 30 deg column"). The geometry, the
     walls, the stiffness and the numerics are T-Case 1's (tcase1_granular_collapse_E084.xml):
     a column 0.2 m long x 0.1 m high against a no-slip back wall at x = 0, on a no-slip floor,
     rho 2650 kg/m^3, E 0.84 MPa, nu 0.3, psi 0, in the validated soil configuration. Only the
     friction angle differs: 30 deg, a sand, for which the plane-strain friction angle under
     psi = 0 is atan(sin 30 deg) = 26.57 deg.
     bench/column_phi30.py runs it at dp 4, 2 and 1 mm through talus sweep and measures the
     run-out and the deposit's surface angle.
     talus gencase xml_cases/column_phi30.xml out/column_phi30
     talus run out/column_phi30 -->
<talus version="1" name="column_phi30" dim="2">
  <constants dp="0.002" hdp="1.5" kernel="wendland" cfl="0.4" gravity="0 -9.81"/>
  <materials>
    <soil name="sand" rho="2650" E="0.84e6" nu="0.3" c="0" phi="30" psi="0"
          cone="plane-strain-flow" plasticity="bui-rate" visco="0.1" hourglass="0.05" k0="jaky"/>
    <wall name="floor" slip="noslip"/>
    <wall name="backwall" slip="noslip"/>
  </materials>
  <geometry>
    <box material="floor" min="0 0" max="0.6 0.15" fill="shell" layers="3" open="top,right"/>
    <box material="backwall" min="0 0" max="0.6 0.15" fill="shell" layers="3" open="top,right,bottom"/>
    <box material="sand" min="0 0" max="0.2 0.1"/>
  </geometry>
  <execution tmax="1.0" tout="0.05" integrator="symplectic"/>
  <probes every="0.001">
    <front name="tip" material="sand" dir="+x"/>
  </probes>
</talus>
