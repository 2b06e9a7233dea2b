#include "dynamics/system_properties.hpp"

#include "dynamics/energy.hpp"

namespace dsdsa::dynamics {
namespace {

SystemSample<double> sample(const model::Spacecraft& sc, const State& s) {
  checkRegular(s.q[1], s.q.data(), s.qd.data(), sc.dof());
  std::vector<double> q(s.q.data(), s.q.data() + s.q.size());
  std::vector<double> qd(s.qd.data(), s.qd.data() + s.qd.size());
  return sampleSystem(sc, q, qd, s.theta);
}

Eigen::Vector3d eig(const V3<double>& v) { return {v.x, v.y, v.z}; }

}  // namespace

Eigen::Vector3d centerOfMass_body(const model::Spacecraft& sc, const State& s) {
  return eig(massSums(sc, sample(sc, s)).cm_pos);
}

Eigen::Matrix3d systemInertia_body(const model::Spacecraft& sc, const State& s) {
  const SystemSample<double> smp = sample(sc, s);
  const MassSums<double> ms = massSums(sc, smp);
  Eigen::Matrix3d J = sc.body().J_body_kgm2.asDiagonal();
  auto add = [&J](double m, const Eigen::Vector3d& r) {
    J += m * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
  };
  for (const MassPoint<double>& p : smp.points) add(p.mass, eig(p.pos));
  add(-ms.total_mass, eig(ms.cm_pos));
  return J;
}

Eigen::Vector3d angularMomentum_inertial(const model::Spacecraft& sc, const State& s) {
  const SystemSample<double> smp = sample(sc, s);
  const MassSums<double> ms = massSums(sc, smp);
  const Eigen::Vector3d omega = eig(smp.omega);
  Eigen::Vector3d h = sc.body().J_body_kgm2.cwiseProduct(omega);
  h += sc.body().mass_kg * eig(ms.cm_pos).cross(eig(ms.cm_vel));  // the body mass at o0
  for (const MassPoint<double>& p : smp.points)
    h += p.mass * (eig(p.pos) - eig(ms.cm_pos)).cross(eig(p.vel) - eig(ms.cm_vel));
  h *= sc.meanMotion() * smp.nu;  // rates per radian -> per second
  Eigen::Matrix3d A;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) A(r, c) = smp.A(r, c);
  const Eigen::Vector3d h_orbital = A.transpose() * h;
  return Eigen::AngleAxisd(s.theta, Eigen::Vector3d::UnitZ()) * h_orbital;
}

Eigen::Vector3d tipDeflection_appendage(const model::Spacecraft& sc, const State& s, size_t i) {
  const model::AppendageTables& t = sc.tables(i);
  const model::AppendageCoordinates& c = sc.layout().appendages.at(i);
  Eigen::Vector3d d = Eigen::Vector3d::Zero();
  for (int m = 0; m < c.modal_count; ++m) d[t.mode_axis[m]] += t.tip_shape[m] * s.q[c.modal_offset + m];
  return d;
}

Eigen::Matrix3d orbitalToBody(const model::Spacecraft& sc, const Eigen::VectorXd& q) {
  const M3<double> Ab = bryantMatrix(q[0], q[1], q[2]);
  Eigen::Matrix3d A;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) A(r, c) = Ab(r, c);
  return sc.body().reference_orientation * A;
}

}  // namespace dsdsa::dynamics
