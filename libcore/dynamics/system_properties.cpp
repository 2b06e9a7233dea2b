#include "dynamics/system_properties.hpp"

#include "dynamics/energy.hpp"

namespace dsdsa::dynamics {
namespace {

/// The sample and its material points, in double precision.
struct Sampled {
  SystemSample<double> sample;
  std::vector<MassPoint<double>> points;
  Eigen::Vector3d cm_pos = Eigen::Vector3d::Zero(), cm_vel = Eigen::Vector3d::Zero();
};

Eigen::Vector3d eig(const V3<double>& v) { return {v.x, v.y, v.z}; }

Sampled sample(const model::Spacecraft& sc, const State& s) {
  checkRegular(s.q[1], s.q.data(), s.qd.data(), sc.dof());
  std::vector<double> q(s.q.data(), s.q.data() + s.q.size());
  std::vector<double> qd(s.qd.data(), s.qd.data() + s.qd.size());
  PointCollector<double> collect;
  Sampled out;
  out.sample = sampleSystem(sc, q, qd, s.theta, model::Regime{}, collect);
  out.points = std::move(collect.points);
  for (const MassPoint<double>& p : out.points) {
    out.cm_pos += p.mass * eig(p.pos);
    out.cm_vel += p.mass * eig(p.vel);
  }
  out.cm_pos /= sc.totalMass_kg();
  out.cm_vel /= sc.totalMass_kg();
  return out;
}

}  // namespace

Eigen::Vector3d centerOfMass_body(const model::Spacecraft& sc, const State& s) {
  return sample(sc, s).cm_pos;
}

Eigen::Matrix3d systemInertia_body(const model::Spacecraft& sc, const State& s) {
  const Sampled smp = sample(sc, s);
  Eigen::Matrix3d J = sc.body().J_body_kgm2.asDiagonal();
  auto add = [&J](double m, const Eigen::Vector3d& r) {
    J += m * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
  };
  for (const MassPoint<double>& p : smp.points) add(p.mass, eig(p.pos));
  add(-sc.totalMass_kg(), smp.cm_pos);
  return J;
}

Eigen::Vector3d angularMomentum_inertial(const model::Spacecraft& sc, const State& s) {
  const Sampled smp = sample(sc, s);
  const Eigen::Vector3d omega = eig(smp.sample.omega);
  Eigen::Vector3d h = sc.body().J_body_kgm2.cwiseProduct(omega);
  // About the centre of mass (Koenig): sum m r x w - M r_cm x w_cm.
  for (const MassPoint<double>& p : smp.points) h += p.mass * eig(p.pos).cross(eig(p.vel));
  h -= sc.totalMass_kg() * smp.cm_pos.cross(smp.cm_vel);
  h *= sc.meanMotion() * smp.sample.nu;  // rates per radian -> per second
  Eigen::Matrix3d A;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) A(r, c) = smp.sample.A(r, c);
  const Eigen::Vector3d h_orbital = A.transpose() * h;
  return Eigen::AngleAxisd(s.theta, Eigen::Vector3d::UnitZ()) * h_orbital;
}

Eigen::Vector3d tipDeflection_appendage(const model::Spacecraft& sc, const State& s, size_t i) {
  const model::AppendageTables& t = sc.tables(i);
  const model::AppendageCoordinates& c = sc.layout().appendages.at(i);
  Eigen::Vector3d d = Eigen::Vector3d::Zero();
  for (int m = 0; m < c.modal_count; ++m)
    d[t.mode_axis[m]] += t.tip_shape[m] * s.q[c.modal_offset + m];
  return d;
}

Eigen::VectorXd clampedModalFrequencies(const model::Spacecraft& sc, size_t i, double length_m) {
  const model::Appendage& a = sc.appendages().at(i);
  const model::AppendageTables& t = sc.tables(i);
  const int nm = sc.layout().appendages.at(i).modal_count;
  const double deployed_mass = a.mass_kg / a.length_m * length_m;
  Eigen::VectorXd w(nm);
  for (int m = 0; m < nm; ++m) {
    const double k =
        t.K_l3(m, m) / std::pow(length_m, 3) + t.K_l1(m, m) / length_m + t.K_lm1(m, m) * length_m;
    const int b = model::basisShape(m);
    w[m] = std::sqrt(k / (deployed_mass * t.gram(b, b)));
  }
  return w;
}

Eigen::VectorXd clampedTwistFrequencies(const model::Spacecraft& sc, size_t i, double length_m) {
  const model::Appendage& a = sc.appendages().at(i);
  Eigen::VectorXd w(a.torsion_modes);
  for (int j = 0; j < a.torsion_modes; ++j)
    w[j] = (2.0 * j + 1.0) * M_PI / (2.0 * length_m) * std::sqrt(a.gj_nm2 / a.polar_inertia_kgm);
  return w;
}

Eigen::Matrix3d orbitalToBody(const model::Spacecraft& sc, const Eigen::VectorXd& q) {
  const M3<double> Ab = bryantMatrix(q[0], q[1], q[2]);
  Eigen::Matrix3d A;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) A(r, c) = Ab(r, c);
  return sc.body().reference_orientation * A;
}

}  // namespace dsdsa::dynamics
