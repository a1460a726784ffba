#include "rigid/body_mass.hpp"

#include <vector>

#include "core/errors.hpp"
#include "rigid/mass_properties.hpp"

namespace talus::rigid {

namespace {

// The centre and inertia of mp into RigidBodyDef's 3D fields (2D: the moment about z).
template <int D>
void store(const MassProperties<D>& mp, Eigen::Vector3d& com, Eigen::Matrix3d& inertia) {
  com.head<D>() = mp.com;
  if constexpr (D == 2)
    inertia(2, 2) = mp.inertia;
  else
    inertia = mp.inertia;
}

template <int D>
void fill(RigidBodyDef& b, const BodyMassInput& in) {
  const MassSpec ms = in.total_mass > 0 ? MassSpec::total_mass(in.total_mass) : MassSpec::density(in.density);
  const auto& s = b.shape_data;
  MassProperties<D> mp;
  if (b.shape == 0) {
    mp = box_mass_properties<D>(Vec<D>(Eigen::Vector3d(s[0], s[1], s[2]).head<D>()),
                                Vec<D>(Eigen::Vector3d(s[3], s[4], s[5]).head<D>()), ms);
  } else if (b.shape == 1) {
    mp = ball_mass_properties<D>(Vec<D>(Eigen::Vector3d(s[0], s[1], s[2]).head<D>()), s[3], ms);
  } else {
    if constexpr (D == 2) {
      std::vector<Vec<2>> poly;
      for (std::size_t k = 0; k + 1 < s.size(); k += 2) poly.emplace_back(s[k], s[k + 1]);
      mp = polygon_mass_properties(poly, ms);
    } else {
      throw InputError("a polygon rigid body exists in 2D only");
    }
  }
  b.volume = mp.volume;
  b.mass = mp.mass;
  store<D>(mp, b.com, b.inertia);

  // Particle sums with each particle's dp cell (exact for lattice-aligned shapes).
  b.particles = in.pos.size();
  const double m = b.mass / static_cast<double>(in.pos.size());
  std::vector<Vec<D>> x;
  for (const Eigen::Vector3d& p : in.pos) x.push_back(p.head<D>());
  const std::vector<double> mass(x.size(), m);
  const MassProperties<D> ps = particle_mass_properties<D>(x.data(), mass.data(), x.size(), in.dp);
  b.particle_mass = ps.mass;
  store<D>(ps, b.particle_com, b.particle_inertia);
}

}  // namespace

void body_mass_properties(RigidBodyDef& b, const BodyMassInput& in) {
  if (in.dim == 2)
    fill<2>(b, in);
  else
    fill<3>(b, in);
}

}  // namespace talus::rigid
