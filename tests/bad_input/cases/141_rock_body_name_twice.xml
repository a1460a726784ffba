<!-- expect: body name 'r1' is used twice -->
<!-- expect-line: 12 -->
<talus version="1" name="rock" dim="2">
  <constants dp="0.05"/>
  <materials>
    <soil name="soil" rho="1800" E="15e6" nu="0.25" c="11000" phi="19.8"/>
    <rock name="granite" rho="2650"/>
  </materials>
  <geometry>
    <box material="soil" min="0 0" max="1 0.5"/>
    <box material="granite" name="r1" min="0.2 0.5" max="0.4 0.7"/>
    <circle material="granite" name="r1" center="0.7 0.8" radius="0.1"/>
  </geometry>
  <execution tmax="0.1" tout="0.05"/>
  
</talus>
