#pragma once
// One interface for every kind of appendage (beam, plate, diamond-planform plate, ...), the
// way Basilisk puts every state effector behind one interface and Pinocchio gives every joint
// model its own file. A kind says, in one file under model/kinds/:
//   - its parameters: the file keys it reads, as data (ParameterKey: key name, unit, required
//     or default, allowed range, the Appendage field it fills). io/ reads them generically
//     from TOML, so model/ does not depend on the file format;
//   - its validation (validate(): what the generic range checks cannot say);
//   - its mode list, its material points and its strain energy, from which
//     buildAppendageTables assembles the moment tables (docs/model.md section 2).
// Adding a kind (a torsion beam, a truss): one new file under model/kinds/ implementing
// AppendageKindModel, and one line in model/kinds/registry.cpp (plus, for a new `type`, a
// value of AppendageKind and any parameter the description does not have yet as a field
// of Appendage).
#include <limits>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "model/spacecraft.hpp"
#include "modes/mode_shapes.hpp"
#include "modes/quadrature.hpp"

namespace dsdsa::model {

struct AppendageTables;

/// One mode of an appendage: the axis it deflects along, the cantilever index along the
/// length and the free-free index across the width (-1: a beam, no width).
struct ModeSpec {
  int axis;  ///< 0: x_i, 1: y_i
  int j;     ///< cantilever index along the length (1..)
  int k;     ///< free-free index across the width (0..; -1 for a beam)
};

/// One material point of the deployed part, in nondimensional coordinates so that it holds
/// for any deployed length (AppendageTables).
struct MaterialPoint {
  double xi = 0.0;         ///< z_i / l
  double y_m = 0.0;        ///< y_i [m] (0 for a beam)
  double eta = 0.0;        ///< (y + d) / 2d, the mode coordinate across the width (plates)
  double mass_frac = 0.0;  ///< fraction of the deployed mass
  double w_xi = 0.0;       ///< quadrature weight along the length (for the strain energy)
  double dy_m = 0.0;       ///< width element [m] (plates, for the strain energy)
};

/// The deployed material: its points and, for a part rigid across its width, the second
/// moment of the width per unit deployed mass [m^2] (AppendageTables::width_moment_*).
struct DeployedMaterial {
  std::vector<MaterialPoint> points;
  double width_moment_m2 = 0.0;
};

/// The stowed material at the hinge (AppendageTables::stowed_*).
struct StowedMaterial {
  std::vector<double> y_m;
  std::vector<double> frac;
  double width_moment_m2 = 0.0;
};

/// An allowed interval for a number; an end at +-infinity is open. Checked by
/// model::validate on the field whatever its use (a key present but unused is still
/// range-checked: ei_y_nm2 = -1 with modes_y = 0 is an error).
struct KeyRange {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_inclusive = true;
  bool max_inclusive = true;
};

/// How a file key is read: a number, an integer, one of named choices, or a list of
/// [j, k] integer pairs (plate modes).
enum class KeyType { Number, Integer, Choice, ModePairs };

/// One file key of a kind, as data: io/ reads it, model::validate range-checks the field.
struct ParameterKey {
  using Field = std::variant<double Appendage::*, int Appendage::*, Planform Appendage::*,
                             std::vector<PlateMode> Appendage::*>;
  std::string name;  ///< the key in [[appendage]], e.g. "ei_x_nm2"
  KeyType type = KeyType::Number;
  std::string unit;            ///< of the value as written, e.g. "N m^2" ("" if none)
  bool required = false;       ///< otherwise absent means `default_value`
  double default_value = 0.0;  ///< Number, Integer; Choice: the index in `choices`
  KeyRange range;              ///< Number keys (Integer ranges: the kind's validate)
  Field field;                 ///< where the value goes
  std::vector<std::pair<std::string, Planform>> choices;  ///< Choice: text -> value
};

/// The model of one kind of appendage. Stateless; one instance per kind in the registry.
class AppendageKindModel {
 public:
  virtual ~AppendageKindModel() = default;
  /// The kind's name, e.g. "beam", "plate", "diamond_plate".
  virtual std::string_view name() const = 0;
  /// The value of `type` in the file that selects this kind's keys ("beam", "plate"). Kinds
  /// that share a type share its keys and are told apart by them (the plate's planform).
  virtual std::string_view fileType() const = 0;
  /// The description's kind for that file type.
  virtual AppendageKind kind() const = 0;
  /// True when this model describes `a`.
  virtual bool describes(const Appendage& a) const = 0;
  /// The file keys of the kind, in the order they are read.
  virtual const std::vector<ParameterKey>& keys() const = 0;
  /// Throws InputError naming `path` + key for what the range checks of keys() cannot say.
  virtual void validate(const Appendage& a, const std::string& path) const = 0;
  /// The modes, in the order of the generalized coordinates.
  virtual std::vector<ModeSpec> modes(const Appendage& a) const = 0;
  /// The deployed material points.
  virtual DeployedMaterial deployed(const Appendage& a,
                                    const std::vector<ModeSpec>& modes) const = 0;
  /// The stowed material at the hinge.
  virtual StowedMaterial stowed(const Appendage& a, const std::vector<ModeSpec>& modes) const = 0;
  /// A mode shape and its derivatives at (xi, eta).
  virtual modes::PlateShapeValue shape(const ModeSpec& m, double xi, double eta) const = 0;
  /// Adds one material point's strain energy to K_l3, K_l1, K_lm1 (docs/model.md section 2).
  virtual void addStrainEnergy(const Appendage& a, const std::vector<ModeSpec>& modes,
                               const MaterialPoint& p,
                               const std::vector<modes::PlateShapeValue>& shapes,
                               AppendageTables& t) const = 0;
  /// True when the material has extent across z_i at rest (a plate's width); a beam has
  /// none, so a free slew about its own axis z_i carries no inertia.
  virtual bool hasWidth(const Appendage& a) const = 0;
};

/// Every registered kind, in registration order (model/kinds/registry.cpp).
const std::vector<const AppendageKindModel*>& appendageKinds();
/// The model that describes `a`; InputError when none does.
const AppendageKindModel& kindModelOf(const Appendage& a, const std::string& path);

/// The Gauss-Legendre rule along the length, exact for the highest cantilever index (for
/// products of four shapes, twice that index, when the appendage has geometric stiffening).
modes::QuadratureRule alongRule(const Appendage& a, const std::vector<ModeSpec>& modes);

}  // namespace dsdsa::model
