// case.h5: what `talus gencase` hands to `talus run`: the generated particles, the domain and
// the whole case XML (so an output directory is self-contained and a run can always be redone
// from it). case.xmf lets ParaView show the initial particles.
#pragma once
#include <string>

#include "case/case_def.hpp"
#include "case/particle_generator.hpp"

namespace talus {

struct LoadedCase {
  CaseDef def;
  GeneratedParticles parts;
};

void write_case(const std::string& outdir, const CaseDef& cd, const GeneratedParticles& gp);
LoadedCase read_case(const std::string& outdir);

// XDMF text for one point set stored in an HDF5 file (used for case.xmf and parts.xmf).
struct XdmfField {
  std::string name;
  int ncomp;           // 1 scalar, 3 vector, 6 symmetric tensor
  std::string number;  // Float or UInt
  int precision;       // bytes
};
std::string xdmf_point_grid(const std::string& name, const std::string& h5_rel, const std::string& group,
                            std::size_t n, const std::vector<XdmfField>& fields, int indent);
// The XDMF <Information> lines that say what a reader of the points needs beyond the arrays:
// the dimension and the particle spacing dp (tools/render_paraview.py sizes the points by dp).
std::string xdmf_case_information(int dim, double dp, int indent);

}  // namespace talus
