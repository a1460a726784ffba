<?xml version="1.0" encoding="UTF-8"?>
<!-- A rough rigid strip footing, B = 0.2 m, pushed into weightless cohesive soil (phi = 0,
     c = 10 kPa) at 10 mm/s: Prandtl's limit pressure is q_u = (2 + pi) c = 5.14 c, i.e.
     fy = 10.28 kN/m in bodies.csv. The soil box is 5 B wide and 2.5 B deep, with no-slip walls;
     the footing is 3 dp thick, the kernel's support, and follows its <motion> exactly.
     The soil has hourglass control (hourglass="0.05", soil/hourglass.hpp): without it the
     load levelled off near 3.6-3.9 c, 25-30 % low, with the stress under the footing
     alternating row by row. Measured with it (tests/validation/footing_check.py, q/c over 5-6 mm
     of settlement): 4.60 at B/dp = 10 (-10.5 %), 4.66 at B/dp = 20 (-9.4 %);
     tests/validation/footing_check.py asserts B/dp = 10 in CI and B/dp = 20 as a long test.
     talus gencase xml_cases/footing_prandtl.xml out/footing_prandtl
     talus run out/footing_prandtl     (about 1 min on 2 cores) -->
<talus version="1" name="footing_prandtl" dim="2">
  <constants dp="0.02" hdp="1.5" kernel="wendland" cfl="0.4" gravity="0 0"/>
  <materials>
    <soil name="clay" rho="2000" E="1e7" nu="0.3" c="10000" phi="0" psi="0" cone="plane-strain-flow"
          plasticity="bui-rate" visco="0.1" hourglass="0.05" k0="none"/>
    <wall name="box" slip="noslip"/>
    <rock name="steel" rho="7800" E="2e11" nu="0.3" slip="noslip" contact="none"/>
  </materials>
  <geometry>
    <box material="box" min="0 0" max="1.0 0.5" fill="shell" layers="3" open="top"/>
    <box material="clay" min="0 0" max="1.0 0.5"/>
    <box material="steel" name="footing" min="0.4 0.5" max="0.6 0.56"/>
  </geometry>
  <motion>
    <!-- 20 mm (10 % of B) in 2 s. -->
    <body name="footing">
      <rect duration="2" vel="0 -0.01"/>
    </body>
  </motion>
  <execution tmax="2" tout="0.1" integrator="symplectic"/>
  <output bodies_every="0.01"/>
</talus>
