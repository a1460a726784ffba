<?xml version="1.0" encoding="UTF-8"?>
<!-- Three rocks (rigid bodies, module rigid/bodies) dropped onto a bed of loose sand: a square
     block falling flat, a disc thrown sideways with back-spin and a tilted quadrilateral. Each
     rock is one geometry fill of the <rock> material: gencase computes its exact mass, centre
     and moment of inertia from the shape; the run writes bodies.csv (centre, angle, velocities,
     load from the soil) and each snapshot's "rock" group (colour by "body" in ParaView).
     Rocks do not touch each other or the walls here (contacts are the DEM module's).
     talus gencase xml_cases/rock_drop.xml out/rock_drop && talus run out/rock_drop
     python3 tools/plot_bodies.py out/rock_drop -->
<talus version="1" name="rock_drop" dim="2">
  <constants dp="0.02" hdp="1.5" kernel="wendland" cfl="0.2" gravity="0 -9.81"/>
  <materials>
    <soil name="sand" rho="1800" E="5e6" nu="0.3" c="0" phi="30" psi="0" k0="jaky"/>
    <wall name="tank" slip="noslip"/>
    <rock name="granite" rho="2650" E="50e9" nu="0.25" restitution="0.5" friction="0.65"/>
  </materials>
  <geometry>
    <box material="tank" min="0 0" max="2 1.2" fill="shell" layers="3" open="top"/>
    <box material="sand" min="0 0" max="2 0.4"/>
    <box material="granite" name="block" min="0.3 0.7" max="0.5 0.9"/>
    <circle material="granite" name="disc" center="1.0 0.6" radius="0.1" vel="1 -1" omega="-10"/>
    <polygon material="granite" name="slab" points="1.4 0.6  1.7 0.65  1.68 0.8  1.42 0.72"/>
  </geometry>
  <domain min="-0.2 -0.2" max="2.2 1.6"/>
  <execution tmax="1.5" tout="0.05"/>
  <output bodies_every="0.005"/>
</talus>
