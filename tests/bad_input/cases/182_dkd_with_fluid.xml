<!-- expect: attribute 'integrator': "dkd" is not available with <fluid> -->
<!-- expect-line: 14 -->
<!-- the drift-kick-drift integrator with a module that does not support it -->
<talus version="1" name="base" dim="2">
  <constants dp="0.1" hdp="1.5" kernel="wendland" cfl="0.2" gravity="0 -9.81"/>
  <materials>
    <fluid name="water" rho0="1000" coefsound="20" gamma="7" ddt="fourtakas"/>
    <wall name="tank" slip="noslip"/>
  </materials>
  <geometry>
    <box material="tank" min="0 0" max="2 1" fill="shell" layers="2" open="top"/>
    <box material="water" min="0 0" max="0.5 0.5"/>
  </geometry>
  <execution tmax="1" tout="0.1" integrator="dkd"/>
  <domain min="-0.5 -0.5" max="2.5 2"/>
  <output vtk="false"/>
</talus>
