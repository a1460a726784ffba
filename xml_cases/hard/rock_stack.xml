<?xml version="1.0" encoding="UTF-8"?>
<!-- Hard case (issue "Reliable", item 6): three stiff (E 50 GPa) 0.2 m granite blocks stacked on
     a floor, the upper two shifted by 2 cm and -1 cm (a stable stack that loads its contacts
     off-centre), at rest for 10 s. The idle water tank at x = 5 gives the run a continuum.
     Checks: bench/hard_cases.py (tools/talus_tools/hard_case_checks.py). -->
<talus version="1" name="rock_stack" dim="2">
  <constants dp="0.04" hdp="1.5" cfl="0.2" gravity="0 -9.81"/>
  <materials>
    <fluid name="water" rho0="1000" c0="30" init="rest"/>
    <wall name="floor"/>
    <wall name="tank"/>
    <rock name="granite" rho="2650" E="50e9" nu="0.25" restitution="0.5" friction="0.65"/>
  </materials>
  <geometry>
    <box material="floor" min="-0.5 -0.12" max="3 0"/>
    <box material="tank" min="5 0" max="5.24 0.24" fill="shell" layers="3"/>
    <box material="water" min="5 0" max="5.24 0.24"/>
    <box material="granite" name="bottom" min="0.4 0" max="0.6 0.2"/>
    <box material="granite" name="middle" min="0.42 0.2" max="0.62 0.4"/>
    <box material="granite" name="top" min="0.41 0.4" max="0.61 0.6"/>
  </geometry>
  <domain min="-1 -1" max="6 3"/>
  <execution tmax="10" tout="0.1"/>
  <output bodies_every="0.01"/>
</talus>
