<!-- expect: the first row is t = 0 and times increase -->
<!-- expect-line: 15 -->
<talus version="1" name="motion" dim="2">
  <constants dp="0.05"/>
  <materials>
    <soil name="soil" rho="1800" E="15e6" nu="0.25" c="11000" phi="19.8"/>
    <rock name="granite" rho="2650"/>
  </materials>
  <geometry>
    <box material="soil" min="0 0" max="1 0.5"/>
    <box material="granite" name="footing" min="0.4 0.5" max="0.6 0.6"/>
  </geometry>
  <execution tmax="0.1" tout="0.05"/>
  <motion>
    <body name="footing"><table columns="t,vy" data="0 0  1 -0.01  1 -0.02"/></body>
  </motion>
</talus>
