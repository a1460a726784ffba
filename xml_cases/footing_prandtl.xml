<?xml version="1.0" encoding="UTF-8"?>
<!-- A rough rigid strip footing, B = 0.2 m, pushed into weightless cohesive soil (phi = 0,
     c = 10 kPa) at 10 mm/s: Prandtl's limit pressure is q_u = (2 + pi) c = 5.14 c, i.e.
     fy = 10.28 kN/m in bodies.csv. The soil box is 5 B wide and 2.5 B deep, with no-slip walls;
     the footing is 3 dp thick, the kernel's support, and follows its <motion> exactly.
     Measured (dp 0.02 m, B/dp = 10): the load levels off at q/c = 3.6 after 2 mm of settlement
     (1 % of B), 30 % below Prandtl, with the stress under the footing alternating row by row.
     This is a known open weakness of the soil-body coupling in plastic flow, not a validated case.
     talus gencase xml_cases/footing_prandtl.xml out/footing_prandtl
     talus run out/footing_prandtl     (about 1 min on 2 cores) -->
<talus version="1" name="footing_prandtl" dim="2">
  <constants dp="0.02" hdp="1.5" kernel="wendland" cfl="0.4" gravity="0 0"/>
  <materials>
    <soil name="clay" rho="2000" E="1e7" nu="0.3" c="10000" phi="0" psi="0"
          plasticity="bui-rate" visco="0.1" k0="none"/>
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
