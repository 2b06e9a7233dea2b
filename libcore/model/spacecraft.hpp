#pragma once
// The spacecraft as plain, immutable data (docs/model.md sections 1 to 4).
// SI inside: kg, m, s, rad. Degrees and minutes only at the I/O edge.
#include <Eigen/Dense>
#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "model/control.hpp"
#include "model/profile.hpp"

namespace dsdsa::model {

/// Rigid central body; principal axes are the body frame o0-x0y0z0.
struct CentralBody {
  double mass_kg = 0.0;
  Eigen::Vector3d J_body_kgm2 = Eigen::Vector3d::Zero();  ///< J01, J02, J03 about x0, y0, z0
  double length_m = 0.0;                                  ///< size (informational)
  /// A_s: reference orientation (orbital -> body components); libration angles are
  /// measured from it, A = A_s A_B(yaw, roll, pitch) (docs/model.md section 1 [choice]).
  Eigen::Matrix3d reference_orientation = Eigen::Matrix3d::Identity();
};

/// The kind of an appendage; its parameters, checks and tables are in its file under
/// model/kinds/ behind model::AppendageKindModel (model/appendage_kind.hpp).
enum class AppendageKind { Beam, Plate };
/// Plate planform: a rectangle, or a square hinged at a corner with its diagonal along
/// z_i (the diamond of Section 6.5; full width at mid-length).
enum class Planform { Rectangle, Diamond };
/// A slew axis is held at a constant angle, follows a prescribed profile, or is free
/// (a generalized coordinate).
enum class AxisMode { Held, Prescribed, Free };

struct SlewAxis {
  AxisMode mode = AxisMode::Held;
  Profile profile = Profile::constant(0.0);  ///< angle [rad]; Held/Free use value0 only
  /// Free slews only: a torsional spring and damper at the hinge (joint flexibility,
  /// docs/model.md section 4): potential k/2 (alpha - rest)^2, torque -c d alpha/dt.
  double stiffness_nm_per_rad = 0.0;
  double damping_nms_per_rad = 0.0;
  double rest_rad = 0.0;
};

/// One plate mode phi_j(z/l) psi_k(eta): j >= 1 cantilever along the length, k >= 0
/// free-free across the width (0: uniform, 1: linear, 2..: elastic).
struct PlateMode {
  int j = 1;
  int k = 0;
};

/// A specified translation of the hinge along a body axis, e.g. an appendage carried along a
/// track (thesis Section 7.2 (a); docs/model.md section 1.9): the hinge is at
/// L_i(t) = hinge_body_m + s(t) e, moving at s'(t) e relative to the body.
struct HingeTranslation {
  Eigen::Vector3d axis_body = Eigen::Vector3d::UnitX();  ///< e: a unit vector, body frame
  Profile offset = Profile::constant(0.0);               ///< s(t) [m] along e from hinge_body_m
};

struct Appendage {
  std::string name;
  AppendageKind kind = AppendageKind::Beam;
  double mass_kg = 0.0;   ///< whole appendage, stowed and deployed [kg]
  double length_m = 0.0;  ///< full (fully deployed) length [m]
  double width_m = 0.0;   ///< plate: full width 2d (at its widest) [m]
  Planform planform = Planform::Rectangle;
  double ei_x_nm2 = 0.0;  ///< beam: bending rigidity for deflection along x_i [N m^2]
  double ei_y_nm2 = 0.0;  ///< beam: bending rigidity for deflection along y_i [N m^2]
  double d_nm = 0.0;      ///< plate: flexural rigidity D [N m]
  double poisson = 0.3;   ///< plate: Poisson's ratio
  Eigen::Vector3d hinge_body_m = Eigen::Vector3d::Zero();  ///< L_i in the body frame
  /// C_i0: nominal appendage frame -> body frame components (r_B = C_i0 r_i).
  Eigen::Matrix3d nominal_orientation = Eigen::Matrix3d::Identity();
  int modes_x = 0;                          ///< beam: cantilever modes 1..modes_x along x_i
  int modes_y = 0;                          ///< beam: cantilever modes 1..modes_y along y_i
  std::vector<PlateMode> plate_modes;       ///< plate: deflection along x_i
  std::array<SlewAxis, 3> slew;             ///< alpha_1..3 about x_i, y_i, z_i (Bryant x-y-z)
  Profile length = Profile::constant(0.0);  ///< deployed length l(t) [m]
  /// The hinge's translation along a body axis; empty: the hinge stays at hinge_body_m.
  std::optional<HingeTranslation> translation;
  /// The axial shortening of the deflected appendage (to second order in the deflection) in
  /// the kinematics, so that centrifugal, gravity-gradient and deployment loads stiffen the
  /// modes (docs/model.md section 2.3). false: the thesis' model (no stress stiffening).
  bool geometric_stiffening = true;
  /// Modal viscous damping ratio zeta_j of each mode, in the order of the modal coordinates;
  /// empty: undamped (docs/model.md section 3.7).
  std::vector<double> damping_ratio;
  /// Beam torsion (docs/model.md section 2.5): clamped-free shaft modes 1..torsion_modes,
  /// torsional stiffness GJ [N m^2] and the section's mass polar moment per length I_p [kg m].
  int torsion_modes = 0;
  double gj_nm2 = 0.0;
  double polar_inertia_kgm = 0.0;
};

struct Orbit {
  double eccentricity = 0.0;
  double period_s = 5400.0;
  double initial_true_anomaly_rad = 0.0;
};

/// Generalized forces [N m for angles, N for modal coordinates] at physical time, the
/// thesis' GENFOR hook: (theta, q, dq/dtheta) -> Q.
using GeneralizedForce = std::function<Eigen::VectorXd(double theta, const Eigen::VectorXd& q,
                                                       const Eigen::VectorXd& qd)>;

struct SpacecraftDescription {
  CentralBody body;
  std::vector<Appendage> appendages;
  Orbit orbit;
  bool gravity_gradient = true;
  GeneralizedForce generalized_force;  ///< empty: Q = 0
  std::optional<ControlSpec> control;  ///< attitude control of the central body; empty: none
};

}  // namespace dsdsa::model

namespace dsdsa::model {

struct AppendageTables;

/// Where each appendage's coordinates sit in q = [yaw roll pitch | free alphas | modes].
struct AppendageCoordinates {
  std::array<int, 3> slew_index{-1, -1, -1};  ///< index in q of free alpha_1..3, -1 if not free
  int modal_offset = 0;
  int modal_count = 0;
  /// Beam torsion (docs/model.md section 2.5): the twist coordinates, right after the
  /// appendage's bending modes.
  int torsion_offset = 0;
  int torsion_count = 0;
};

/// What a generalized coordinate measures: an angle [rad] (the libration angles, the free
/// slews), a length [m] (the modal coordinates) or a twist [rad] (a beam's torsion mode,
/// docs/model.md section 2.5). At the I/O edge angles are in degrees, twists in radians.
enum class CoordinateKind { Angle, Length, Twist };

struct CoordinateLayout {
  int size = 3;
  std::vector<std::string> names;     ///< "yaw", "roll", "pitch", "alpha1_z", "u1_x1", ...
  std::vector<CoordinateKind> kinds;  ///< one per coordinate
  std::vector<AppendageCoordinates> appendages;

  bool isAngle(int i) const { return kinds[static_cast<size_t>(i)] == CoordinateKind::Angle; }
  bool isTwist(int i) const { return kinds[static_cast<size_t>(i)] == CoordinateKind::Twist; }
  /// The coordinate's name with the unit of its kind at the I/O edge: "pitch_deg", "u1_x1_m",
  /// "u1_t1_rad".
  std::string columnName(int i) const;
  /// The key of the coordinate's rate per radian of theta: "pitch_rate_deg_per_deg",
  /// "u1_x1_rate_m_per_rad", "u1_t1_rate_rad_per_rad".
  std::string rateName(int i) const;
  /// A value of coordinate i in the unit of its column (deg for angles, m for lengths).
  double toColumnUnit(int i, double value_si) const;
  /// The index of a coordinate by name, -1 when the layout has none.
  int indexOf(const std::string& name) const;
};

/// A validated spacecraft: the description plus what is derived from it once (the
/// coordinate layout and the quadrature tables). Immutable; shareable between threads.
class Spacecraft {
 public:
  /// Validates every quantity; throws InputError naming the offending one and its range.
  explicit Spacecraft(SpacecraftDescription description);
  ~Spacecraft();
  Spacecraft(const Spacecraft&);
  Spacecraft& operator=(const Spacecraft&);
  Spacecraft(Spacecraft&&) noexcept;
  Spacecraft& operator=(Spacecraft&&) noexcept;

  const SpacecraftDescription& description() const { return d_; }
  const CentralBody& body() const { return d_.body; }
  const std::vector<Appendage>& appendages() const { return d_.appendages; }
  const Orbit& orbit() const { return d_.orbit; }
  const CoordinateLayout& layout() const { return layout_; }
  const AppendageTables& tables(size_t i) const;
  int dof() const { return layout_.size; }
  double totalMass_kg() const;
  /// Mean motion n = 2 pi / period [rad/s].
  double meanMotion() const;
  /// Times [s from start] at which some prescribed rate may jump, sorted, unique.
  std::vector<double> breakPoints() const;
  /// True when no quantity is prescribed to change in time.
  bool hasPrescribedMotion() const;

 private:
  SpacecraftDescription d_;
  CoordinateLayout layout_;
  std::vector<AppendageTables> tables_;
};

/// Throws InputError for the first nonphysical or inconsistent input found.
void validate(const SpacecraftDescription& d);
/// The checks of appendage `a`'s translation (none when it has none), each InputError naming
/// the key under `path` ("appendage[1]"): "appendage[1].translation.to_m: ...".
void validateTranslation(const Appendage& a, const std::string& path);

}  // namespace dsdsa::model
