<!-- expect: malformed XML: not well-formed (invalid token): " -->
<!-- expect-line: 6 -->
<!-- XML forbids two hyphens inside a comment (TinyXML2 alone accepts them) -->
<talus version="1" name="base" dim="2">
  <constants dp="0.1" hdp="1.5" kernel="wendland" cfl="0.2" gravity="0 -9.81"/>
  <!-- the tank -- 2 m long -->
  <materials>
    <fluid name="water" rho0="1000" coefsound="20" gamma="7" ddt="fourtakas"/>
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
