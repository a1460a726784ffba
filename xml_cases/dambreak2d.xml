<?xml version="1.0" encoding="UTF-8"?>
<!-- 2D dam break: a 1 m x 2 m water column released in a 4 m x 3 m tank (Martin & Moyce 1952,
     n^2 = 2; the DualSPHysics 2D validation case). x horizontal, y up, SI units.
     integrator="dkd" at CFL 0.8 (the other fluid cases keep the symplectic scheme at 0.2): against
     the symplectic scheme at CFL 0.4 the surge front moves by at most 0.1 % of Z and the wall
     pressure's window means by at most 1.7 %, in 46 % of the steps of one force pass each; the
     symplectic scheme itself blows up at CFL 0.8 (docs/validation.md, "Dam break", time step).
     talus gencase xml_cases/dambreak2d.xml out/dambreak2d && talus run out/dambreak2d -->
<talus version="1" name="dambreak2d" dim="2">
  <constants dp="0.01" hdp="1.5" kernel="wendland" cfl="0.8" gravity="0 -9.81"/>
  <materials>
    <fluid name="water" rho0="1000" coefsound="20" gamma="7" visco="0.01" ddt="fourtakas" delta="0.1"/>
    <wall name="tank" slip="noslip"/>
  </materials>
  <geometry>
    <!-- Tank walls: 3 particle layers outside the 4 x 3 m interior, open at the top. -->
    <box material="tank" min="0 0" max="4 3" fill="shell" layers="3" open="top"/>
    <box material="water" min="0 0" max="1 2"/>
  </geometry>
  <!-- Room above the open tank so that a splash is not lost. -->
  <domain min="-0.1 -0.1" max="4.1 4.5"/>
  <execution tmax="1.5" tout="0.02" integrator="dkd"/>
  <probes every="0.001">
    <front name="front" material="water" dir="+x"/>
    <point name="Pwall" pos="3.98 0.2" vars="p"/>
    <point name="Pcol" pos="0.5 0.5" vars="vel,p"/>
    <material name="top" pos="0.005 1.995" radius="0.02"/>
  </probes>
</talus>
