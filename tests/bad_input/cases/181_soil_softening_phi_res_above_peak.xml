<!-- expect: <soil>: attribute 'phi_res': 35 is outside [0, 30] -->
<!-- expect-line: 7 -->
<!-- a residual friction angle above the peak -->
<talus version="1" name="base" dim="2">
  <constants dp="0.1" hdp="1.5" kernel="wendland" cfl="0.2" gravity="0 -9.81"/>
  <materials>
    <soil name="water" rho="2000" E="1e7" nu="0.3" c="0" phi="30" psi="0" model="drucker-prager-softening" c_res="0" phi_res="35" eps_soft_end="0.1"/>
    <wall name="tank" slip="noslip"/>
  </materials>
  <geometry>
    <box material="tank" min="0 0" max="2 1" fill="shell" layers="2" open="top"/>
    <box material="water" min="0 0" max="0.5 0.5"/>
  </geometry>
  <domain min="-0.5 -0.5" max="2.5 2"/>
  <execution tmax="0.1" tout="0.01"/>
  <probes every="0.01">
    <front name="front" material="water" dir="+x"/>
    <point name="P1" pos="1 0.2" vars="p"/>
  </probes>
  <output vtk="false"/>
</talus>
