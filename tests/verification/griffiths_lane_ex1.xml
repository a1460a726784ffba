<?xml version="1.0"?>
<!-- Griffiths & Lane (1999), "Slope stability analysis by finite elements", Geotechnique 49(3),
     Example 1: a homogeneous 2:1 slope (26.57 deg) of height H = 10 m on a rigid base at toe
     level (depth factor D = 1: no foundation layer), c = 10 kPa, phi = 20 deg, unit weight
     gamma = 20 kN/m^3 (rho = 20000/9.81 kg/m^3 with g = 9.81 m/s^2), dry. Published factor of
     safety about 1.4 (finite elements; Bishop & Morgenstern charts 1.38).
     The crest runs 20 m behind the slope (x = 0 ... 20, y = 10), the face from (20, 10) to the
     toe (40, 0), and the rigid base continues 20 m beyond the toe (x = 40 ... 60, y = 0), with
     no soil on it. `talus fos` reads the geometry and the <soil> strength from this file
     (docs/slope-stability.md); tests/verification/test_slope_stability.cpp checks FoS = 1.38
     +- 0.03. E and nu (G&L: E = 1e5 kPa, nu = 0.3) matter only to an SPH run. -->
<talus version="1" name="griffiths_lane_ex1" dim="2">
  <constants dp="0.1" hdp="1.5" kernel="wendland" cfl="0.2" gravity="0 -9.81"/>
  <materials>
    <soil name="slope" rho="2038.735983690112" E="1e8" nu="0.3" c="10000" phi="20" psi="0"/>
    <!-- The rigid base: rough (no-slip), as the fixed base of the finite-element mesh. -->
    <wall name="base" slip="noslip"/>
    <!-- The back boundary behind the crest: smooth (free-slip), as the rollers of the mesh. -->
    <wall name="back" slip="freeslip"/>
  </materials>
  <geometry>
    <box material="base" min="0 0" max="60 12" fill="shell" layers="3" open="top,right"/>
    <box material="back" min="0 0" max="60 12" fill="shell" layers="3" open="top,right,bottom"/>
    <polygon material="slope" points="0 0  40 0  20 10  0 10"/>
  </geometry>
  <domain min="-0.5 -0.5" max="60.5 14"/>
  <execution tmax="5" tout="0.1"/>
</talus>
