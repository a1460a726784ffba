// `talus vtk`: one VTK XML unstructured grid (.vtu, raw appended binary) per snapshot, with
// every particle as a vertex cell, plus a .pvd collection that carries the times. Continuum
// groups and the solids go into one file; the field "group" (0 a wall particle, 1 the fluid or
// soil, 2 a rock particle) tells them apart.
#pragma once
#include <string>
#include <vector>

#include "io/snapshot.hpp"

namespace talus {

struct VtkOptions {
  std::string outdir;
  std::string vtkdir;  // default OUTDIR/vtk
  bool solids = true;
};

// Returns the number of files written.
int export_vtk(const VtkOptions& opt);

// One snapshot file -> VTKDIR/<stem>.vtu (with the run's solids), and the .pvd of all VTU files
// written so far for this run: used by `talus run` when the case asks for <output vtk="true">.
class VtkSeries {
 public:
  VtkSeries(std::string outdir, std::string vtkdir, bool solids = true);
  void add(const std::string& snapshot_file);
  int count() const { return static_cast<int>(entries_.size()); }

 private:
  std::string outdir_, vtkdir_;
  bool solids_;
  bool solids_read_ = false;
  GroupData solid_data_;
  struct Entry {
    double time;
    std::string file;
  };
  std::vector<Entry> entries_;
};

}  // namespace talus
