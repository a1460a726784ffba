<!-- expect: attribute 'contact': -->
<!-- expect-line: 7 -->
<talus version="1" name="rock" dim="2">
  <constants dp="0.05"/>
  <materials>
    <soil name="soil" rho="1800" E="15e6" nu="0.25" c="11000" phi="19.8"/>
    <rock name="granite" rho="2650" contact="hertz"/>
  </materials>
  <geometry>
    <box material="soil" min="0 0" max="1 0.5"/>
    <box material="granite" min="0.2 0.5" max="0.4 0.7"/>
  </geometry>
  <execution tmax="0.1" tout="0.05"/>
</talus>
