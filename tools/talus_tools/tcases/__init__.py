"""T-Case 1 (granular column collapse, Bui et al. 2008) and T-Case 2 (cohesive slope, factor of
safety against Bishop): for each, the analysis of a run (tcase1, tcase2), the bench over
resolutions (tcase1_bench, tcase2_fos) and the checks that CTest runs (tcase1_check,
tcase2_check, tcase2_softening_check). Each is run as `python3 -m talus_tools.tcases.NAME`."""
