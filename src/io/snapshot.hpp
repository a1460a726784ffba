// Snapshots: one HDF5 file per output time, parts/part_NNNN.h5, written to a temporary name and
// renamed into place, so a crash never leaves a half-written snapshot behind. parts.xmf (XDMF
// 2, rewritten atomically after each snapshot) strings them into a time series for ParaView;
// fixed solids are written once to parts/solid.h5, moving ones (rigid bodies) into each snapshot
// as the group "rock", and module state beyond particles (the bodies) under its own group. Each snapshot holds the full state needed to
// resume the run, plus derived fields (pressure).
#pragma once
#include <map>
#include <string>
#include <vector>

#include "core/simulation.hpp"
#include "io/case_file.hpp"

namespace talus {

struct SnapshotGroup {
  std::string name;
  std::size_t n = 0;
  std::vector<XdmfField> fields;
};

struct SnapshotEntry {
  int index = 0;
  double time = 0;
  long step = 0;
  std::string file;  // relative to the output directory
  std::vector<SnapshotGroup> groups;
};

template <int D>
SnapshotEntry write_snapshot(Simulation<D>& sim, const std::string& outdir, int index);
template <int D>
SnapshotGroup write_solids(const Simulation<D>& sim, const std::string& outdir);
// parts.xmf: the time series of the snapshots, with the dimension and dp of the case.
void write_parts_xmf(const std::string& outdir, const std::vector<SnapshotEntry>& entries,
                     const SnapshotGroup& solids, int dim, double dp);

// A snapshot read back without knowing the dimension: for `talus measure`, `talus vtk`.
struct FieldData {
  int ncomp = 1;
  std::vector<double> v;  // n * ncomp
};
struct GroupData {
  std::size_t n = 0;
  // pos and every field the group lists: vel, rho, mass, id, mat and the module's own
  std::map<std::string, FieldData> fields;
};
struct SnapshotData {
  double time = 0;
  long step = 0;
  int dim = 2;
  long removed = 0;
  std::map<std::string, GroupData> groups;
  // Module state beyond particles (/bodies: one row per rigid body), by state name.
  std::map<std::string, std::map<std::string, FieldData>> states;
};
SnapshotData read_snapshot(const std::string& path);
// The index entry (for parts.xmf) of a snapshot already on disk.
SnapshotEntry describe_snapshot(const std::string& outdir, const std::string& file_rel, int index);
// Puts the state of a snapshot into the simulation: clock, removed count, and each module's
// group (core columns here, the module's own state through Module::restore). The modules must
// be those of the case the snapshot came from.
template <int D>
void restore_snapshot(Simulation<D>& sim, const SnapshotData& snap, const std::string& path);
// The snapshot files of an output directory, in time order.
std::vector<std::string> list_snapshots(const std::string& outdir);

}  // namespace talus
