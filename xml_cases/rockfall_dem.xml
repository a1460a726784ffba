<?xml version="1.0" encoding="UTF-8"?>
<!-- Rocks with DEM contacts (module rigid/bodies): four of the study's rocks (rho 2650, E 50 GPa,
     nu 0.25, friction 0.65, restitution 0.5) in a tank with a sand bed. One block falls on
     another, a disc is thrown with spin at the left wall, a slab at the right wall. The
     contacts (rock-rock and rock-wall; rock-sand is the SPH coupling) are in contacts.csv,
     the bodies' motion and loads in bodies.csv.
     talus gencase xml_cases/rockfall_dem.xml out/rockfall_dem && talus run out/rockfall_dem
     python3 tools/plot_bodies.py out/rockfall_dem -->
<talus version="1" name="rockfall_dem" dim="2">
  <constants dp="0.02" hdp="1.5" kernel="wendland" cfl="0.2" gravity="0 -9.81"/>
  <materials>
    <soil name="sand" rho="1800" E="5e6" nu="0.3" c="0" phi="30" psi="0" k0="jaky"/>
    <wall name="tank" slip="noslip"/>
    <rock name="granite" rho="2650" E="50e9" nu="0.25" restitution="0.5" friction="0.65"/>
  </materials>
  <geometry>
    <box material="tank" min="0 0" max="2 1.4" fill="shell" layers="3" open="top"/>
    <box material="sand" min="0 0" max="2 0.3"/>
    <box material="granite" name="lower" min="0.8 0.5" max="1.0 0.7"/>
    <box material="granite" name="upper" min="0.86 0.9" max="1.06 1.1" omega="1"/>
    <circle material="granite" name="disc" center="0.4 0.8" radius="0.08" vel="-3 0" omega="8"/>
    <polygon material="granite" name="slab" points="1.5 0.6  1.75 0.62  1.74 0.74  1.52 0.72" vel="3 1"/>
  </geometry>
  <domain min="-0.2 -0.2" max="2.2 2.0"/>
  <execution tmax="1.5" tout="0.05"/>
  <output bodies_every="0.005"/>
</talus>
