<?xml version="1.0" encoding="UTF-8"?>
<!-- Hard case (issue "Reliable", item 6): a 0.2 m granite disc thrown down at 10 m/s with spin
     onto a pile of three stiff (E 50 GPa) blocks on a floor between two walls, 0.6 s: the
     impact at 0.04 s, the rebounds, the pile at rest. The idle water tank at x = 5 gives the
     run a continuum (a case needs one). Checks: bench/hard_cases.py (tools/talus_tools/hard_case_checks.py). -->
<talus version="1" name="rock_onto_pile" dim="2">
  <constants dp="0.04" hdp="1.5" cfl="0.2" gravity="0 -9.81"/>
  <materials>
    <fluid name="water" rho0="1000" c0="30" init="rest"/>
    <wall name="floor"/>
    <wall name="tank"/>
    <rock name="granite" rho="2650" E="50e9" nu="0.25" restitution="0.5" friction="0.65"/>
  </materials>
  <geometry>
    <box material="floor" min="-0.5 -0.12" max="3 0"/>
    <box material="floor" min="-0.5 0" max="-0.38 1.2"/>
    <box material="floor" min="2.5 0" max="2.62 1.2"/>
    <box material="tank" min="5 0" max="5.24 0.24" fill="shell" layers="3"/>
    <box material="water" min="5 0" max="5.24 0.24"/>
    <box material="granite" name="base_left" min="0.8 0" max="1.0 0.2"/>
    <box material="granite" name="base_right" min="1.0 0" max="1.2 0.2"/>
    <box material="granite" name="top" min="0.9 0.2" max="1.1 0.4"/>
    <circle material="granite" name="thrown" center="1.02 0.62" radius="0.1" vel="0 -10" omega="3"/>
  </geometry>
  <domain min="-1 -1" max="6 3"/>
  <execution tmax="0.6" tout="0.005"/>
  <output bodies_every="0.001"/>
</talus>
