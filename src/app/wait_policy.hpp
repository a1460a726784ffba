// OpenMP's idle threads wait passively unless the user chose otherwise. libgomp's default wait
// spins about 300,000 times at every barrier and at the end of every parallel region before it
// sleeps (GCC manual, OMP_WAIT_POLICY and GOMP_SPINCOUNT). On a machine shared with other busy
// processes a spinning thread holds a core that the thread it waits for needs, and a step with
// dozens of parallel regions (a soil step, the DEM sub-steps) then takes several times as long
// as on a quiet machine (docs/performance.md, "A shared machine"). libgomp reads its settings
// when it is loaded, before main, so the setting takes a restart of the program.
#pragma once

namespace talus {

// Where neither OMP_WAIT_POLICY nor GOMP_SPINCOUNT is set: sets OMP_WAIT_POLICY=passive and
// executes this program again with the same arguments. Returns (and changes nothing) where one
// of them is set, or where the restart fails. Under valgrind, set OMP_WAIT_POLICY first: the
// restart would run the program outside the tool.
void passive_wait_by_default(char** argv);

}  // namespace talus
