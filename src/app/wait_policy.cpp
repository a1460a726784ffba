#include "app/wait_policy.hpp"

#include <unistd.h>

#include <cstdlib>

namespace talus {

void passive_wait_by_default(char** argv) {
  if (std::getenv("OMP_WAIT_POLICY") || std::getenv("GOMP_SPINCOUNT")) return;
  if (setenv("OMP_WAIT_POLICY", "passive", 1) != 0) return;
  // /proc/self/exe: this very binary, wherever argv[0] points. On failure the run goes on with
  // the policy libgomp already chose.
  execv("/proc/self/exe", argv);
}

}  // namespace talus
