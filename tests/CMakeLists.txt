find_package(GTest REQUIRED)
include(GoogleTest)

# talus_gtest(NAME LABEL src...): one GoogleTest executable, registered test by test under LABEL
# (unit, verification, validation, long; docs/design.md "Tests and evidence"). The label product
# holds the tests of the product as a user meets it (README's commands, ParaView as a client):
# the release suite runs them, the sanitizer suite does not.
function(talus_gtest name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE talus_lib GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    TALUS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    TALUS_EXE="$<TARGET_FILE:talus>")
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
endfunction()

talus_gtest(unit_tests unit
  unit/test_kernel.cpp
  unit/test_eos.cpp
  unit/test_cell_grid.cpp
  unit/test_snapshot_field.cpp
  unit/test_periodic_grid.cpp
  unit/test_integrator.cpp
  unit/test_case_reader.cpp
  unit/test_xml_well_formed.cpp
  unit/test_geometry.cpp
  unit/test_io.cpp
  unit/test_run_summary.cpp
  unit/test_simulation_guard.cpp
  unit/test_slope_stability.cpp
  unit/test_sph_terms.cpp
  unit/test_sym_tensor.cpp
  unit/test_wall_extrapolation.cpp
  unit/test_artificial_stress.cpp
  unit/test_artificial_stress_factor.cpp)
target_link_libraries(unit_tests PRIVATE nlohmann_json::nlohmann_json)
if("soil" IN_LIST TALUS_MODULES)
  target_sources(unit_tests PRIVATE unit/test_drucker_prager.cpp unit/test_mu_i_friction.cpp unit/test_rock_barrier.cpp unit/test_rock_skin.cpp
    unit/test_hourglass.cpp unit/test_wall_shear.cpp
    unit/test_soil_models.cpp unit/test_strain_softening.cpp)
endif()
if("rigid" IN_LIST TALUS_MODULES)
  target_sources(unit_tests PRIVATE unit/test_rigid_body.cpp unit/test_prescribed_motion.cpp unit/test_dem_laws.cpp
    unit/test_rigid_gencase.cpp)
endif()

talus_gtest(verification_tests verification
  verification/test_hydrostatic.cpp
  verification/test_pipeline.cpp
  verification/test_geostatic.cpp)
if("soil" IN_LIST TALUS_MODULES)
  # talus fos on soil cases: Griffiths & Lane (1999) Example 1 and two 45 deg slopes, the CLI.
  # Loads on walls from a soil column and a water tank.
  # Several soil materials: a two-layer geostatic column; identical materials move as one.
  target_sources(verification_tests PRIVATE verification/test_slope_stability.cpp
                 verification/test_wall_force.cpp verification/test_layered_soil.cpp)
endif()
if("soil" IN_LIST TALUS_MODULES AND "rigid" IN_LIST TALUS_MODULES)
  # Rocks as rigid bodies in soil and fluid: free flight, momentum, rest, burial, impact.
  target_sources(verification_tests PRIVATE verification/test_rigid_coupling.cpp
    verification/test_prescribed_motion_run.cpp)
endif()
if("rigid" IN_LIST TALUS_MODULES)
  # A build without the rigid module has no rigid-body code: builds one beside this one (some
  # 5 minutes on 2 cores, so in the long label) and checks its modules, symbols and bad input.
  add_test(NAME build_without_rigid
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/verification/build_without_rigid_check.sh
            ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/without_rigid)
  set_tests_properties(build_without_rigid PROPERTIES LABELS long)
  # DEM contacts: impact restitution, friction on a tilted wall, sliding, a stack, a collision.
  target_sources(verification_tests PRIVATE verification/test_dem_contacts.cpp)
endif()

talus_gtest(validation_tests validation
  validation/test_dambreak.cpp)
# The dam break at the case's own dp 0.01, the resolution of the peer's figures (about 10 min).
add_test(NAME dambreak_dp10mm
  COMMAND validation_tests --gtest_filter=DamBreak.SurgeFrontMatchesMartinMoyce)
set_tests_properties(dambreak_dp10mm PROPERTIES LABELS long ENVIRONMENT TALUS_DAMBREAK_DP=0.01)

# Bad input through the CLI: every case in tests/bad_input/cases must fail with exit code 2,
# one line naming file:line and element, and write nothing.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME bad_input_corpus
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/bad_input/run_bad_cases.py
          $<TARGET_FILE:talus> ${CMAKE_CURRENT_SOURCE_DIR}/bad_input/cases)
set_tests_properties(bad_input_corpus PROPERTIES LABELS unit)
# The readers of tools/talus_tools (snapshots, probes, bodies, run.json) on a short fluid run
# and the rock drop: the order, the values, the one-line errors; the slope study's soil
# measures on a made-up snapshot with known answers (a few seconds).
if("fluid" IN_LIST TALUS_MODULES AND "soil" IN_LIST TALUS_MODULES AND "rigid" IN_LIST TALUS_MODULES)
  add_test(NAME talus_tools_readers
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/unit/talus_tools_readers_check.py
            $<TARGET_FILE:talus>)
  set_tests_properties(talus_tools_readers PROPERTIES LABELS unit)
endif()
# Every shipped and generated XML file (cases, study cases, case.xmf, parts.xmf, parts.pvd) is
# well-formed by Python's strict parser (it runs xml_cases/rock_drop.xml: fluid and rocks).
if("fluid" IN_LIST TALUS_MODULES AND "rigid" IN_LIST TALUS_MODULES)
  add_test(NAME xml_well_formed
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/verification/xml_well_formed_check.py
            $<TARGET_FILE:talus>)
  set_tests_properties(xml_well_formed PROPERTIES LABELS unit)
endif()


# T-Case 1, the granular column collapse against Bui et al. 2008 (docs/validation.md): a coarse
# run in CI, the full resolution as a long test (bench/).
if("soil" IN_LIST TALUS_MODULES)
  # Checkpoint and resume (fluid and soil cases): SIGKILL at a random moment, then --resume
  # must end bitwise identical to the uninterrupted run.
  add_test(NAME resume_after_sigkill
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/verification/resume_check.py
            $<TARGET_FILE:talus>)
  set_tests_properties(resume_after_sigkill PROPERTIES LABELS verification)
  # talus sweep: killed and restarted, it skips what finished and resumes the rest; and the same
  # sweep as a Slurm job array (skipped, exit 77, where no Slurm controller answers).
  add_test(NAME sweep_kill_and_restart
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/verification/sweep_check.py
            $<TARGET_FILE:talus> local)
  set_tests_properties(sweep_kill_and_restart PROPERTIES LABELS verification)
  add_test(NAME sweep_slurm_job_array
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/verification/sweep_check.py
            $<TARGET_FILE:talus> slurm)
  set_tests_properties(sweep_slurm_job_array PROPERTIES LABELS verification SKIP_RETURN_CODE 77)
  # The slope study's quick mode at dp 0.1 to 0.1 s through talus sweep and the figures: the 25
  # and 45 deg slopes with each of the three rock schemes (6 cases, every figure; about 90 s).
  # The other angles differ only in the slope's angle; all 27 took 247 s of the release run.
  # The sanitizer preset leaves it out (docs/validation.md, "Sanitizers").
  if("rigid" IN_LIST TALUS_MODULES)
    add_test(NAME study_quick_mode
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/verification/study_quick_check.py
              $<TARGET_FILE:talus> --angles 25,45)
    set_tests_properties(study_quick_mode PROPERTIES LABELS verification)
    # The hard-case suite's short version (bench/hard_cases.py --quick): the 45 deg slope with
    # huge rocks to 1 s, a rock at 10 m/s onto a pile, a stiff stack for 2 s; no NaN, no lost
    # particle, bounded energy, no interpenetration.
    add_test(NAME hard_cases_quick
      COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/bench/hard_cases.py --quick
              --talus $<TARGET_FILE:talus> --out ${CMAKE_CURRENT_BINARY_DIR}/hard_cases_quick)
    set_tests_properties(hard_cases_quick PROPERTIES LABELS validation)
    # ParaView as a client: the default case's parts.xmf and vtk/parts.pvd opened by absolute
    # and relative paths, and its last frame rendered by tools/render_paraview.py and checked by
    # its pixels (needs paraview and xvfb: tools/setup.sh --tests).
    add_test(NAME paraview_client
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/verification/paraview_client_check.py
              $<TARGET_FILE:talus> --out ${CMAKE_CURRENT_BINARY_DIR}/paraview_client)
    set_tests_properties(paraview_client PROPERTIES LABELS product)
    # README's commands, run as a newcomer would type them (those under a minute each), and
    # README pointing at nothing outside the repository.
    add_test(NAME readme_commands
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/verification/readme_commands_check.py)
    set_tests_properties(readme_commands PROPERTIES LABELS product)
  endif()
  # A periodic strip (<domain periodic="x">): soil at rest with the same stress at the seam as in
  # the middle, and water moving at 0.75 m/s that wraps 1.5 periods with none removed (about 30 s).
  if("fluid" IN_LIST TALUS_MODULES)
    add_test(NAME periodic_strip
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/verification/periodic_strip_check.py
              $<TARGET_FILE:talus>)
    set_tests_properties(periodic_strip PROPERTIES LABELS verification)
  endif()
  # The infinite slope (tests/verification/infinite_slope_check.py, docs/validation.md): in CI
  # the layer at beta_c - 2 deg stands (dp 5 mm, hourglass 0.05, to 0.5 s; 14 s alone on 2 cores,
  # 60-160 s beside other runs). The long
  # tests run both sides of beta_c to 1 s: with hourglass 0 and with the configuration's 0.05
  # every check holds (at 0.2 the check that the shear sits at the floor failed: the control's
  # viscosity spread the shear over the depth).
  add_test(NAME infinite_slope_stands
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/verification/infinite_slope_check.py
            $<TARGET_FILE:talus> --only below --tmax 0.5)
  set_tests_properties(infinite_slope_stands PROPERTIES LABELS verification)
  # The thin layer (H/dp = 8, dp 10 mm, no hourglass control) with wall_shear="equilibrium"
  # stands at beta_c - 2 deg; with Adami's isotropic wall stress alone its first row sits on the
  # cone and the layer flows (docs/validation.md, "The infinite slope, periodic"). About 3 s.
  # The phi = 30 deg column: at dp 4 mm against the dp 1 mm figures (CI, about 30 s), and the
  # convergence from dp 4 to 2 to 1 mm (long, about 30 min; fails on the run-out, which does
  # not converge: docs/validation.md).
  add_test(NAME column_phi30_dp4mm
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/verification/column_phi30_check.py
            $<TARGET_FILE:talus>)
  set_tests_properties(column_phi30_dp4mm PROPERTIES LABELS verification)
  add_test(NAME column_phi30_convergence
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/verification/column_phi30_check.py
            $<TARGET_FILE:talus> --dps 0.004,0.002,0.001)
  set_tests_properties(column_phi30_convergence PROPERTIES LABELS long)
  add_test(NAME infinite_slope_wall_shear_hdp8
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/verification/infinite_slope_check.py
            $<TARGET_FILE:talus> --only below --dp 0.01 --hourglass 0 --tmax 0.6 --wall-shear equilibrium)
  set_tests_properties(infinite_slope_wall_shear_hdp8 PROPERTIES LABELS verification)
  # The same thin layer on a held rock floor with rock_stress="skin": the skin carries the sand's
  # strength where Adami's rock face does not (the layer flows at 7 mm/s on it).
  add_test(NAME infinite_slope_rock_skin_hdp8
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/verification/infinite_slope_check.py
            $<TARGET_FILE:talus> --only below --dp 0.01 --hourglass 0 --tmax 0.6 --floor rock --rock-stress skin)
  set_tests_properties(infinite_slope_rock_skin_hdp8 PROPERTIES LABELS verification)
  add_test(NAME infinite_slope_dp5mm
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/verification/infinite_slope_check.py
            $<TARGET_FILE:talus>)
  set_tests_properties(infinite_slope_dp5mm PROPERTIES LABELS long)
  add_test(NAME infinite_slope_hourglass0_dp5mm
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/verification/infinite_slope_check.py
            $<TARGET_FILE:talus> --hourglass 0)
  set_tests_properties(infinite_slope_hourglass0_dp5mm PROPERTIES LABELS long)
  # Simple shear between rough plates (tests/verification/simple_shear_check.py,
  # docs/validation.md): the plates' tau/sigma_n within 3 % of sin(phi), the steady ratio of
  # plane-strain flow with psi = 0. CI: dp 5 mm, a wall base under a driven rock plate; `long`:
  # both plates rock bodies, and dp 2.5 mm.
  if("rigid" IN_LIST TALUS_MODULES)
    add_test(NAME simple_shear
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/verification/simple_shear_check.py
              $<TARGET_FILE:talus> --rate 1)
    set_tests_properties(simple_shear PROPERTIES LABELS verification)
    add_test(NAME simple_shear_rock_plates
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/verification/simple_shear_check.py
              $<TARGET_FILE:talus> --plates rock)
    set_tests_properties(simple_shear_rock_plates PROPERTIES LABELS long)
    add_test(NAME simple_shear_dp2_5mm
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/verification/simple_shear_check.py
              $<TARGET_FILE:talus> --dp 0.0025)
    set_tests_properties(simple_shear_dp2_5mm PROPERTIES LABELS long)
  endif()
  # A full disk (a 3 MB tmpfs; skipped where mounting is not allowed) stops the run cleanly.
  add_test(NAME full_disk_stops_cleanly
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/verification/full_disk_check.py
            $<TARGET_FILE:talus>)
  set_tests_properties(full_disk_stops_cleanly PROPERTIES LABELS verification SKIP_RETURN_CODE 77)
  # T-Case 1 (xml_cases/tcase1_granular_collapse_E084.xml, the validated soil configuration) at
  # dp 4 mm, with the coarse tolerances of talus_tools/tcases/tcase1_check.py.
  add_test(NAME tcase1_collapse_dp4mm
    COMMAND ${Python3_EXECUTABLE} -m talus_tools.tcases.tcase1_check
            $<TARGET_FILE:talus> --dp 0.004)
  set_tests_properties(tcase1_collapse_dp4mm PROPERTIES LABELS validation)
  # The same case with integrator="dkd" (one force evaluation per step), against the same
  # tolerances (about 10 s).
  add_test(NAME tcase1_collapse_dp4mm_dkd
    COMMAND ${Python3_EXECUTABLE} -m talus_tools.tcases.tcase1_check
            $<TARGET_FILE:talus> --dp 0.004 --integrator dkd)
  set_tests_properties(tcase1_collapse_dp4mm_dkd PROPERTIES LABELS validation)
  # T-Case 2: the stable twin, the failing slope to 6 s, the SPH FoS within 10 % of Bishop.
  add_test(NAME tcase2_cohesive_slope
    COMMAND ${Python3_EXECUTABLE} -m talus_tools.tcases.tcase2_check
            $<TARGET_FILE:talus>)
  set_tests_properties(tcase2_cohesive_slope PROPERTIES LABELS validation)
  # A two-layer slope (a crust over T-Case 2's clay): Bishop's layered FoS against a hand
  # check, and the SPH strength-reduction FoS within 10 % of it (about 2 min).
  add_test(NAME two_layer_slope
    COMMAND ${Python3_EXECUTABLE} -m talus_tools.tcases.two_layer_check
            $<TARGET_FILE:talus>)
  set_tests_properties(two_layer_slope PROPERTIES LABELS validation)
  # The stable slope with strain softening: its SPH FoS between Bishop's residual and peak
  # (a bisection, about 7 min).
  add_test(NAME tcase2_softening
    COMMAND ${Python3_EXECUTABLE} -m talus_tools.tcases.tcase2_softening_check
            $<TARGET_FILE:talus>)
  set_tests_properties(tcase2_softening PROPERTIES LABELS long)
  if("rigid" IN_LIST TALUS_MODULES)
    # A rigid strip footing pushed into weightless phi = 0 soil against Prandtl's 5.14 c: at
    # B/dp = 10 within 15 % in CI, at B/dp = 20 within 10 % as a long test (about 5 min).
    add_test(NAME footing_prandtl
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/validation/footing_check.py
              $<TARGET_FILE:talus> --dp 0.02 --tol 0.15)
    set_tests_properties(footing_prandtl PROPERTIES LABELS validation)
    # The same with the wall stress's shear traction (wall_shear="equilibrium"), which must stay
    # inside the yield cone at the footing's corners (soil/wall_shear.hpp).
    add_test(NAME footing_prandtl_wall_shear
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/validation/footing_check.py
              $<TARGET_FILE:talus> --dp 0.02 --tol 0.15 --set wall_shear=equilibrium)
    set_tests_properties(footing_prandtl_wall_shear PROPERTIES LABELS validation)
    add_test(NAME footing_prandtl_bdp20
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/validation/footing_check.py
              $<TARGET_FILE:talus> --dp 0.01 --tol 0.10)
    set_tests_properties(footing_prandtl_bdp20 PROPERTIES LABELS long)
    # How small a rock the coupling resolves: a disc dragged 1 D through soil in a periodic
    # channel at 4 and 8 particles across; 4 must be within 5 % of 8 (about 17 min).
    add_test(NAME disc_drag_channel
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/bench/disc_drag.py --talus $<TARGET_FILE:talus>
              --channel periodic --sizes 4,8 --travel 0.2 --bin 0.02 --steady 0.04 --check 4)
    set_tests_properties(disc_drag_channel PROPERTIES LABELS long)
    # The same with the rock skin (rock_stress="skin", the slope study's coupling), which
    # resolves a disc from 6 across: 6 must be within 5 % of 8 (about 20 min on 1 thread).
    add_test(NAME disc_drag_channel_skin
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/bench/disc_drag.py --talus $<TARGET_FILE:talus>
              --channel periodic --sizes 6,8 --travel 0.2 --bin 0.02 --steady 0.04 --check 6
              --set rock_stress=skin --threads 1)
    set_tests_properties(disc_drag_channel_skin PROPERTIES LABELS long)
    # phi = psi = 20 deg (associated flow) against Prandtl-Reissner's N_c = 14.83: the peak
    # load within 15 % at B/dp = 10 and 20 (about 2 and 12 min).
    foreach(case "10;0.02" "20;0.01")
      list(GET case 0 bdp)
      list(GET case 1 dp)
      add_test(NAME footing_phi20_bdp${bdp}
        COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/validation/footing_check.py
                $<TARGET_FILE:talus> --phi 20 --dp ${dp} --tol 0.15)
      set_tests_properties(footing_phi20_bdp${bdp} PROPERTIES LABELS long)
    endforeach()
  endif()
  # T-Case 1 at full resolution (dp 2 mm), the validated configuration with Bui's E = 0.84 MPa.
  # (The 8.4 MPa case takes 6x the steps and has not been measured in this configuration at
  # dp 2 mm; tools/talus_tools/tcases/tcase1_bench.py --case xml_cases/tcase1_granular_collapse.xml reports it.)
  foreach(case tcase1_granular_collapse_E084)
    add_test(NAME ${case}_dp2mm
      COMMAND ${Python3_EXECUTABLE} -m talus_tools.tcases.tcase1_check
              $<TARGET_FILE:talus> --dp 0.002 --case ${case})
    set_tests_properties(${case}_dp2mm PROPERTIES LABELS long)
  endforeach()
endif()

# The Python tests import the tools' package (tools/talus_tools) from the tree under test, not
# from wherever tools/setup.sh installed it (pip install -e in another checkout).
get_directory_property(talus_tests TESTS)
set_property(TEST ${talus_tests} APPEND PROPERTY ENVIRONMENT_MODIFICATION
             "PYTHONPATH=path_list_prepend:${PROJECT_SOURCE_DIR}/tools")
