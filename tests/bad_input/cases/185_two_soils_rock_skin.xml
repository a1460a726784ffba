<!-- expect: <soil>: rock_stress="skin": written for a case with one soil material -->
<!-- expect-line: 8 -->
<!-- two soil materials, one with a rock skin -->
<talus version="1" name="base" dim="2">
  <constants dp="0.1" hdp="1.5" kernel="wendland" cfl="0.2" gravity="0 -9.81"/>
  <materials>
    <soil name="sand" rho="2000" E="1e7" nu="0.3" c="0" phi="30" psi="0"/>
    <soil name="clay" rho="2000" E="1e7" nu="0.3" c="5e3" phi="20" psi="0" rock_stress="skin"/>
    <wall name="tank" slip="noslip"/>
  </materials>
  <geometry>
    <box material="tank" min="0 0" max="2 1" fill="shell" layers="2" open="top"/>
    <box material="clay" min="0 0" max="1 0.3"/>
    <box material="sand" min="0 0.3" max="1 0.5"/>
  </geometry>
  <domain min="-0.5 -0.5" max="2.5 2"/>
  <execution tmax="0.1" tout="0.01"/>
  <probes every="0.01">
    <point name="P1" pos="1 0.2" vars="p"/>
  </probes>
  <output vtk="false"/>
</talus>
