<!-- expect: <domain>: 'periodic' must be "x" (the only periodic axis so far), not "y" -->
<!-- expect-line: 14 -->
<!-- periodic along y is not supported -->
<talus version="1" name="base" dim="2">
  <constants dp="0.1" hdp="1.5" kernel="wendland" cfl="0.2" gravity="0 -9.81"/>
  <materials>
    <fluid name="water" rho0="1000" coefsound="20" gamma="7" ddt="fourtakas"/>
    <wall name="tank" slip="noslip"/>
  </materials>
  <geometry>
    <box material="tank" min="0 0" max="2 0.2"/>
    <box material="water" min="0 0.2" max="2 0.7"/>
  </geometry>
  <domain min="0 -0.5" max="2 2" periodic="y"/>
  <execution tmax="0.1" tout="0.01"/>
  <output vtk="false"/>
</talus>
