<?xml version="1.0" encoding="UTF-8"?>
<!--
  TEMPLATE.xml: a complete Talus case, format v1, using every element and attribute.
  Copy it and cut away what you do not need. The reference is docs/case-format.md.

  The scene: a small 2D dam break. A 0.4 m x 0.4 m water column stands in a 1.2 m x 0.6 m
  tank that is open at the top. A hollow cylinder (a ring of wall particles) is held inside
  the column, a wedge lies on the floor against the right-hand wall, and a wooden block
  (a rigid body, module rigid/bodies) floats in the column and is carried by the surge.
  About 2,600 particles at dp = 0.01 m.

    talus gencase xml_cases/TEMPLATE.xml out/template
    talus run out/template

  Conventions: SI units everywhere (m, s, kg, Pa). 2D means plane strain in the x-y plane,
  with x horizontal and y up. In 3D (dim="3") z is up. Stress is positive in tension, so a
  fluid has sigma = -p I. Every vector attribute has exactly dim numbers, separated by spaces
  (not commas).
-->
<!-- version: the case format version, must be 1 (required).
     name:    the case name, non-empty, with no spaces or slashes (required).
     dim:     2 or 3 (default 2). -->
<talus version="1" name="template" dim="2">

  <!-- dp:      lattice spacing (m), > 0 (required). Particles sit at ((i+1/2) dp, (j+1/2) dp).
       hdp:     h = hdp * dp, in [1, 3] (default 1.5). The kernel support is 2h.
       kernel:  wendland | cubic (default wendland).
       cfl:     time-step factor, in (0, 1] (default 0.2).
       gravity: m/s^2, dim numbers (default "0 -9.81" in 2D, "0 0 -9.81" in 3D). -->
  <constants dp="0.01" hdp="1.5" kernel="wendland" cfl="0.2" gravity="0 -9.81"/>

  <!-- Each element in <materials> is handed, by its tag name, to the module that registered
       it (`talus modules` lists the tags this build knows). Material names must be unique;
       geometry commands and probes refer to them. -->
  <materials>
    <!-- Weakly compressible fluid (module fluid/wcsph); at most one <fluid> per case.
         rho0:       reference density (kg/m^3), > 0 (default 1000).
         coefsound:  c0 = coefsound * sqrt(|g| * hswl), > 0 (default 20).
         c0:         the sound speed (m/s), > 0, given directly. Use c0 OR coefsound, not both:
                     here c0 is left out, so it comes from coefsound.
         hswl:       the water height used for c0 (m), >= 0 (default 0: the height of the
                     fluid along gravity, as in DualSPHysics).
         gamma:      Tait exponent, in [1, 20] (default 7).
         visco:      artificial viscosity alpha, in [0, 10] (default 0.01).
         visco_beta: artificial viscosity beta, in [0, 10] (default 0).
         visco_wall: factor on alpha for fluid-wall pairs, no-slip walls only, in [0, 100]
                     (default 1).
         ddt:        density diffusion: none | molteni | fourtakas (default fourtakas).
         delta:      density diffusion coefficient, in [0, 1] (default 0.1).
         init:       initial density: hydrostatic | rest (default hydrostatic). -->
    <fluid name="water" rho0="1000" coefsound="20" hswl="0" gamma="7"
           visco="0.01" visco_beta="0" visco_wall="1"
           ddt="fourtakas" delta="0.1" init="hydrostatic"/>
    <!-- Fixed walls (core solid particles). slip: noslip | freeslip (default noslip). -->
    <wall name="tank" slip="noslip"/>
    <wall name="obstacle" slip="freeslip"/>
    <!-- Rigid bodies (module rigid/bodies): every fill of a <rock> material is one body, moved
         by the continuum's reactions, gravity and DEM contacts. rho: kg/m^3, > 0 (required).
         The contact material: E (Pa, > 0, default 50e9), nu (-1..0.5, default 0.25),
         restitution ((0, 1], default 0.5), friction (>= 0, default 0.65). slip: how the
         continuum sees its surface, noslip | freeslip (default noslip). contact: dem (contacts
         with the other rocks and the walls, default) | none (passes through them). -->
    <rock name="wood" rho="600" E="10e9" nu="0.3" restitution="0.5" friction="0.5" slip="noslip"
          contact="dem"/>
  </materials>

  <!-- Geometry commands run in order on the lattice: a fill sets the material (and initial
       velocity) of every lattice point in its shape, replacing what an earlier fill put
       there; a carve removes the points in its shape. Shapes: <box>, <circle> (2D),
       <sphere> (3D only: center="x y z" radius="r"), <polygon> (2D).
       Each command takes material="name" (a fill) or carve="true" (a removal), never both. -->
  <geometry>
    <!-- The tank: 3 layers of wall particles outside the interior [0, 1.2] x [0, 0.6], open at
         the top. 3 layers = 3 dp >= the kernel support 2h = 2 * 1.5 * dp.
         fill:   solid | shell (default solid).
         layers: shell thickness as a count of dp, an integer in 1..100; or
         thickness (m) > 0 instead (see the cylinder below); exactly one of the two.
         open:   box shells only: faces left right bottom top (3D: left right front back
                 bottom top) to leave open, separated by spaces or commas. -->
    <box material="tank" min="0 0" max="1.2 0.6" fill="shell" layers="3" open="top"/>

    <!-- The water column. vel: initial velocity (m/s), dim numbers (default zero); must be
         zero for wall materials (walls are fixed). -->
    <box material="water" min="0 0" max="0.4 0.4" fill="solid" vel="0 0"/>

    <!-- Empty the inside of the cylinder. only: carve just these materials (names separated
         by spaces or commas; default: every material). -->
    <circle carve="true" center="0.2 0.2" radius="0.05" only="water"/>

    <!-- The cylinder wall: a ring 0.03 m thick (3 dp) outside the circle. It replaces the water
         that the column put there. -->
    <circle material="obstacle" center="0.2 0.2" radius="0.05" fill="shell" thickness="0.03"/>

    <!-- A wedge on the floor against the right-hand wall. points: x y pairs, at least 3
         vertices, the polygon closes itself. -->
    <polygon material="obstacle" points="0.9 0  1.2 0  1.2 0.2"/>

    <!-- A floating block: a fill of a <rock> material is a rigid body with the exact mass,
         centre and inertia of its shape. name: the body's name (default material_index);
         mass: total mass instead of rho x area (kg per m in 2D); vel: initial velocity of the
         centre; omega: initial angular velocity (rad/s; 2D a number, 3D a vector). -->
    <box material="wood" name="block" min="0.26 0.3" max="0.34 0.36" vel="0 0" omega="0"/>
  </geometry>

  <!-- The domain (m): continuum particles that leave it are removed and counted. Optional; the
       default is the particles' bounding box plus 2h on every side. Here it leaves room above
       the open tank for splashes. Every lattice point a fill sets must lie inside it. -->
  <domain min="-0.05 -0.05" max="1.25 1.0"/>

  <!-- tmax:       simulated time (s), > 0 (required).
       tout:       time between snapshots (s), > 0 (required).
       integrator: symplectic (default, the only choice in v1).
       dtmin:      the run fails if the time step falls below this (s), > 0 (default 1e-9).
       dtmax:      largest time step (s), > 0 and >= dtmin (default 1e-2).
       dtini:      upper bound on the first time step (s), >= 0 (default 0: the CFL rule). -->
  <execution tmax="1.0" tout="0.02" integrator="symplectic"
             dtmin="1e-8" dtmax="1e-3" dtini="1e-4"/>

  <!-- Probes write OUTDIR/probes.csv. every: sampling interval (s), >= 0 (default 0: every
       step). Probe names are unique, with no spaces, commas or quotes. -->
  <probes every="0.002">
    <!-- Kernel (Shepard) interpolation at a fixed point. vars: any of vel, rho, p (default
         all three). Columns Pcol.vx, Pcol.vy, Pcol.rho, Pcol.p; Pfloor.p. -->
    <point name="Pcol" pos="0.1 0.1" vars="vel,rho,p"/>
    <point name="Pfloor" pos="0.6 0.02" vars="p"/>
    <!-- Follows the particles within radius (m, default h) of pos at t = 0: their mean
         position, displacement and velocity. Columns corner.x, corner.y, corner.ux,
         corner.uy, corner.R, corner.vx, corner.vy. -->
    <material name="corner" pos="0.395 0.395" radius="0.015"/>
    <!-- The largest (+) or smallest (-) coordinate of the particles of a continuum material
         (default: all continuum particles). dir: +x -x +y -y (3D also +z -z), default +x.
         One column each: surge, height. -->
    <front name="surge" material="water" dir="+x"/>
    <front name="height" dir="+y"/>
  </probes>

  <!-- vtk:      true | false (default false): also write a VTU per snapshot while running
                 (the same files as `talus vtk OUTDIR` afterwards).
       progress: wall-clock seconds between progress lines on stderr, > 0 (default 2).
       bodies_every: interval of bodies.csv rows (s, >= 0; 0: the probes' every if given,
                 else tout/10). -->
  <output vtk="false" progress="5" bodies_every="0.01"/>
</talus>
