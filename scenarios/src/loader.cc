#include "liftsim/scenarios/loader.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "liftsim/rt_core/box_hull.h"
#include "liftsim/rt_core/capacity.h"
#include "liftsim/rt_core/crane_kinematics.h"
#include "liftsim/rt_core/crane_structure.h"
#include "liftsim/rt_core/hanging_statics.h"
#include "liftsim/rt_core/model.h"
#include "liftsim/rt_core/model_contacts.h"
#include "liftsim/rt_core/rigging/check.h"
#include "liftsim/rt_core/rigging/rigging_builders.h"
#include "liftsim/rt_core/vessel/database_vessel.h"
#include "liftsim/rt_core/vessel/nonlinear_hydrostatics.h"
#include "liftsim/rt_core/waves/sea_state.h"
#include "liftsim/scenarios/hydro/database_loader.h"
#include "liftsim/scenarios/hydro/mesh_file.h"
#include "yaml_reader.h"

namespace liftsim::scenarios {

namespace {

using internal::ClosestMatch;
using internal::ErrorSink;
using internal::FormatNumber;
using internal::MapReader;
using internal::MarkOr;
using internal::Need;

constexpr double kRadPerDeg = std::numbers::pi / 180.0;
constexpr int kMaxNameLength = 63;

// Limits of the format (documented in docs/scenarios.md).
constexpr double kMaxDt_s = 0.1;
constexpr double kMaxGravity_mps2 = 30.0;
constexpr double kMinWaterDensity_kgpm3 = 900.0;
constexpr double kMaxWaterDensity_kgpm3 = 1300.0;
constexpr double kMaxDampingRatio = 2.0;
constexpr double kMaxSlewDeg = 360.0;    // |slew| and |yaw| limits
constexpr double kMaxLuffDeg = 90.0;     // |luff| limit
constexpr double kMaxJibDeg = 180.0;     // |jib| limit (relative to the boom line)
constexpr double kMaxPartMass_kg = 5e7;  // crane structure parts (house, boom, ...)
constexpr double kMaxRail_m = 1e4;       // |travel| and |trolley| positions of a gantry crane
constexpr double kDefaultDampingRatio = 0.05;
constexpr double kDefaultWireDampingFactor = 0.02;  // ca_Ns = 0.02 s * ea_N
constexpr int kMaxFalls = 16;
constexpr double kDefaultRestitution = ContactMaterial{}.restitution;  // contacts
constexpr double kDefaultFriction = ContactMaterial{}.friction;
constexpr double kMaxFriction = 2.0;
constexpr std::size_t kMaxGroundBoxes = 16;  // contacts.ground (each pairs with every payload)
constexpr double kMaxGround_m = 1e4;         // |centre| and size of a ground box
// A resting payload's bottom within this of the top it rests on (the contact solver's slop is
// 0.5 mm: a larger gap drops the payload, a deeper overlap is pushed out, neither at rest).
constexpr double kRestTolerance_m = 1e-3;

std::string Fmt(double v) {
  return FormatNumber(v);
}

// Derived values, to 4 significant digits.
std::string Approx(double v) {
  std::array<char, 32> buf{};
  std::snprintf(buf.data(), buf.size(), "%.4g", v);
  return buf.data();
}

// A position to report a cross-check at.
struct Loc {
  YAML::Mark mark = YAML::Mark::null_mark();
  std::string key;
};

Loc LocOf(const MapReader& m, std::string_view key) {
  return {m.MarkOf(key), m.PathOf(key)};
}

// --- numbers with ranges -------------------------------------------------------------------------

struct Range {
  std::optional<double> lo;
  bool lo_inclusive = true;
  std::optional<double> hi;
  bool hi_inclusive = true;

  bool Contains(double v) const {
    if (lo && (lo_inclusive ? v < *lo : v <= *lo)) return false;
    if (hi && (hi_inclusive ? v > *hi : v >= *hi)) return false;
    return true;
  }
  std::string Describe() const {
    if (lo && hi) {
      return std::string("in ") + (lo_inclusive ? "[" : "(") + Fmt(*lo) + ", " + Fmt(*hi) +
             (hi_inclusive ? "]" : ")");
    }
    if (lo) return std::string(lo_inclusive ? ">= " : "> ") + Fmt(*lo);
    if (hi) return std::string(hi_inclusive ? "<= " : "< ") + Fmt(*hi);
    return "any number";
  }
};

const Range kPositive{0.0, false, std::nullopt, true};
const Range kNonNegative{0.0, true, std::nullopt, true};

Range Closed(double lo, double hi) {
  return {lo, true, hi, true};
}

// A number that must lie in `range`; out-of-range values are reported and give std::nullopt.
std::optional<double> NumberIn(const MapReader& m, std::string_view key, Need need,
                               const Range& range) {
  const auto v = m.Number(key, need);
  if (v && !range.Contains(*v)) {
    m.Error(key, "must be " + range.Describe() + " (got " + Fmt(*v) + ")");
    return std::nullopt;
  }
  return v;
}

// A list of n numbers, each in `range`; each bad element is reported with its index.
std::optional<std::vector<double>> NumbersIn(const MapReader& m, std::string_view key, Need need,
                                             std::size_t n, const Range& range) {
  auto v = m.Numbers(key, need, n);
  if (!v) return std::nullopt;
  bool ok = true;
  for (std::size_t i = 0; i < n; ++i) {
    if (range.Contains((*v)[i])) continue;
    const YAML::Node item = m.Get(key)[i];
    m.sink()->Add(MarkOr(item, m.MarkOf(key)), m.PathOf(key) + "[" + std::to_string(i) + "]",
                  "must be " + range.Describe() + " (got " + Fmt((*v)[i]) + ")");
    ok = false;
  }
  if (!ok) return std::nullopt;
  return v;
}

std::optional<Vec3> Vector3(const MapReader& m, std::string_view key, Need need,
                            const std::optional<Range>& range = std::nullopt) {
  const auto v = range ? NumbersIn(m, key, need, 3, *range) : m.Numbers(key, need, 3);
  if (!v) return std::nullopt;
  return Vec3((*v)[0], (*v)[1], (*v)[2]);
}

// A list of one or more numbers, each in `range` (tables: load charts, derating).
std::optional<std::vector<double>> NumberListIn(const MapReader& m, std::string_view key, Need need,
                                                const Range& range) {
  const auto list = m.List(key, need);
  if (!list) return std::nullopt;
  if (list->size() == 0) {
    m.Error(key, "the list is empty; give at least one number");
    return std::nullopt;
  }
  std::vector<double> out;
  bool ok = true;
  for (std::size_t i = 0; i < list->size(); ++i) {
    const YAML::Node item = (*list)[i];
    const std::string path = m.PathOf(key) + "[" + std::to_string(i) + "]";
    const auto v = internal::ParseNumber(item);
    if (!v) {
      m.sink()->Add(MarkOr(item, m.MarkOf(key)), path,
                    "expected a finite number, got " + internal::Describe(item));
      ok = false;
    } else if (!range.Contains(*v)) {
      m.sink()->Add(MarkOr(item, m.MarkOf(key)), path,
                    "must be " + range.Describe() + " (got " + Fmt(*v) + ")");
      ok = false;
    } else {
      out.push_back(*v);
    }
  }
  if (!ok) return std::nullopt;
  return out;
}

// Reports the first element of `v` (the list at `key`) that does not exceed its predecessor.
bool StrictlyIncreasing(const MapReader& m, std::string_view key, const std::vector<double>& v) {
  for (std::size_t i = 1; i < v.size(); ++i) {
    if (v[i] > v[i - 1]) continue;
    const YAML::Node item = m.Get(key)[i];
    m.sink()->Add(MarkOr(item, m.MarkOf(key)), m.PathOf(key) + "[" + std::to_string(i) + "]",
                  "must be greater than the value before it (" + Fmt(v[i - 1]) + "); the list " +
                      "strictly increases (got " + Fmt(v[i]) + ")");
    return false;
  }
  return true;
}

// `[x, y]` or `[x, y, z]`.
std::optional<std::vector<double>> Numbers2Or3(const MapReader& m, std::string_view key,
                                               Need need) {
  const YAML::Node n = m.Get(key);
  if (m.Has(key) && n.IsSequence() && n.size() == 2) return m.Numbers(key, need, 2);
  if (m.Has(key) && n.IsSequence() && n.size() != 3) {
    m.Error(key, "expected a list of 2 or 3 numbers ([x, y] or [x, y, z]), got " +
                     std::to_string(n.size()) + (n.size() == 1 ? " item" : " items"));
    return std::nullopt;
  }
  return m.Numbers(key, need, 3);
}

// A list of `min_count`..`max_count` points `[x, y, z]`.
std::optional<std::vector<Vec3>> Points(const MapReader& m, std::string_view key, Need need,
                                        std::size_t min_count, std::size_t max_count) {
  const auto list = m.List(key, need);
  if (!list) return std::nullopt;
  if (list->size() < min_count || list->size() > max_count) {
    m.Error(key, "expected " + std::to_string(min_count) + " to " + std::to_string(max_count) +
                     " points [x, y, z], got " + std::to_string(list->size()));
    return std::nullopt;
  }
  std::vector<Vec3> out;
  bool ok = true;
  for (std::size_t i = 0; i < list->size(); ++i) {
    const YAML::Node item = (*list)[i];
    const std::string path = m.PathOf(key) + "[" + std::to_string(i) + "]";
    const YAML::Mark mark = MarkOr(item, m.MarkOf(key));
    if (!item.IsSequence() || item.size() != 3) {
      m.sink()->Add(mark, path,
                    "expected a point [x, y, z] (a list of 3 numbers), got " +
                        (item.IsSequence() ? std::to_string(item.size()) + " items"
                                           : internal::Describe(item)));
      ok = false;
      continue;
    }
    Vec3 p;
    for (std::size_t k = 0; k < 3; ++k) {
      const auto v = internal::ParseNumber(item[k]);
      if (!v) {
        m.sink()->Add(MarkOr(item[k], mark), path + "[" + std::to_string(k) + "]",
                      "expected a finite number, got " + internal::Describe(item[k]));
        ok = false;
      } else {
        p[static_cast<Eigen::Index>(k)] = *v;
      }
    }
    out.push_back(p);
  }
  if (!ok) return std::nullopt;
  return out;
}

// A `type:` key naming one of the supported kinds.
void CheckType(const MapReader& m, const std::vector<std::string>& supported) {
  const auto type = m.String("type", Need::kRequired);
  if (!type || std::find(supported.begin(), supported.end(), *type) != supported.end()) return;
  std::string message = "unsupported type '" + *type + "'; this build supports:";
  for (const std::string& s : supported)
    message += " " + s;
  m.Error("type", std::move(message));
}

// --- entities ----------------------------------------------------------------------------------

struct IdUse {
  std::string id;
  std::string kind;  // "vessel", "crane", "payload"
  std::string path;  // "vessels[0]"
  YAML::Mark mark;
};

struct Ref {
  std::string id;
  Loc loc;
};

struct VesselEntry {
  std::string id;
  std::optional<BoxVesselSpec> spec;  // set when the entry has no errors (main dimensions)
  // A hull with a hydrodynamic database: its spec replaces the box's hydrodynamics.
  std::optional<DatabaseVesselSpec> database;
  Vec3 p_WV_station = Vec3::Zero();
  double yaw_station_rad = 0.0;
  std::shared_ptr<const NonlinearHydrostatics> nonlinear;  // hull.hydrostatics: nonlinear
  DpModel dp;  // enabled when the vessel has a `dp` block
  DpTuning dp_tuning;
};

// payloads[j].initial: a resting start.
struct PayloadStart {
  std::optional<Ref> on;  // `on: <vessel id>` or `on: <ground box id>`; none for `on: world`
  double x_m = 0.0;
  double y_m = 0.0;
  std::optional<double> z_m;  // on a vessel: default on the deck
  double yaw_rad = 0.0;
  Loc position_loc;
  bool read_ok = false;  // the mapping had no errors (else its pose is not checked further)
};

struct PayloadEntry {
  std::string id;
  std::string path;
  bool ok = false;
  Vec3 size_m = Vec3::Zero();
  double mass_kg = 0.0;
  Vec3 p_LA = Vec3::Zero();
  std::optional<PayloadStart> start;
  // Resolved in Load: the resting pose (in V of vessel_index, or in W).
  int vessel_index = -1;
  int ground_index = -1;  // `on: <ground box id>`: the box it rests on (pose in W)
  RigidTransform X_PL;
  bool start_ok = false;
};

struct AngleDrive {
  DriveLimits limits;  // SI: rad, rad/s, rad/s^2
  double initial_rad = 0.0;
  Loc min_loc;
  Loc max_loc;
};

// The keys of an angle drive's mapping (slew, luff, jib).
const std::vector<std::string> kAngleDriveKeys = {"initial_deg", "min_deg", "max_deg",
                                                  "max_speed_degps", "max_accel_degps2"};

// A gantry crane's linear drive (travel, trolley): always limited.
struct LinearDrive {
  DriveLimits limits;  // SI: m, m/s, m/s^2
  double initial_m = 0.0;
  Loc min_loc;
  Loc max_loc;
};

// The keys of a linear drive's mapping (travel, trolley).
const std::vector<std::string> kLinearDriveKeys = {"initial_m", "min_m", "max_m", "max_speed_mps",
                                                   "max_accel_mps2"};

// The keys only a boom crane has, and only a gantry crane has, with what they are.
struct KindKey {
  const char* key;
  const char* what;
};
const KindKey kBoomOnlyKeys[] = {
    {"boom_foot_m", "has no boom: its hoist rope leaves the trolley (gantry.hoist_point_m)"},
    {"boom_length_m", "has no boom: its hoist rope leaves the trolley (gantry.hoist_point_m)"},
    {"slew",
     "does not slew: its drives are travel (along the rails) and trolley (across the "
     "girder)"},
    {"luff",
     "does not luff: its drives are travel (along the rails) and trolley (across the "
     "girder)"},
    {"jib", "has no knuckle jib"},
    {"structure",
     "gives its masses in gantry (girder, legs, trolley); structure is a boom "
     "crane's house, counterweight, boom and jib"},
};
const KindKey kGantryOnlyKeys[] = {
    {"gantry", "the portal's and the trolley's geometry and masses"},
    {"travel", "the portal's drive along its rails"},
    {"trolley", "the trolley's drive across the girder"},
    {"portal", "the gantry crane whose portal this crane's trolley runs on"},
};

struct Hoist {
  rigging::WinchModel winch;
  int falls = 1;
  double efficiency = 1.0;
  std::optional<double> initial_m;  // optional only for a payload that starts resting
  Loc initial_loc;
  Loc mapping_loc;  // where a missing initial_paid_out_m is reported
};

// cranes[i].rigging: a single wire to a point of the payload, or a hook block with slings.
struct RiggingEntry {
  std::optional<Vec3> attachment;  // attachment_m
  bool hook = false;               // hook_mass_kg and slings
  double hook_mass_kg = 0.0;
  double sling_length_m = 0.0;
  double sling_ea_N = 0.0;
  double sling_ca_Ns = 0.0;
  std::vector<Vec3> padeyes;  // empty: the payload box's four top corners
  Loc loc;                    // the `rigging` key
  Loc length_loc;             // slings.length_m
};

struct CraneEntry {
  std::string id;
  std::string path;
  bool ok = false;
  CraneModel crane;  // vessel_index and payload_index resolved later
  InitialConditions::Crane initial;
  std::optional<Ref> vessel;
  std::optional<Ref> payload;
  // A gantry crane's trolley on another gantry crane's portal (`portal`, resolved in Load), and
  // what messages say of it ("" for a crane with its own portal).
  std::optional<Ref> portal;
  std::string on_portal;
  bool kind_ok = false;                // `kind` is absent, boom or gantry
  std::optional<LinearDrive> trolley;  // a gantry crane's trolley drive, when read without error
  std::optional<Hoist> hoist;
  std::optional<RiggingEntry> rig;
  bool has_rigging = false;  // the `rigging` key is given (even if erroneous)
  Loc base_loc;
  Loc paid_out_loc;
  Loc wire_loc;
  Loc control_loc;
  Loc structure_loc;
};

// contacts.ground[g]: a fixed box of the world (a quay, a yard's ground, a dock wall).
struct GroundEntry {
  std::string id;
  std::string path;  // "contacts.ground[0]"
  bool ok = false;
  GroundBox box;  // the centre and yaw about z (X_WS), and the edge lengths
  double yaw_rad = 0.0;
};

// Top-level `contacts`.
struct ContactsEntry {
  bool enabled = true;
  double restitution = kDefaultRestitution;
  double friction = kDefaultFriction;
  bool seabed = true;
  std::vector<GroundEntry> ground;
  Loc ground_loc;  // the `ground` key
};

// The top of a ground box (z in W).
double GroundTop(const GroundEntry& g) {
  return g.box.X_WS.p_AB.z() + g.box.size_m.z() / 2;
}

// The point (x, y) of W in a ground box's axes, from its centre.
Eigen::Vector2d InGroundAxes(const GroundEntry& g, double x, double y) {
  const double dx = x - g.box.X_WS.p_AB.x();
  const double dy = y - g.box.X_WS.p_AB.y();
  const double c = std::cos(g.yaw_rad);
  const double s = std::sin(g.yaw_rad);
  return {c * dx + s * dy, -s * dx + c * dy};
}

// Whether the point (x, y) of W lies on the ground box's top face (seen from above).
bool OverGroundTop(const GroundEntry& g, double x, double y) {
  const Eigen::Vector2d q = InGroundAxes(g, x, y);
  return std::abs(q.x()) <= g.box.size_m.x() / 2 && std::abs(q.y()) <= g.box.size_m.y() / 2;
}

// How deep two boxes turned about z only overlap: the least distance that separates them (<= 0
// when they are apart). Their separating axes are z and the four edge normals in the x-y plane.
double OverlapDepth(const Vec3& p_a, double yaw_a, const Vec3& size_a, const Vec3& p_b,
                    double yaw_b, const Vec3& size_b) {
  const Vec3 d = p_a - p_b;
  double depth = (size_a.z() + size_b.z()) / 2 - std::abs(d.z());
  const Eigen::Vector2d ua(std::cos(yaw_a), std::sin(yaw_a));
  const Eigen::Vector2d va(-ua.y(), ua.x());
  const Eigen::Vector2d ub(std::cos(yaw_b), std::sin(yaw_b));
  const Eigen::Vector2d vb(-ub.y(), ub.x());
  for (const Eigen::Vector2d& n : {ua, va, ub, vb}) {
    const double ra = size_a.x() / 2 * std::abs(n.dot(ua)) + size_a.y() / 2 * std::abs(n.dot(va));
    const double rb = size_b.x() / 2 * std::abs(n.dot(ub)) + size_b.y() / 2 * std::abs(n.dot(vb));
    depth = std::min(depth, ra + rb - std::abs(n.dot(d.head<2>())));
  }
  return depth;
}

// The yaw of a pose turned about z only (a resting payload, level).
double YawOf(const RigidTransform& X) {
  const Mat3 R = X.rotation();
  return std::atan2(R(1, 0), R(0, 0));
}

class Loader {
 public:
  // `base_dir`: relative file names in the scenario (hydrodynamic databases) are resolved there.
  Loader(ErrorSink* sink, std::string base_dir) : sink_(sink), base_dir_(std::move(base_dir)) {}

  // The finalised model, or std::nullopt when any error was reported.
  std::optional<Model> Load(const YAML::Node& doc, std::string* description);

 private:
  std::optional<std::string> ReadId(const MapReader& m, const std::string& kind);
  void ReadName(const MapReader& top, Model* model);
  VesselEntry ReadVessel(const YAML::Node& node, const std::string& path, const YAML::Mark& where);
  PayloadEntry ReadPayload(const YAML::Node& node, const std::string& path,
                           const YAML::Mark& where);
  CraneEntry ReadCrane(const YAML::Node& node, const std::string& path, const YAML::Mark& where);
  std::optional<AngleDrive> ReadAngleDrive(const MapReader& crane, std::string_view key,
                                           bool limits_required, double abs_limit_deg);
  // The keys of an angle drive in its mapping `m` (which may hold more keys).
  std::optional<AngleDrive> ReadAngleDriveKeys(const MapReader& m, bool limits_required,
                                               double abs_limit_deg);
  // The optional knuckle jib (its drive and length), checked against the boom's reach.
  void ReadJib(const MapReader& crane, const std::optional<Vec3>& foot,
               const std::optional<double>& boom, const std::optional<AngleDrive>& luff,
               CraneEntry* out);
  // The optional structure masses (house, counterweight, boom, jib).
  void ReadStructure(const MapReader& crane, CraneEntry* out);
  // A boom crane's geometry and drives: boom_foot_m, boom_length_m, slew, luff, jib, structure.
  void ReadBoomCrane(const MapReader& crane, CraneEntry* out);
  // A gantry crane's geometry and drives: gantry, travel, trolley (not travel, gantry.span_m,
  // .girder and .legs for a trolley on another crane's portal, out->portal).
  void ReadGantryCrane(const MapReader& crane, CraneEntry* out);
  // `on_portal`: CraneEntry::on_portal.
  std::optional<GantryGeometry> ReadGantry(const MapReader& crane, const std::string& on_portal);
  // The trolley's end stops within the span (between the legs); `span` names it.
  void CheckTrolleyInSpan(const LinearDrive& trolley, double span_m,
                          const std::string& span = "gantry.span_m");
  // A trolley on another crane's portal (c->portal, cranes[i]): resolves the portal's owner,
  // checks it and inherits its rails, vessel, span and initial travel. False when it cannot
  // (reported, or an error of the owner's reported there).
  bool ResolvePortal(std::size_t i, std::vector<CraneEntry>* cranes,
                     const std::vector<std::string>& crane_ids);
  std::optional<LinearDrive> ReadLinearDrive(const MapReader& crane, std::string_view key);
  std::optional<Hoist> ReadHoist(const MapReader& crane);
  std::optional<RiggingEntry> ReadRigging(const MapReader& crane);
  void ReadControl(const MapReader& crane, const std::optional<Hoist>& hoist,
                   crane_control::CraneControlModel* control);
  ContactsEntry ReadContacts(const MapReader& top);
  GroundEntry ReadGround(const YAML::Node& node, const std::string& path, const YAML::Mark& where);
  // The crane's rigging to its payload p (p.ok): the single wire's point or the hook and slings.
  void BuildRigging(CraneEntry* c, const PayloadEntry& p);
  // The resting pose of payload p on its vessel (resolved), on a ground box or on the world
  // (on a ground box's top or the seabed), clear of the ground boxes.
  void ResolvePayloadStart(PayloadEntry* p, const std::vector<VesselEntry>& vessels,
                           const std::vector<std::string>& vessel_ids);
  // `initial.on`: a vessel (*vessel_index) or a ground box (*ground_index); false after
  // reporting (or when the one named is erroneous, reported there).
  bool ResolveOn(const Ref& on, const std::vector<std::string>& vessel_ids, int* vessel_index,
                 int* ground_index);
  // A payload resting in W (on: world) must sit on the top of a ground box under its centre of
  // gravity, or on the seabed; false after reporting.
  bool CheckSupported(const PayloadEntry& p, const Vec3& p_WL);
  // The payload's box at X_WL must not overlap a ground box by more than kRestTolerance_m;
  // false after reporting.
  bool CheckClearOfGround(const PayloadEntry& p, const RigidTransform& X_WL,
                          const std::string& where);
  // A crane rigged to a resting payload, its paid-out length left "just taut": the rope's
  // length must lie within the hook limits.
  void CheckJustTaut(const CraneEntry& c, const PayloadEntry& p,
                     const std::vector<VesselEntry>& vessels);
  std::optional<Ref> ReadRef(const MapReader& m, std::string_view key);
  void ReadEnvironment(const MapReader& top, Model* model);
  void ReadWave(const YAML::Node& node, const std::string& path, const YAML::Mark& where,
                SeaState* sea);

  // Calls `read(item, path, mark)` for each item of the list at `key`, checking its length.
  template <typename Read>
  void ReadList(const MapReader& top, std::string_view key, Need need, std::size_t min_count,
                std::size_t max_count, const char* capacity_name, Read read);

  void CheckUniqueIds();
  // Index of the entry with `ref.id` among `ids` of `kind`, else -1 after reporting.
  int Resolve(const Ref& ref, const std::string& kind, const std::vector<std::string>& ids);
  void CheckCraneAgainstVessel(const CraneEntry& c, const VesselEntry& v);
  void CheckCraneAgainstPayload(const CraneEntry& c, const PayloadEntry& p,
                                const VesselEntry* vessel);
  void BuildContacts(const ContactsEntry& contacts, Model* model);

  ErrorSink* sink_;
  std::string base_dir_;
  // From the environment, for the databases (read before the vessels).
  double water_density_kgpm3_ = 1025.0;
  double gravity_mps2_ = 9.80665;
  double water_depth_m_ = std::numeric_limits<double>::infinity();
  std::vector<IdUse> ids_;
  // From contacts (read before the payloads' starts are resolved): the ground boxes (those read
  // without error; none with contacts off) and whether the seabed is a contact shape.
  std::vector<GroundEntry> ground_;
  bool contacts_on_ = true;
  bool seabed_shape_ = false;
};

std::optional<std::string> Loader::ReadId(const MapReader& m, const std::string& kind) {
  auto id = m.String("id", Need::kRequired);
  if (!id) return std::nullopt;
  if (id->empty()) {
    m.Error("id", "must not be empty");
    return std::nullopt;
  }
  // Registered even when malformed, so that references to it do not cascade into more errors.
  ids_.push_back({*id, kind, m.path(), m.MarkOf("id")});
  if (id->size() > static_cast<std::size_t>(kMaxIdLength)) {
    m.Error("id", "'" + *id + "' is " + std::to_string(id->size()) + " characters long; at most " +
                      std::to_string(kMaxIdLength) + " are allowed");
    return std::nullopt;
  }
  for (const char c : *id) {
    const bool allowed = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
                         (c >= '0' && c <= '9') || c == '_' || c == '-';
    if (!allowed) {
      m.Error("id", "'" + *id + "' contains '" + std::string(1, c) +
                        "'; ids use only letters, digits, '_' and '-'");
      return std::nullopt;
    }
  }
  return id;
}

void Loader::ReadName(const MapReader& top, Model* model) {
  const auto name = top.String("name", Need::kRequired);
  if (!name) return;
  if (name->empty()) {
    top.Error("name", "must not be empty");
    return;
  }
  if (name->size() > static_cast<std::size_t>(kMaxNameLength)) {
    top.Error("name", "is " + std::to_string(name->size()) + " characters long; at most " +
                          std::to_string(kMaxNameLength) + " are allowed");
    return;
  }
  for (const char c : *name) {
    const bool allowed = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
                         (c >= '0' && c <= '9') || c == '_' || c == '-' || c == '.';
    if (!allowed) {
      top.Error("name", "'" + *name + "' contains '" + std::string(1, c) +
                            "'; names use only letters, digits, '_', '-' and '.' (put prose in "
                            "'description')");
      return;
    }
  }
  model->name = *name;
}

std::optional<Ref> Loader::ReadRef(const MapReader& m, std::string_view key) {
  const auto id = m.String(key, Need::kOptional);
  if (!id) return std::nullopt;
  if (id->empty()) {
    m.Error(key, "must not be empty (leave the key out instead)");
    return std::nullopt;
  }
  return Ref{*id, LocOf(m, key)};
}

template <typename Read>
void Loader::ReadList(const MapReader& top, std::string_view key, Need need, std::size_t min_count,
                      std::size_t max_count, const char* capacity_name, Read read) {
  const auto list = top.List(key, need);
  if (!list) return;
  const std::size_t n = list->size();
  if (n < min_count) {
    const std::string noun = min_count == 1 ? std::string(key.substr(0, key.size() - 1))  // crane
                                            : std::string(key);
    top.Error(key, "the list is empty; at least " + std::to_string(min_count) + " " + noun +
                       (min_count == 1 ? " is" : " are") + " required");
  }
  if (n > max_count) {
    top.Error(key, "too many " + std::string(key) + ": " + std::to_string(n) +
                       " listed; this build supports at most " + std::to_string(max_count) + " (" +
                       capacity_name + ")");
  }
  for (std::size_t i = 0; i < n; ++i) {
    const YAML::Node item = (*list)[i];
    read(item, top.PathOf(key) + "[" + std::to_string(i) + "]", MarkOr(item, top.MarkOf(key)));
  }
}

// A true/false value (YAML 1.2 core: true, false).
std::optional<bool> Flag(const MapReader& m, std::string_view key) {
  if (!m.Has(key)) return std::nullopt;
  const YAML::Node n = m.Get(key);
  if (n.IsScalar()) {
    if (n.Scalar() == "true") return true;
    if (n.Scalar() == "false") return false;
  }
  m.Error(key, "must be true or false");
  return std::nullopt;
}

// The hull block: main dimensions, and for `type: wamit` or `veres` the database file stem and
// how to identify its radiation memory.
struct HullSpec {
  BoxHull box;
  std::string type = "box";
  std::string stem;  // as written
  RadiationFitOptions radiation;
  bool viscous_roll_damping = false;  // VERES: add its linear viscous roll damping
  bool tanks = false;                 // VERES: include the roll-tank matrices
  bool nonlinear = false;             // box: hydrostatics and Froude-Krylov over the hull mesh
  std::string mesh;                   // box, nonlinear: a closed hull mesh file (.stl, .gdf)
};

// std::nullopt after reporting when anything in it is wrong.
std::optional<HullSpec> ReadHull(const MapReader& vessel) {
  const auto m =
      vessel.Map("hull", Need::kRequired,
                 {"type", "length_m", "beam_m", "draft_m", "depth_m", "stem", "radiation",
                  "viscous_roll_damping", "roll_tanks", "hydrostatics", "mesh"});
  if (!m) return std::nullopt;
  const std::size_t before = m->sink()->count();
  CheckType(*m, {"box", "wamit", "veres"});
  HullSpec spec;
  spec.type = m->String("type", Need::kRequired).value_or("box");
  BoxHull& hull = spec.box;
  hull.length_m = NumberIn(*m, "length_m", Need::kRequired, kPositive).value_or(0.0);
  hull.beam_m = NumberIn(*m, "beam_m", Need::kRequired, kPositive).value_or(0.0);
  hull.draft_m = NumberIn(*m, "draft_m", Need::kRequired, kPositive).value_or(0.0);
  hull.depth_m = NumberIn(*m, "depth_m", Need::kRequired, kPositive).value_or(0.0);
  // Values that failed to read are 0 here (and reported).
  if (hull.draft_m > 0 && hull.depth_m > 0 && !(hull.draft_m < hull.depth_m)) {
    m->Error("draft_m", "must be less than depth_m (" + Fmt(hull.depth_m) + " m) (got " +
                            Fmt(hull.draft_m) + " m): the deck would be under water");
  }
  const bool database = spec.type == "wamit" || spec.type == "veres";
  if (database) {
    spec.stem = m->String("stem", Need::kRequired).value_or("");
    // 1 % by default: the fits' time records then agree with the convolution within 1 %
    // (docs/radiation.md).
    spec.radiation.rational.target_error = 0.01;
    if (const auto r = m->Map("radiation", Need::kOptional,
                              {"target_error", "max_order", "omega_max_radps"})) {
      spec.radiation.rational.target_error =
          NumberIn(*r, "target_error", Need::kOptional, {0.0, false, 0.5, true})
              .value_or(spec.radiation.rational.target_error);
      spec.radiation.rational.max_order =
          static_cast<int>(NumberIn(*r, "max_order", Need::kOptional, Closed(2, 30))
                               .value_or(spec.radiation.rational.max_order));
      spec.radiation.omega_max_radps = NumberIn(*r, "omega_max_radps", Need::kOptional, kPositive)
                                           .value_or(spec.radiation.omega_max_radps);
    }
  } else {
    for (const char* key : {"stem", "radiation", "viscous_roll_damping", "roll_tanks"}) {
      if (m->Has(key)) m->Error(key, "only for a hull with a database (type: wamit or veres)");
    }
  }
  for (const char* key : {"viscous_roll_damping", "roll_tanks"}) {
    if (spec.type == "wamit" && m->Has(key)) m->Error(key, "only for type: veres");
  }
  if (const auto h = m->String("hydrostatics", Need::kOptional)) {
    if (*h != "linear" && *h != "nonlinear") {
      m->Error("hydrostatics", "must be linear or nonlinear (got '" + *h + "')");
    } else if (*h == "nonlinear" && database) {
      m->Error("hydrostatics",
               "nonlinear hydrostatics are for box and mesh hulls: a database's "
               "force RAOs already hold the Froude-Krylov force");
    }
    spec.nonlinear = *h == "nonlinear";
  }
  spec.mesh = m->String("mesh", Need::kOptional).value_or("");
  if (m->Has("mesh") && !spec.nonlinear) {
    m->Error("mesh", "a hull mesh is used by nonlinear hydrostatics: add hydrostatics: nonlinear");
  }
  spec.viscous_roll_damping = Flag(*m, "viscous_roll_damping").value_or(false);
  spec.tanks = Flag(*m, "roll_tanks").value_or(false);
  if (m->sink()->count() != before) return std::nullopt;
  return spec;
}

VesselEntry Loader::ReadVessel(const YAML::Node& node, const std::string& path,
                               const YAML::Mark& where) {
  VesselEntry out;
  const std::size_t before = sink_->count();
  const MapReader m(
      sink_, node, path, where,
      {"id", "hull", "position_m", "heading_deg", "mass_kg", "cog_m", "metacentric_height_m",
       "radii_of_gyration_m", "damping_ratio", "quadratic_damping", "mooring", "dp"});
  if (!m.valid()) return out;
  BoxVesselSpec spec;
  if (const auto id = ReadId(m, "vessel")) out.id = spec.id = *id;

  const std::optional<HullSpec> hull_spec = ReadHull(m);
  const std::optional<BoxHull> hull =
      hull_spec ? std::optional<BoxHull>(hull_spec->box) : std::nullopt;
  if (hull) spec.hull = *hull;
  const bool database = hull_spec && hull_spec->type != "box";
  const bool veres = hull_spec && hull_spec->type == "veres";
  // Mass properties: a box floats at its draft (mass rho L B T); WAMIT files carry no mass, so
  // it is required; VERES's own are used unless the scenario gives them (all three together).
  const auto mass = NumberIn(m, "mass_kg", Need::kOptional, kPositive);
  if (hull_spec && !database && m.Has("mass_kg")) {
    m.Error("mass_kg",
            "a box hull's mass is the displaced mass rho L B T; remove mass_kg or give "
            "a hydrodynamic database (type: wamit or veres)");
  }
  const Need mass_need = (veres && !m.Has("mass_kg")) ? Need::kOptional : Need::kRequired;
  if (hull_spec && hull_spec->type == "wamit" && !m.Has("mass_kg")) {
    m.Missing("mass_kg", "a WAMIT database carries no mass");
  }
  if (veres && !m.Has("mass_kg") && (m.Has("cog_m") || m.Has("radii_of_gyration_m"))) {
    m.Missing("mass_kg",
              "give mass_kg, cog_m and radii_of_gyration_m together, or none for "
              "VERES's own");
  }
  // The real hull's metacentric heights, when known, replace the box's (checked > 0 here).
  const auto gm = NumbersIn(m, "metacentric_height_m", Need::kOptional, 2, kPositive);
  if (gm) {
    spec.gm_t_m = (*gm)[0];
    spec.gm_l_m = (*gm)[1];
    if (database) {
      m.Error("metacentric_height_m",
              "the database's restoring gives the hydrostatics; remove "
              "metacentric_height_m");
    }
  }

  if (const auto cog = Vector3(m, "cog_m", mass_need)) {
    spec.p_VG = *cog;
    if (hull) {
      const double L = hull->length_m, B = hull->beam_m, T = hull->draft_m;
      if (std::abs(cog->x()) > L / 2) {
        m.Error("cog_m", "x = " + Fmt(cog->x()) +
                             " m lies outside the hull (|x| <= length_m / 2 = " + Fmt(L / 2) +
                             " m)");
      }
      if (std::abs(cog->y()) > B / 2) {
        m.Error("cog_m", "y = " + Fmt(cog->y()) +
                             " m lies outside the hull (|y| <= beam_m / 2 = " + Fmt(B / 2) + " m)");
      }
      if (cog->z() < -T) {
        m.Error("cog_m", "z = " + Fmt(cog->z()) +
                             " m is below the keel (z >= -draft_m = " + Fmt(-T) + " m)");
      } else if (!gm && !database) {
        // Box hydrostatics (as MakeBoxVessel): GM = KB + BM - KG, KB = T/2, KG = T + z_G.
        const double kg = T + cog->z();
        const double gm_t = T / 2 + B * B / (12 * T) - kg;
        const double gm_l = T / 2 + L * L / (12 * T) - kg;
        if (gm_t <= 0) {
          m.Error("cog_m", "the vessel is unstable in roll: GMt = KB + BMt - KG = " + Approx(gm_t) +
                               " m <= 0 with KG = draft_m + z = " + Approx(kg) +
                               " m; lower the centre of gravity below z = " +
                               Approx(gm_t + cog->z()) + " m");
        } else if (gm_l <= 0) {
          m.Error("cog_m", "the vessel is unstable in pitch: GMl = " + Approx(gm_l) + " m <= 0");
        }
      }
    }
  }
  if (const auto r = Vector3(m, "radii_of_gyration_m", mass_need, kPositive)) {
    spec.radii_of_gyration_m = *r;
  }
  // Additional damping as a fraction of critical. A box has no radiation damping: 5 % in every
  // DOF with restoring by default. A database gives the radiation damping: 5 % in roll only
  // (potential theory gives almost none there), none elsewhere.
  spec.damping_ratio =
      database ? Vec6(0, 0, 0, kDefaultDampingRatio, 0, 0) : Vec6::Constant(kDefaultDampingRatio);
  if (const auto z =
          NumbersIn(m, "damping_ratio", Need::kOptional, 6, Closed(0.0, kMaxDampingRatio))) {
    for (int i = 0; i < 6; ++i)
      spec.damping_ratio[i] = (*z)[static_cast<std::size_t>(i)];
  }
  Vec6 quadratic = Vec6::Zero();
  if (const auto q = NumbersIn(m, "quadratic_damping", Need::kOptional, 6, kNonNegative)) {
    for (int i = 0; i < 6; ++i)
      quadratic[i] = (*q)[static_cast<std::size_t>(i)];
    if (!database) m.Error("quadratic_damping", "only for a hull with a database (for now)");
  }
  if (const auto mooring =
          m.Map("mooring", Need::kOptional, {"surge_Npm", "sway_Npm", "yaw_Nmprad"})) {
    spec.mooring_stiffness =
        Vec3(NumberIn(*mooring, "surge_Npm", Need::kOptional, kNonNegative).value_or(0.0),
             NumberIn(*mooring, "sway_Npm", Need::kOptional, kNonNegative).value_or(0.0),
             NumberIn(*mooring, "yaw_Nmprad", Need::kOptional, kNonNegative).value_or(0.0));
  }
  // Dynamic positioning at the station.
  if (const auto dp = m.Map("dp", Need::kOptional,
                            {"bandwidth_radps", "damping_ratio", "max_thrust", "max_thrust_rate",
                             "filter_time_constant_s", "max_speed_mps", "max_yaw_rate_degps"})) {
    out.dp.enabled = true;
    const double wb =
        NumberIn(*dp, "bandwidth_radps", Need::kOptional, Closed(1e-3, 1.0)).value_or(0.06);
    const double zeta =
        NumberIn(*dp, "damping_ratio", Need::kOptional, Closed(0.3, 2.0)).value_or(0.7);
    out.dp_tuning.bandwidth_radps = Vec3::Constant(wb);
    out.dp_tuning.damping_ratio = Vec3::Constant(zeta);
    if (const auto t = NumbersIn(*dp, "max_thrust", Need::kRequired, 3, kPositive)) {
      out.dp.max_thrust = Vec3((*t)[0], (*t)[1], (*t)[2]);
    }
    if (const auto r = NumbersIn(*dp, "max_thrust_rate", Need::kOptional, 3, kNonNegative)) {
      out.dp.max_thrust_rate = Vec3((*r)[0], (*r)[1], (*r)[2]);
    }
    out.dp.filter_time_constant_s =
        NumberIn(*dp, "filter_time_constant_s", Need::kOptional, Closed(0.0, 60.0)).value_or(5.0);
    out.dp.reference.max_speed_mps =
        NumberIn(*dp, "max_speed_mps", Need::kOptional, kPositive).value_or(0.5);
    out.dp.reference.max_yaw_rate_radps =
        NumberIn(*dp, "max_yaw_rate_degps", Need::kOptional, kPositive).value_or(0.5) * kRadPerDeg;
  }
  // The station: where the vessel starts and what its mooring holds it to.
  if (const auto p = m.Numbers("position_m", Need::kOptional, 2)) {
    out.p_WV_station = Vec3((*p)[0], (*p)[1], 0.0);
  }
  out.yaw_station_rad =
      NumberIn(m, "heading_deg", Need::kOptional, Closed(-360, 360)).value_or(0.0) * kRadPerDeg;
  if (sink_->count() != before) return out;

  if (hull_spec->nonlinear) {
    if (hull_spec->mesh.empty()) {
      out.nonlinear = MakeBoxNonlinearHydrostatics(hull_spec->box);
    } else {
      const std::filesystem::path mesh_path(hull_spec->mesh);
      const std::string path =
          mesh_path.is_absolute() ? mesh_path.string() : (base_dir_ / mesh_path).string();
      auto mesh = scenarios::hydro::ReadHullMeshFile(path);
      std::string problem = mesh ? "" : mesh.error().ToString();
      if (mesh) problem = MakeMeshNonlinearHydrostatics(std::move(*mesh), 4.0, &out.nonlinear);
      if (!problem.empty()) {
        m.sink()->Add(MarkOr(m.Get("hull")["mesh"], m.MarkOf("hull")), m.PathOf("hull") + ".mesh",
                      problem);
        return out;
      }
    }
  }

  if (database) {
    // The database, relative to the scenario file.
    const std::filesystem::path stem_path(hull_spec->stem);
    const std::string stem =
        stem_path.is_absolute() ? stem_path.string() : (base_dir_ / stem_path).string();
    scenarios::hydro::DatabaseLoadOptions lo;
    lo.format =
        veres ? scenarios::hydro::DatabaseFormat::kVeres : scenarios::hydro::DatabaseFormat::kWamit;
    lo.water_density_kgpm3 = water_density_kgpm3_;
    lo.gravity_mps2 = gravity_mps2_;
    lo.water_depth_m = water_depth_m_;
    lo.veres_include_tanks = hull_spec->tanks;
    if (mass) {
      scenarios::hydro::MassProperties mp;
      mp.mass_kg = *mass;
      mp.p_VG_m = spec.p_VG;
      mp.inertia_G_kgm2 =
          (*mass * spec.radii_of_gyration_m.cwiseProduct(spec.radii_of_gyration_m)).asDiagonal();
      lo.mass = mp;
    }
    const auto hull_map = m.Map("hull", Need::kRequired,
                                {"type", "length_m", "beam_m", "draft_m", "depth_m", "stem",
                                 "radiation", "viscous_roll_damping", "roll_tanks"});
    auto loaded = scenarios::hydro::LoadHydroDatabase(stem, lo);
    if (!loaded) {
      hull_map->Error("stem", loaded.error().ToString());
      return out;
    }
    DatabaseVesselSpec d;
    d.id = spec.id;
    d.hull = spec.hull;
    d.database = std::make_shared<HydroDatabase>(std::move(loaded->database));
    d.damping_ratio = spec.damping_ratio;
    d.quadratic_damping = quadratic;
    d.mooring_stiffness = spec.mooring_stiffness;
    d.radiation = hull_spec->radiation;
    if (hull_spec->viscous_roll_damping) {
      d.extra_damping(3, 3) += loaded->viscous_roll_damping_Nmsprad;
    }
    // The vessel's mass properties as the database has them (for the deck checks and reports).
    const Mat6& m6 = d.database->mass;
    spec.p_VG = Vec3(m6(5, 1), m6(3, 2), m6(4, 0)) / m6(0, 0);
    out.database = std::move(d);
  }
  out.spec = spec;
  return out;
}

PayloadEntry Loader::ReadPayload(const YAML::Node& node, const std::string& path,
                                 const YAML::Mark& where) {
  PayloadEntry out;
  out.path = path;
  const std::size_t before = sink_->count();
  const MapReader m(sink_, node, path, where,
                    {"id", "shape", "mass_kg", "attachment_m", "initial"});
  if (!m.valid()) return out;
  if (const auto id = ReadId(m, "payload")) out.id = *id;
  std::optional<Vec3> size;
  if (const auto shape = m.Map("shape", Need::kRequired, {"type", "size_m"})) {
    CheckType(*shape, {"box"});
    size = Vector3(*shape, "size_m", Need::kRequired, kPositive);
  }
  if (const auto mass = NumberIn(m, "mass_kg", Need::kRequired, kPositive)) out.mass_kg = *mass;
  const auto attachment = Vector3(m, "attachment_m", Need::kOptional);
  if (size) {
    out.size_m = *size;
    out.p_LA = attachment.value_or(Vec3(0.0, 0.0, size->z() / 2));
  }
  // A resting start: on a vessel's deck (pose in V), on a ground box (pose in W) or on the world
  // (pose in W).
  if (const auto init = m.Map("initial", Need::kOptional, {"on", "position_m", "yaw_deg"})) {
    PayloadStart start;
    const std::size_t initial_before = sink_->count();
    const auto on = init->String("on", Need::kRequired);
    if (on && on->empty()) init->Error("on", "must be a vessel id, a ground box id or 'world'");
    const bool world = on && *on == "world";
    if (on && !on->empty() && !world) start.on = Ref{*on, LocOf(*init, "on")};
    if (const auto p = Numbers2Or3(*init, "position_m", Need::kRequired)) {
      start.x_m = (*p)[0];
      start.y_m = (*p)[1];
      if (p->size() == 3) start.z_m = (*p)[2];
      if (world && p->size() == 2) {
        init->Error("position_m",
                    "on: world needs the height: give [x, y, z] of the payload's centre in W");
      }
    }
    start.yaw_rad = NumberIn(*init, "yaw_deg", Need::kOptional, Closed(-kMaxSlewDeg, kMaxSlewDeg))
                        .value_or(0.0) *
                    kRadPerDeg;
    start.position_loc = LocOf(*init, "position_m");
    start.read_ok = sink_->count() == initial_before;
    out.start = start;
  }
  out.ok = sink_->count() == before;
  return out;
}

// The lowest point the jib tip reaches over the luff range [luff.min, luff.max] and the jib range
// [jib.min, jib.max], as the height above the boom foot z(l, j) = L_boom sin l + L_jib sin(l + j),
// and where. The minimum over the rectangle lies at a corner or on an edge: at a fixed luff where
// sin(l + j) = -1, at a fixed jib angle where dz/dl = (L_boom + L_jib cos j) cos l -
// L_jib sin j sin l = 0 (an interior minimum would need cos l = 0, i.e. |l| = 90 deg: an edge).
struct LowestJibTip {
  double z = std::numeric_limits<double>::infinity();
  double luff = 0.0;
  double jib = 0.0;
};

LowestJibTip FindLowestJibTip(double boom_m, double jib_m, const DriveLimits& luff,
                              const DriveLimits& jib) {
  LowestJibTip low;
  const auto consider = [&](double l, double j) {
    if (l < luff.min || l > luff.max || j < jib.min || j > jib.max) return;
    const double z = boom_m * std::sin(l) + jib_m * std::sin(l + j);
    if (z < low.z) low = {z, l, j};
  };
  constexpr double kPi = std::numbers::pi;
  for (const double l : {luff.min, luff.max}) {
    for (const double j : {jib.min, jib.max})
      consider(l, j);
    for (int k = -1; k <= 1; ++k)
      consider(l, -kPi / 2 - l + 2 * kPi * k);
  }
  for (const double j : {jib.min, jib.max}) {
    const double a = boom_m + jib_m * std::cos(j);
    const double b = jib_m * std::sin(j);
    if (a == 0.0 && b == 0.0) continue;
    const double l0 = std::atan2(a, b);
    for (int k = -2; k <= 2; ++k)
      consider(l0 + kPi * k, j);
  }
  return low;
}

// structure.house, structure.counterweight: a solid box. Its size and centre are needed only when
// it has mass.
std::optional<crane::BoxPart> ReadBoxPart(const MapReader& structure, std::string_view key,
                                          std::string_view frame = "C") {
  const auto m = structure.Map(key, Need::kOptional, {"mass_kg", "size_m", "center_m"});
  if (!m) return std::nullopt;
  const std::size_t before = m->sink()->count();
  const auto mass = NumberIn(*m, "mass_kg", Need::kRequired, Closed(0.0, kMaxPartMass_kg));
  const bool massive = mass && *mass > 0.0;
  const auto size = Vector3(*m, "size_m", Need::kOptional, kPositive);
  const auto center = Vector3(*m, "center_m", Need::kOptional);
  for (const char* needed : {"size_m", "center_m"}) {
    if (massive && !m->Has(needed)) {
      m->Missing(needed, std::string(key) + " has mass_kg " + Fmt(*mass) +
                             " > 0: its box needs size_m [x, y, z] and center_m [x, y, z] in " +
                             std::string(frame));
    }
  }
  if (m->sink()->count() != before || !mass) return std::nullopt;
  crane::BoxPart part;
  part.mass_kg = *mass;
  if (size) part.size_m = *size;
  if (center) part.p_center_m = *center;
  return part;
}

// structure.boom, structure.jib: a uniform beam; its section is needed only when it has mass.
struct BeamSection {
  double mass_kg = 0.0;
  double width_m = 0.0;
  double depth_m = 0.0;
};

std::optional<BeamSection> ReadBeamPart(const MapReader& structure, std::string_view key) {
  const auto m = structure.Map(key, Need::kOptional, {"mass_kg", "width_m", "depth_m"});
  if (!m) return std::nullopt;
  const std::size_t before = m->sink()->count();
  const auto mass = NumberIn(*m, "mass_kg", Need::kRequired, Closed(0.0, kMaxPartMass_kg));
  const bool massive = mass && *mass > 0.0;
  const auto width = NumberIn(*m, "width_m", Need::kOptional, kPositive);
  const auto depth = NumberIn(*m, "depth_m", Need::kOptional, kPositive);
  for (const char* needed : {"width_m", "depth_m"}) {
    if (massive && !m->Has(needed)) {
      m->Missing(needed, std::string(key) + " has mass_kg " + Fmt(*mass) +
                             " > 0: its section needs width_m and depth_m");
    }
  }
  if (m->sink()->count() != before || !mass) return std::nullopt;
  return BeamSection{*mass, width.value_or(0.0), depth.value_or(0.0)};
}

// Tonnes for messages: whole tonnes from 100 t (no exponent), else 4 significant digits.
std::string Tonnes(double kg) {
  const double t = kg / 1e3;
  return std::abs(t) >= 100 ? std::to_string(std::llround(t)) : Approx(t);
}

// The mass of a crane's structure (0 for a massless crane).
double StructureMass_kg(const CraneModel& c) {
  if (c.kind == CraneKind::kGantry) {
    const GantryGeometry& g = c.gantry;
    return g.girder_mass_kg + 2.0 * g.leg_mass_kg + g.trolley.mass_kg;
  }
  const CraneStructure& s = c.structure;
  return s.house.mass_kg + s.counterweight.mass_kg + s.boom_mass_kg +
         (c.has_jib ? s.jib_mass_kg : 0.0);
}

std::optional<AngleDrive> Loader::ReadAngleDrive(const MapReader& crane, std::string_view key,
                                                 bool limits_required, double abs_limit_deg) {
  const auto m = crane.Map(key, Need::kRequired, kAngleDriveKeys);
  if (!m) return std::nullopt;
  return ReadAngleDriveKeys(*m, limits_required, abs_limit_deg);
}

std::optional<AngleDrive> Loader::ReadAngleDriveKeys(const MapReader& m, bool limits_required,
                                                     double abs_limit_deg) {
  const std::size_t before = sink_->count();
  const Range angles = Closed(-abs_limit_deg, abs_limit_deg);
  const auto initial = NumberIn(m, "initial_deg", Need::kRequired, angles);
  const Need limit_need = limits_required ? Need::kRequired : Need::kOptional;
  const auto lo = NumberIn(m, "min_deg", limit_need, angles);
  const auto hi = NumberIn(m, "max_deg", limit_need, angles);
  if (!limits_required && m.Has("min_deg") != m.Has("max_deg")) {
    m.Missing(m.Has("min_deg") ? "max_deg" : "min_deg",
              "min_deg and max_deg are given together, or neither for unlimited rotation");
  }
  if (lo && hi) {
    if (!(*lo < *hi)) {
      m.Error("max_deg", "must be greater than min_deg (" + Fmt(*lo) + ") (got " + Fmt(*hi) + ")");
    } else if (initial && (*initial < *lo || *initial > *hi)) {
      m.Error("initial_deg", "must be within [min_deg, max_deg] = [" + Fmt(*lo) + ", " + Fmt(*hi) +
                                 "] (got " + Fmt(*initial) + ")");
    }
  }
  const auto speed = NumberIn(m, "max_speed_degps", Need::kRequired, kPositive);
  const auto accel = NumberIn(m, "max_accel_degps2", Need::kRequired, kPositive);
  if (sink_->count() != before || !initial || !speed || !accel) return std::nullopt;
  AngleDrive d;
  d.initial_rad = *initial * kRadPerDeg;
  d.limits.max_speed = *speed * kRadPerDeg;
  d.limits.max_accel = *accel * kRadPerDeg;
  d.limits.limited = lo && hi;
  if (d.limits.limited) {
    d.limits.min = *lo * kRadPerDeg;
    d.limits.max = *hi * kRadPerDeg;
  }
  d.min_loc = LocOf(m, "min_deg");
  d.max_loc = LocOf(m, "max_deg");
  return d;
}

void Loader::ReadJib(const MapReader& crane, const std::optional<Vec3>& foot,
                     const std::optional<double>& boom, const std::optional<AngleDrive>& luff,
                     CraneEntry* out) {
  std::vector<std::string> keys = kAngleDriveKeys;
  keys.emplace_back("length_m");
  const auto m = crane.Map("jib", Need::kOptional, std::move(keys));
  if (!m) return;
  const auto length = NumberIn(*m, "length_m", Need::kRequired, kPositive);
  const auto drive = ReadAngleDriveKeys(*m, true, kMaxJibDeg);
  if (!length || !drive) return;
  CraneModel& c = out->crane;
  c.has_jib = true;
  c.jib_length_m = *length;
  c.jib = drive->limits;
  out->initial.jib_rad = drive->initial_rad;
  // Like the boom tip, the jib tip must stay above the crane base plane over the whole luff and
  // jib ranges (a boom tip below it is reported at luff.min_deg).
  if (!foot || !boom || !luff || foot->z() + *boom * std::sin(luff->limits.min) <= 0) return;
  const LowestJibTip low = FindLowestJibTip(*boom, *length, luff->limits, c.jib);
  const double tip_z = foot->z() + low.z;
  if (tip_z > 0) return;
  const Loc& at = low.jib == c.jib.max ? drive->max_loc : drive->min_loc;
  sink_->Add(at.mark, at.key,
             "at luff " + Approx(low.luff / kRadPerDeg) + " deg and jib " +
                 Approx(low.jib / kRadPerDeg) + " deg the jib tip is " + Approx(-tip_z) +
                 " m below the crane base (boom_foot_m z + boom_length_m * sin(luff) + "
                 "jib.length_m * sin(luff + jib) must be > 0 over the luff and jib ranges); "
                 "narrow the jib's range or raise luff.min_deg");
}

void Loader::ReadStructure(const MapReader& crane, CraneEntry* out) {
  const auto m = crane.Map("structure", Need::kOptional, {"house", "counterweight", "boom", "jib"});
  if (!m) return;
  out->structure_loc = LocOf(crane, "structure");
  CraneStructure& s = out->crane.structure;
  if (const auto house = ReadBoxPart(*m, "house")) s.house = *house;
  if (const auto counterweight = ReadBoxPart(*m, "counterweight")) s.counterweight = *counterweight;
  if (const auto boom = ReadBeamPart(*m, "boom")) {
    s.boom_mass_kg = boom->mass_kg;
    s.boom_width_m = boom->width_m;
    s.boom_depth_m = boom->depth_m;
  }
  if (!m->Has("jib")) return;
  if (!crane.Has("jib")) {
    m->Error("jib",
             "structure.jib is the knuckle jib's mass and section, and this crane has no jib: add "
             "jib: {length_m, initial_deg, min_deg, max_deg, max_speed_degps, max_accel_degps2}, "
             "or remove structure.jib");
    return;
  }
  if (const auto jib = ReadBeamPart(*m, "jib")) {
    s.jib_mass_kg = jib->mass_kg;
    s.jib_width_m = jib->width_m;
    s.jib_depth_m = jib->depth_m;
  }
}

std::optional<Hoist> Loader::ReadHoist(const MapReader& crane) {
  const auto m = crane.Map(
      "hoist", Need::kRequired,
      {"initial_paid_out_m", "min_paid_out_m", "max_paid_out_m", "max_speed_mps", "max_accel_mps2",
       "falls", "power_kW", "brake_capacity_N", "efficiency", "drum_equivalent_mass_kg"});
  if (!m) return std::nullopt;
  const std::size_t before = sink_->count();
  // Required unless the payload starts resting (checked in Load, where that is known).
  const auto initial = NumberIn(*m, "initial_paid_out_m", Need::kOptional, kPositive);
  const auto lo = NumberIn(*m, "min_paid_out_m", Need::kRequired, kPositive);
  const auto hi = NumberIn(*m, "max_paid_out_m", Need::kRequired, kPositive);
  if (lo && hi) {
    if (!(*lo < *hi)) {
      m->Error("max_paid_out_m",
               "must be greater than min_paid_out_m (" + Fmt(*lo) + ") (got " + Fmt(*hi) + ")");
    } else if (initial && (*initial < *lo || *initial > *hi)) {
      m->Error("initial_paid_out_m", "must be within [min_paid_out_m, max_paid_out_m] = [" +
                                         Fmt(*lo) + ", " + Fmt(*hi) + "] (got " + Fmt(*initial) +
                                         ")");
    }
  }
  const auto speed = NumberIn(*m, "max_speed_mps", Need::kRequired, kPositive);
  const auto accel = NumberIn(*m, "max_accel_mps2", Need::kRequired, kPositive);
  Hoist h;
  if (const auto falls = m->Integer("falls", Need::kOptional)) {
    if (*falls < 1 || *falls > kMaxFalls) {
      m->Error("falls", "must be an integer in [1, " + std::to_string(kMaxFalls) + "] (got " +
                            std::to_string(*falls) + ")");
    } else {
      h.falls = static_cast<int>(*falls);
    }
  }
  h.efficiency = NumberIn(*m, "efficiency", Need::kOptional, {0.0, false, 1.0, true}).value_or(1.0);
  const auto power_kW = NumberIn(*m, "power_kW", Need::kOptional, kPositive);
  const auto brake = NumberIn(*m, "brake_capacity_N", Need::kOptional, kPositive);
  const auto drum = NumberIn(*m, "drum_equivalent_mass_kg", Need::kOptional, kPositive);
  if (sink_->count() != before || !lo || !hi || !speed || !accel) return std::nullopt;
  h.winch = rigging::MakeWinch(*speed, *accel, *lo, *hi);  // a brake that always holds
  if (power_kW) h.winch.power_W = *power_kW * 1e3;
  if (brake) h.winch.brake_capacity_N = *brake;
  if (drum) h.winch.drum_equivalent_mass_kg = *drum;
  h.initial_m = initial;
  h.initial_loc = LocOf(*m, "initial_paid_out_m");
  h.mapping_loc = {m->mark(), m->PathOf("initial_paid_out_m")};
  return h;
}

std::optional<RiggingEntry> Loader::ReadRigging(const MapReader& crane) {
  const auto m = crane.Map("rigging", Need::kOptional, {"attachment_m", "hook_mass_kg", "slings"});
  if (!m) return std::nullopt;
  const std::size_t before = sink_->count();
  RiggingEntry r;
  r.loc = LocOf(crane, "rigging");
  r.attachment = Vector3(*m, "attachment_m", Need::kOptional);
  const bool hook = m->Has("hook_mass_kg") || m->Has("slings");
  if (m->Has("attachment_m") && hook) {
    m->Error("attachment_m",
             "give either attachment_m (a single wire to that point) or hook_mass_kg and slings "
             "(a hook block with slings), not both");
  } else if (!m->Has("attachment_m") && !hook) {
    m->Missing("attachment_m",
               "rigging is either attachment_m: [x, y, z] (a single wire to that point in L) or "
               "hook_mass_kg and slings (a hook block with slings)");
  }
  if (hook) {
    r.hook = true;
    r.hook_mass_kg = NumberIn(*m, "hook_mass_kg", Need::kRequired, kPositive).value_or(0.0);
    if (const auto sl =
            m->Map("slings", Need::kRequired, {"length_m", "ea_N", "ca_Ns", "padeyes_m"})) {
      r.sling_length_m = NumberIn(*sl, "length_m", Need::kRequired, kPositive).value_or(0.0);
      r.length_loc = LocOf(*sl, "length_m");
      const auto ea = NumberIn(*sl, "ea_N", Need::kRequired, kPositive);
      r.sling_ea_N = ea.value_or(0.0);
      r.sling_ca_Ns = NumberIn(*sl, "ca_Ns", Need::kOptional, kNonNegative)
                          .value_or(kDefaultWireDampingFactor * r.sling_ea_N);
      if (const auto pads = Points(*sl, "padeyes_m", Need::kOptional, 1,
                                   static_cast<std::size_t>(rigging::kMaxSlings))) {
        r.padeyes = *pads;
      }
    }
  }
  if (sink_->count() != before) return std::nullopt;
  return r;
}

void Loader::ReadControl(const MapReader& crane, const std::optional<Hoist>& hoist,
                         crane_control::CraneControlModel* control) {
  const auto m =
      crane.Map("control", Need::kOptional,
                {"load_chart", "derating", "lmi", "aops", "mops", "ahc", "constant_tension"});
  if (!m) return;
  const std::size_t before = sink_->count();
  crane_control::CraneControlModel c;
  // Load chart (optional: without one the crane has no load-moment indicator): SWL in kg at each
  // radius, in N in the model.
  if (const auto chart = m->Map("load_chart", Need::kOptional, {"radius_m", "capacity_kg"})) {
    const auto r = NumberListIn(*chart, "radius_m", Need::kRequired, kNonNegative);
    const auto cap = NumberListIn(*chart, "capacity_kg", Need::kRequired, kNonNegative);
    if (r) StrictlyIncreasing(*chart, "radius_m", *r);
    if (r && cap && r->size() != cap->size()) {
      chart->Error("capacity_kg", "has " + std::to_string(cap->size()) + " values for the " +
                                      std::to_string(r->size()) +
                                      " radii of radius_m; give one capacity per radius");
    }
    if (r && cap) {
      crane_control::LoadChart lc;
      lc.configuration = "main";
      lc.radius_m = *r;
      for (const double kg : *cap)
        lc.capacity_N.push_back(kg * gravity_mps2_);
      c.charts.push_back(std::move(lc));
    }
  }
  if (const auto d = m->Map("derating", Need::kOptional, {"hs_m", "factor"})) {
    const auto hs = NumberListIn(*d, "hs_m", Need::kRequired, kNonNegative);
    const auto f = NumberListIn(*d, "factor", Need::kRequired, Closed(0.0, 1.0));
    if (hs) StrictlyIncreasing(*d, "hs_m", *hs);
    if (hs && f && hs->size() != f->size()) {
      d->Error("factor", "has " + std::to_string(f->size()) + " values for the " +
                             std::to_string(hs->size()) +
                             " wave heights of hs_m; give one factor per height");
    }
    if (hs && f) c.derating = {*hs, *f};
  }
  if (const auto lmi =
          m->Map("lmi", Need::kOptional, {"thresholds", "hysteresis", "cutout_level"})) {
    if (const auto t = NumbersIn(*lmi, "thresholds", Need::kOptional,
                                 static_cast<std::size_t>(crane_control::kLmiLevels), kPositive)) {
      if (StrictlyIncreasing(*lmi, "thresholds", *t)) {
        for (int k = 0; k < crane_control::kLmiLevels; ++k)
          c.lmi.threshold[static_cast<std::size_t>(k)] = (*t)[static_cast<std::size_t>(k)];
      }
    }
    if (const auto h = NumberIn(*lmi, "hysteresis", Need::kOptional, kNonNegative)) {
      if (!(*h < c.lmi.threshold[0])) {
        lmi->Error("hysteresis", "must be less than the first threshold (" +
                                     Fmt(c.lmi.threshold[0]) + ") (got " + Fmt(*h) + ")");
      }
      c.lmi.hysteresis = *h;
    }
    if (const auto level = lmi->Integer("cutout_level", Need::kOptional)) {
      if (*level < 0 || *level >= crane_control::kLmiLevels) {
        lmi->Error("cutout_level",
                   "must be 0 (warning), 1 (limit) or 2 (overload): the index of the threshold "
                   "at which hoisting up and luffing down are cut out (got " +
                       std::to_string(*level) + ")");
      } else {
        c.lmi.cutout_level = static_cast<int>(*level);
      }
    }
  }
  if (const auto a = m->Map("aops", Need::kOptional,
                            {"set_point_N", "gain_mps_per_N", "max_render_speed_mps"})) {
    c.aops.enabled = true;
    c.aops.set_point_N = NumberIn(*a, "set_point_N", Need::kRequired, kPositive).value_or(0.0);
    c.aops.gain_mps_per_N =
        NumberIn(*a, "gain_mps_per_N", Need::kRequired, kPositive).value_or(0.0);
    c.aops.max_render_speed_mps =
        NumberIn(*a, "max_render_speed_mps", Need::kRequired, kPositive).value_or(0.0);
  }
  if (const auto a =
          m->Map("mops", Need::kOptional, {"set_point_N", "gain_mps_per_N", "max_speed_mps"})) {
    c.has_mops = true;
    c.mops.set_point_N = NumberIn(*a, "set_point_N", Need::kRequired, kNonNegative).value_or(0.0);
    c.mops.gain_mps_per_N =
        NumberIn(*a, "gain_mps_per_N", Need::kRequired, kPositive).value_or(0.0);
    c.mops.max_speed_mps = NumberIn(*a, "max_speed_mps", Need::kRequired, kPositive).value_or(0.0);
  }
  // A hoist's line speed and acceleration bound what the control systems may ask of it.
  auto within_hoist = [&](const MapReader& sub, std::string_view key, double v, double limit,
                          const char* hoist_key) {
    if (hoist && v > limit) {
      sub.Error(key, "must be at most the hoist's " + std::string(hoist_key) + " (" + Fmt(limit) +
                         ") (got " + Fmt(v) + ")");
    }
  };
  if (const auto a = m->Map("ahc", Need::kOptional,
                            {"max_speed_mps", "max_accel_mps2", "stroke_m", "position_gain_per_s",
                             "accel_lookahead_s", "accel_filter_s", "operator_speed_mps"})) {
    c.has_ahc = true;
    crane_control::AhcModel& h = c.ahc;
    h.max_speed_mps = NumberIn(*a, "max_speed_mps", Need::kRequired, kPositive).value_or(0.0);
    h.max_accel_mps2 = NumberIn(*a, "max_accel_mps2", Need::kRequired, kPositive).value_or(0.0);
    h.stroke_m = NumberIn(*a, "stroke_m", Need::kRequired, kPositive).value_or(0.0);
    h.position_gain_per_s = NumberIn(*a, "position_gain_per_s", Need::kOptional, kNonNegative)
                                .value_or(h.position_gain_per_s);
    h.accel_lookahead_s = NumberIn(*a, "accel_lookahead_s", Need::kOptional, kNonNegative)
                              .value_or(h.accel_lookahead_s);
    h.accel_filter_s =
        NumberIn(*a, "accel_filter_s", Need::kOptional, kPositive).value_or(h.accel_filter_s);
    h.operator_speed_mps = NumberIn(*a, "operator_speed_mps", Need::kOptional, kNonNegative)
                               .value_or(h.operator_speed_mps);
    if (hoist) {
      within_hoist(*a, "max_speed_mps", h.max_speed_mps, hoist->winch.max_line_speed_mps,
                   "max_speed_mps");
      within_hoist(*a, "max_accel_mps2", h.max_accel_mps2, hoist->winch.max_accel_mps2,
                   "max_accel_mps2");
    }
  }
  if (const auto t = m->Map("constant_tension", Need::kOptional,
                            {"set_point_N", "kp_mps_per_N", "ki_mps_per_Ns",
                             "tip_velocity_feedforward", "max_speed_mps", "max_accel_mps2"})) {
    c.has_constant_tension = true;
    crane_control::ConstantTensionModel& ct = c.constant_tension;
    ct.set_point_N = NumberIn(*t, "set_point_N", Need::kOptional, kNonNegative).value_or(0.0);
    ct.kp_mps_per_N = NumberIn(*t, "kp_mps_per_N", Need::kRequired, kPositive).value_or(0.0);
    ct.ki_mps_per_Ns = NumberIn(*t, "ki_mps_per_Ns", Need::kOptional, kNonNegative).value_or(0.0);
    ct.tip_velocity_feedforward =
        NumberIn(*t, "tip_velocity_feedforward", Need::kOptional, Closed(0.0, 1.0)).value_or(0.0);
    ct.max_speed_mps = NumberIn(*t, "max_speed_mps", Need::kRequired, kPositive).value_or(0.0);
    ct.max_accel_mps2 = NumberIn(*t, "max_accel_mps2", Need::kRequired, kPositive).value_or(0.0);
    if (hoist) {
      within_hoist(*t, "max_speed_mps", ct.max_speed_mps, hoist->winch.max_line_speed_mps,
                   "max_speed_mps");
      within_hoist(*t, "max_accel_mps2", ct.max_accel_mps2, hoist->winch.max_accel_mps2,
                   "max_accel_mps2");
    }
  }
  if (sink_->count() != before) return;
  // Whatever the checks above let through that rt_core still rejects.
  if (const std::string e = crane_control::CheckCraneControlModel(c); !e.empty()) {
    crane.Error("control", e);
    return;
  }
  *control = std::move(c);
}

void Loader::ReadBoomCrane(const MapReader& m, CraneEntry* out) {
  CraneModel& c = out->crane;
  const auto foot = Vector3(m, "boom_foot_m", Need::kRequired);
  if (foot) c.p_CF = *foot;
  const auto boom = NumberIn(m, "boom_length_m", Need::kRequired, kPositive);
  if (boom) c.boom_length_m = *boom;

  if (const auto slew = ReadAngleDrive(m, "slew", false, kMaxSlewDeg)) {
    c.slew = slew->limits;
    out->initial.slew_rad = slew->initial_rad;
  }
  const auto luff = ReadAngleDrive(m, "luff", true, kMaxLuffDeg);
  if (luff) {
    c.luff = luff->limits;
    out->initial.luff_rad = luff->initial_rad;
    if (foot && boom) {
      // The boom tip must stay above the crane base plane over the whole luff range.
      const double tip_z = foot->z() + *boom * std::sin(luff->limits.min);
      if (tip_z <= 0) {
        std::string message = "at min_deg the boom tip is " + Approx(-tip_z) +
                              " m below the crane base (boom_foot_m z + boom_length_m * "
                              "sin(min_deg) must be > 0)";
        if (std::abs(foot->z()) < *boom) {
          message += "; min_deg must be > " + Approx(std::asin(-foot->z() / *boom) / kRadPerDeg);
        }
        sink_->Add(luff->min_loc.mark, luff->min_loc.key, std::move(message));
      }
    }
  }
  ReadJib(m, foot, boom, luff, out);
  ReadStructure(m, out);
}

std::optional<LinearDrive> Loader::ReadLinearDrive(const MapReader& crane, std::string_view key) {
  const auto m = crane.Map(key, Need::kRequired, kLinearDriveKeys);
  if (!m) return std::nullopt;
  const std::size_t before = sink_->count();
  const Range positions = Closed(-kMaxRail_m, kMaxRail_m);
  const auto initial = NumberIn(*m, "initial_m", Need::kRequired, positions);
  const auto lo = NumberIn(*m, "min_m", Need::kRequired, positions);
  const auto hi = NumberIn(*m, "max_m", Need::kRequired, positions);
  if (lo && hi) {
    if (!(*lo < *hi)) {
      m->Error("max_m", "must be greater than min_m (" + Fmt(*lo) + ") (got " + Fmt(*hi) + ")");
    } else if (initial && (*initial < *lo || *initial > *hi)) {
      m->Error("initial_m", "must be within [min_m, max_m] = [" + Fmt(*lo) + ", " + Fmt(*hi) +
                                "] (got " + Fmt(*initial) + ")");
    }
  }
  const auto speed = NumberIn(*m, "max_speed_mps", Need::kRequired, kPositive);
  const auto accel = NumberIn(*m, "max_accel_mps2", Need::kRequired, kPositive);
  if (sink_->count() != before || !initial || !lo || !hi || !speed || !accel) return std::nullopt;
  LinearDrive d;
  d.initial_m = *initial;
  d.limits = {*speed, *accel, *lo, *hi, true};
  d.min_loc = LocOf(*m, "min_m");
  d.max_loc = LocOf(*m, "max_m");
  return d;
}

std::optional<GantryGeometry> Loader::ReadGantry(const MapReader& crane,
                                                 const std::string& on_portal) {
  const auto m = crane.Map("gantry", Need::kRequired,
                           {"span_m", "height_m", "girder", "legs", "trolley", "hoist_point_m"});
  if (!m) return std::nullopt;
  const std::size_t before = sink_->count();
  GantryGeometry g;
  const bool portal = !on_portal.empty();
  if (portal) {
    // A trolley on another crane's portal: the span, girder and legs are that crane's.
    if (m->Has("span_m")) {
      m->Error("span_m",
               on_portal + "the span is that crane's gantry.span_m (inherited); remove span_m");
    }
    for (const std::string part : {"girder", "legs"}) {
      if (!m->Has(part)) continue;
      m->Error(part, on_portal +
                         "the portal's girder and legs, and their masses, are that crane's (its "
                         "gantry." +
                         part + "); remove " + part);
    }
  } else {
    g.span_m = NumberIn(*m, "span_m", Need::kRequired, kPositive).value_or(0.0);
  }
  g.height_m = NumberIn(*m, "height_m", Need::kRequired, kPositive).value_or(0.0);
  // The portal: a girder across the span at height_m on two legs (massless when left out).
  if (portal) {
    // (reported above)
  } else if (const auto girder = ReadBeamPart(*m, "girder")) {
    g.girder_mass_kg = girder->mass_kg;
    g.girder_width_m = girder->width_m;
    g.girder_depth_m = girder->depth_m;
  }
  if (const auto legs =
          portal ? std::nullopt : m->Map("legs", Need::kOptional, {"mass_kg", "width_m"})) {
    const auto mass = NumberIn(*legs, "mass_kg", Need::kRequired, Closed(0.0, kMaxPartMass_kg));
    const auto width = NumberIn(*legs, "width_m", Need::kOptional, kPositive);
    if (mass && *mass > 0.0 && !legs->Has("width_m")) {
      legs->Missing("width_m", "legs have mass_kg " + Fmt(*mass) +
                                   " > 0 (each): their square section needs width_m");
    }
    g.leg_mass_kg = mass.value_or(0.0);
    g.leg_width_m = width.value_or(0.0);
  }
  if (const auto trolley = ReadBoxPart(*m, "trolley", "the trolley frame")) g.trolley = *trolley;
  if (const auto p = Vector3(*m, "hoist_point_m", Need::kRequired)) {
    g.p_hoist_m = *p;
    // The hoist rope leaves the trolley above the rails (C's x-y plane), as a boom tip stays
    // above its crane's base.
    if (g.height_m > 0.0 && !(g.height_m + p->z() > 0.0)) {
      m->Error("hoist_point_m",
               "the hoist point is " + Approx(-(g.height_m + p->z())) +
                   " m below the rails (height_m + hoist_point_m z must be > 0; the trolley "
                   "frame is at height_m above the rails)");
    }
  }
  if (sink_->count() != before) return std::nullopt;
  return g;
}

void Loader::CheckTrolleyInSpan(const LinearDrive& trolley, double span_m,
                                const std::string& span) {
  const double half = span_m / 2;
  const auto check = [&](double v, const Loc& at, const char* key) {
    if (std::abs(v) <= half) return;
    sink_->Add(at.mark, at.key,
               "the trolley runs on the girder between the legs: |" + std::string(key) +
                   "| must be at most " + span + " / 2 = " + Fmt(half) + " m (got " + Fmt(v) + ")");
  };
  check(trolley.limits.min, trolley.min_loc, "min_m");
  check(trolley.limits.max, trolley.max_loc, "max_m");
}

void Loader::ReadGantryCrane(const MapReader& m, CraneEntry* out) {
  CraneModel& c = out->crane;
  c.kind = CraneKind::kGantry;
  const bool portal = !out->on_portal.empty();
  const std::optional<GantryGeometry> g = ReadGantry(m, out->on_portal);
  if (g) c.gantry = *g;
  out->structure_loc = LocOf(m, "gantry");
  if (portal) {
    // The portal's travel drive is its owner's: it moves both trolleys (travel limits left
    // default, unused by rt_core).
    if (m.Has("travel")) {
      m.Error("travel", out->on_portal +
                            "the portal's travel drive (and initial travel) is that crane's, "
                            "and moves both trolleys; remove travel");
    }
  } else if (const auto travel = ReadLinearDrive(m, "travel")) {
    c.travel = travel->limits;
    out->initial.travel_m = travel->initial_m;
  }
  out->trolley = ReadLinearDrive(m, "trolley");
  if (!out->trolley) return;
  c.trolley = out->trolley->limits;
  out->initial.trolley_m = out->trolley->initial_m;
  // The trolley runs on the girder between the legs (on a shared portal: checked in Load, with
  // the owner's span).
  if (g && !portal) CheckTrolleyInSpan(*out->trolley, g->span_m);
}

CraneEntry Loader::ReadCrane(const YAML::Node& node, const std::string& path,
                             const YAML::Mark& where) {
  CraneEntry out;
  out.path = path;
  const std::size_t before = sink_->count();
  const MapReader m(sink_, node, path, where,
                    {"id", "kind", "vessel", "base", "boom_foot_m", "boom_length_m", "slew", "luff",
                     "jib", "structure", "gantry", "travel", "trolley", "portal", "hoist", "wire",
                     "rigging", "control", "payload"});
  if (!m.valid()) return out;
  CraneModel& c = out.crane;
  if (const auto id = ReadId(m, "crane")) out.id = c.id = *id;
  const std::size_t before_kind = sink_->count();
  const auto kind = m.String("kind", Need::kOptional);
  const bool gantry = kind && *kind == "gantry";
  out.kind_ok = sink_->count() == before_kind && (!kind || gantry || *kind == "boom");
  // A gantry crane's trolley on another gantry crane's portal: the rails (base) and the vessel
  // are that crane's.
  if (gantry && m.Has("portal")) {
    out.portal = ReadRef(m, "portal");
    out.on_portal = out.portal ? "this crane's trolley runs on the portal of crane '" +
                                     out.portal->id + "' (portal: " + out.portal->id + "): "
                               : "this crane's trolley runs on another crane's portal: ";
  }
  out.payload = ReadRef(m, "payload");
  if (!out.on_portal.empty()) {
    for (const char* key : {"base", "vessel"}) {
      if (!m.Has(key)) continue;
      m.Error(key, out.on_portal + "the portal's rails (base) and vessel are that crane's " +
                       "(inherited); remove " + key);
    }
  } else {
    out.vessel = ReadRef(m, "vessel");
    if (const auto base = m.Map("base", Need::kRequired, {"position_m", "yaw_deg"})) {
      if (const auto p = Vector3(*base, "position_m", Need::kRequired)) c.X_VC.p_AB = *p;
      const auto yaw =
          NumberIn(*base, "yaw_deg", Need::kOptional, Closed(-kMaxSlewDeg, kMaxSlewDeg));
      c.X_VC.q_AB = Quat(Eigen::AngleAxisd(yaw.value_or(0.0) * kRadPerDeg, Vec3::UnitZ()));
      out.base_loc = LocOf(*base, "position_m");
    }
  }
  // kind: boom (the default) or gantry; each kind's own keys, and none of the other's.
  if (kind && *kind != "boom" && !gantry) {
    m.Error("kind", "unsupported crane kind '" + *kind +
                        "'; a crane is boom (a slewing, luffing boom crane, the default) or "
                        "gantry (a goliath crane: a portal travelling on rails, a trolley across "
                        "its girder)");
  } else if (gantry) {
    for (const KindKey& k : kBoomOnlyKeys) {
      if (m.Has(k.key)) {
        m.Error(k.key, std::string("not a key of a gantry crane (kind: gantry): a gantry crane ") +
                           k.what + "; remove " + k.key);
      }
    }
    ReadGantryCrane(m, &out);
  } else {
    for (const KindKey& k : kGantryOnlyKeys) {
      if (m.Has(k.key)) {
        m.Error(k.key, std::string(k.key) + " (" + k.what +
                           ") is only for a gantry crane (kind: gantry); this crane is a boom "
                           "crane (the default kind), driven by slew and luff: add kind: gantry, "
                           "or remove " +
                           k.key);
      }
    }
    ReadBoomCrane(m, &out);
  }
  out.hoist = ReadHoist(m);
  if (out.hoist) {
    c.rigging.winch = out.hoist->winch;
    c.rigging.wire.n_falls = out.hoist->falls;
    c.rigging.wire.efficiency = out.hoist->efficiency;
    // <= 0: "just taut" (a resting payload; required otherwise, checked in Load).
    out.initial.paid_out_m = out.hoist->initial_m.value_or(0.0);
    out.paid_out_loc = out.hoist->initial_loc;
  }
  if (const auto wire =
          m.Map("wire", Need::kRequired, {"ea_N", "ca_Ns", "mass_kgpm", "fixed_length_m"})) {
    if (const auto ea = NumberIn(*wire, "ea_N", Need::kRequired, kPositive)) {
      c.rigging.wire.ea_N = *ea;
      c.rigging.wire.ca_Ns = NumberIn(*wire, "ca_Ns", Need::kOptional, kNonNegative)
                                 .value_or(kDefaultWireDampingFactor * *ea);
    } else {
      NumberIn(*wire, "ca_Ns", Need::kOptional, kNonNegative);
    }
    c.rigging.wire.mass_per_length_kgpm =
        NumberIn(*wire, "mass_kgpm", Need::kOptional, kNonNegative).value_or(0.0);
    c.rigging.wire.fixed_length_m =
        NumberIn(*wire, "fixed_length_m", Need::kOptional, kNonNegative).value_or(0.0);
    out.wire_loc = LocOf(m, "wire");
  }
  out.rig = ReadRigging(m);
  out.has_rigging = m.Has("rigging");
  if (out.rig && !out.payload) {
    sink_->Add(out.rig->loc.mark, out.rig->loc.key,
               "rigging says how the hook is rigged to the crane's payload, and this crane has "
               "none: add payload: <id>, or remove rigging");
  }
  ReadControl(m, out.hoist, &c.control);
  out.control_loc = LocOf(m, "control");
  out.ok = sink_->count() == before;
  return out;
}

void Loader::CheckUniqueIds() {
  std::vector<IdUse> sorted = ids_;
  std::stable_sort(sorted.begin(), sorted.end(), [](const IdUse& a, const IdUse& b) {
    return std::pair(a.mark.line, a.mark.column) < std::pair(b.mark.line, b.mark.column);
  });
  std::map<std::string, const IdUse*> first;
  for (const IdUse& use : sorted) {
    const auto [it, inserted] = first.emplace(use.id, &use);
    if (inserted) continue;
    sink_->Add(use.mark, use.path + ".id",
               "duplicate id '" + use.id + "': already used by " + it->second->kind + " " +
                   it->second->path + " (line " + std::to_string(it->second->mark.line + 1) +
                   "); ids are unique across vessels, cranes, payloads and ground boxes");
  }
}

int Loader::Resolve(const Ref& ref, const std::string& kind, const std::vector<std::string>& ids) {
  for (std::size_t i = 0; i < ids.size(); ++i) {
    if (ids[i] == ref.id) return static_cast<int>(i);
  }
  for (const IdUse& use : ids_) {
    if (use.id == ref.id && use.kind == kind) return -1;  // defined but erroneous: reported there
  }
  std::vector<std::string> known;
  std::copy_if(ids.begin(), ids.end(), std::back_inserter(known),
               [](const std::string& id) { return !id.empty(); });
  std::string message = "no " + kind + " has the id '" + ref.id + "'";
  const auto other =
      std::find_if(ids_.begin(), ids_.end(), [&](const IdUse& use) { return use.id == ref.id; });
  if (other != ids_.end()) {
    message += " ('" + ref.id + "' is the id of " + other->kind + " " + other->path + ")";
  } else if (known.empty()) {
    message += " (the scenario defines no " + kind + "s)";
  } else if (const std::string near = ClosestMatch(ref.id, known); !near.empty()) {
    message += "; did you mean '" + near + "'?";
  } else {
    message += " (" + kind + "s:";
    for (const std::string& id : known)
      message += " " + id;
    message += ")";
  }
  sink_->Add(ref.loc.mark, ref.loc.key, std::move(message));
  return -1;
}

bool Loader::ResolvePortal(std::size_t i, std::vector<CraneEntry>* cranes,
                           const std::vector<std::string>& crane_ids) {
  CraneEntry& c = (*cranes)[i];
  const Ref& ref = *c.portal;
  const int k = Resolve(ref, "crane", crane_ids);
  if (k < 0) return false;
  const CraneEntry& owner = (*cranes)[static_cast<std::size_t>(k)];
  const std::string named = "crane '" + owner.id + "' (" + owner.path + ")";
  const auto fail = [&](const std::string& why) {
    sink_->Add(ref.loc.mark, ref.loc.key, why);
    return false;
  };
  if (static_cast<std::size_t>(k) == i) {
    return fail(
        "a crane's trolley cannot run on its own portal: portal names the gantry crane "
        "that owns the portal this trolley runs on (leave portal out for a gantry crane "
        "with its own)");
  }
  if (static_cast<std::size_t>(k) > i) {
    return fail(named +
                " comes after this crane in the cranes list; the portal's owner must come "
                "earlier (its travel drive moves the portal, and the trolleys on it after it): "
                "move it up");
  }
  if (!owner.kind_ok) return false;  // its kind is reported there
  if (owner.crane.kind != CraneKind::kGantry) {
    return fail(named +
                " is a boom crane; portal names a gantry crane (kind: gantry), whose portal "
                "this crane's trolley runs on");
  }
  if (owner.portal) {
    return fail(named + " runs on the portal of crane '" + owner.portal->id +
                "' itself; name the portal's owner: portal: " + owner.portal->id);
  }
  // The owner's rails, vessel, span and initial travel (its errors reported there).
  if (!owner.ok || (owner.vessel && owner.crane.vessel_index < 0)) return false;
  c.crane.portal_crane = k;
  c.crane.X_VC = owner.crane.X_VC;
  c.crane.vessel_index = owner.crane.vessel_index;
  c.crane.gantry.span_m = owner.crane.gantry.span_m;
  c.initial.travel_m = owner.initial.travel_m;
  c.base_loc = owner.base_loc;
  if (!c.trolley) return false;
  const std::size_t before = sink_->count();
  CheckTrolleyInSpan(*c.trolley, c.crane.gantry.span_m,
                     "the portal's span (crane '" + owner.id + "''s gantry.span_m)");
  return sink_->count() == before;
}

void Loader::CheckCraneAgainstVessel(const CraneEntry& c, const VesselEntry& v) {
  const BoxHull& hull = v.spec->hull;
  const Vec3& p = c.crane.X_VC.p_AB;
  if (std::abs(p.x()) > hull.length_m / 2 || std::abs(p.y()) > hull.beam_m / 2) {
    sink_->Add(c.base_loc.mark, c.base_loc.key,
               "the crane base at x = " + Fmt(p.x()) + " m, y = " + Fmt(p.y()) +
                   " m is not on vessel '" + v.id + "' (|x| <= " + Fmt(hull.length_m / 2) +
                   " m, |y| <= " + Fmt(hull.beam_m / 2) + " m)");
  }
}

// The hoist's tip (the boom tip, the jib tip with a knuckle jib, or a gantry crane's trolley
// hoist point) at the crane's initial drive positions, in V (in W for a fixed crane).
Vec3 InitialTip_V(const CraneEntry& c) {
  const CraneModel& k = c.crane;
  return k.X_VC * HoistTipInBase(k, InitialCraneState(c.initial)).p_CT;
}

// What the hoist rope hangs from, for messages.
std::string TipName(const CraneModel& c) {
  return c.kind == CraneKind::kGantry ? "the trolley's hoist point" : "the boom tip";
}

// A vessel's frame at its station, level (the statics move it little).
RigidTransform StationPose(const VesselEntry& v) {
  return {Quat(Eigen::AngleAxisd(v.yaw_station_rad, Vec3::UnitZ())), v.p_WV_station};
}

void Loader::CheckCraneAgainstPayload(const CraneEntry& c, const PayloadEntry& p,
                                      const VesselEntry* vessel) {
  // The payload hangs upright with the rigging's apex (the single wire's attachment, or the hook
  // above the slings) paid_out / falls below the tip (stretch ignored: it only lowers it).
  const Vec3 apex = RiggingApex_L(c.crane.rigging);
  const int falls = c.crane.rigging.wire.n_falls;
  const std::string what = c.crane.rigging.has_hook ? "the hook" : "the wire attachment";
  const double top_above_attachment = p.size_m.z() / 2 - apex.z();
  const double paid_out = c.initial.paid_out_m;
  const double hang = paid_out / falls;
  if (hang <= top_above_attachment) {
    std::string message = "payload '" + p.id + "' would start at " + TipName(c.crane) +
                          ": its top is " + Approx(top_above_attachment) + " m above " + what +
                          "; pay out more ";
    message += falls == 1 ? "than that"
                          : "than " + std::to_string(falls) +
                                " falls x that = " + Approx(falls * top_above_attachment) + " m";
    sink_->Add(c.paid_out_loc.mark, c.paid_out_loc.key, std::move(message));
    return;
  }
  const Vec3 p_VA = InitialTip_V(c) - Vec3(0.0, 0.0, hang);
  // Not inside a ground box: hanging over its top, the payload's bottom must be above it.
  const Vec3 p_WA = vessel != nullptr ? StationPose(*vessel) * p_VA : p_VA;
  const double bottom_W = p_WA.z() - apex.z() - p.size_m.z() / 2;
  for (const GroundEntry& g : ground_) {
    const double top = GroundTop(g);
    const double ground_bottom = g.box.X_WS.p_AB.z() - g.box.size_m.z() / 2;
    if (!OverGroundTop(g, p_WA.x(), p_WA.y()) || bottom_W >= top - kRestTolerance_m ||
        bottom_W + p.size_m.z() <= ground_bottom) {
      continue;
    }
    sink_->Add(c.paid_out_loc.mark, c.paid_out_loc.key,
               "payload '" + p.id + "' would start inside ground box '" + g.id +
                   "': it hangs over it with its bottom at z = " + Approx(bottom_W) +
                   " m in W, below its top at z = " + Fmt(top) + " m; pay out at most " +
                   Approx(paid_out - falls * (top - bottom_W)) +
                   " m, or rest it on the box (payloads[j].initial: {on: " + g.id +
                   ", position_m: [x, y]})");
    return;
  }
  if (vessel == nullptr) return;
  const double bottom_z = p_VA.z() - apex.z() - p.size_m.z() / 2;
  const BoxHull& hull = vessel->spec->hull;
  const double deck_z = hull.depth_m - hull.draft_m;
  if (std::abs(p_VA.x()) < hull.length_m / 2 && std::abs(p_VA.y()) < hull.beam_m / 2 &&
      bottom_z < deck_z) {
    sink_->Add(c.paid_out_loc.mark, c.paid_out_loc.key,
               "payload '" + p.id + "' would start inside the hull of vessel '" + vessel->id +
                   "': it hangs over the deck with its bottom at z = " + Approx(bottom_z) +
                   " m, below the deck at z = " + Approx(deck_z) + " m; pay out at most " +
                   Approx(paid_out - falls * (deck_z - bottom_z)) + " m, or slew it outboard");
  }
}

void Loader::BuildRigging(CraneEntry* c, const PayloadEntry& p) {
  rigging::RiggingModel& r = c->crane.rigging;
  if (!c->rig || !c->rig->hook) {
    r.p_LA = c->rig && c->rig->attachment ? *c->rig->attachment : p.p_LA;
    return;
  }
  const RiggingEntry& e = *c->rig;
  // The four top corners of the box unless the padeyes are given.
  const rigging::RiggingModel four = rigging::MakeFourSlingRigging(
      r.winch, r.wire.ea_N, r.wire.ca_Ns, r.wire.n_falls, e.hook_mass_kg, p.size_m,
      e.sling_length_m, e.sling_ea_N, e.sling_ca_Ns);
  r.has_hook = true;
  r.hook_mass_kg = e.hook_mass_kg;
  r.p_LA = Vec3::Zero();
  r.slings = four.slings;
  r.num_slings = four.num_slings;
  if (!e.padeyes.empty()) {
    r.num_slings = static_cast<int>(e.padeyes.size());
    for (std::size_t s = 0; s < e.padeyes.size(); ++s)
      r.slings[s].p_LP = e.padeyes[s];
  }
  // The slings must meet above the padeyes: each longer than its padeye's horizontal distance
  // from their centre (where the hook hangs).
  Vec3 centre = Vec3::Zero();
  for (int s = 0; s < r.num_slings; ++s)
    centre += r.slings[s].p_LP;
  centre /= r.num_slings;
  double reach = 0.0;
  for (int s = 0; s < r.num_slings; ++s)
    reach = std::max(reach, (r.slings[s].p_LP - centre).head<2>().norm());
  if (!(e.sling_length_m > reach)) {
    sink_->Add(e.length_loc.mark, e.length_loc.key,
               "slings of " + Fmt(e.sling_length_m) +
                   " m cannot meet above the padeyes: the farthest padeye is " + Approx(reach) +
                   " m from their centre horizontally; length_m must be more than that (a "
                   "sling angle of 60 deg from horizontal needs " +
                   Approx(reach / std::cos(60.0 * kRadPerDeg)) + " m)");
  }
}

bool Loader::ResolveOn(const Ref& on, const std::vector<std::string>& vessel_ids, int* vessel_index,
                       int* ground_index) {
  *vessel_index = -1;
  *ground_index = -1;
  std::vector<std::string> ground_ids;
  for (const GroundEntry& g : ground_)
    ground_ids.push_back(g.id);
  // Ids are unique across vessels and ground boxes (a clash is reported by CheckUniqueIds).
  if (const auto it = std::find(vessel_ids.begin(), vessel_ids.end(), on.id);
      it != vessel_ids.end()) {
    *vessel_index = static_cast<int>(it - vessel_ids.begin());
    return true;
  }
  if (const auto it = std::find(ground_ids.begin(), ground_ids.end(), on.id);
      it != ground_ids.end()) {
    *ground_index = static_cast<int>(it - ground_ids.begin());
    return true;
  }
  for (const IdUse& use : ids_) {  // defined but erroneous (or contacts off): reported there
    if (use.id == on.id && (use.kind == "vessel" || use.kind == "ground box")) return false;
  }
  std::vector<std::string> known;
  const std::vector<std::string>* lists[] = {&vessel_ids, &ground_ids};
  for (const std::vector<std::string>* ids : lists) {
    std::copy_if(ids->begin(), ids->end(), std::back_inserter(known),
                 [](const std::string& id) { return !id.empty(); });
  }
  std::string message = "no vessel or ground box (contacts.ground) has the id '" + on.id + "'";
  const auto other =
      std::find_if(ids_.begin(), ids_.end(), [&](const IdUse& use) { return use.id == on.id; });
  if (other != ids_.end()) {
    message += " ('" + on.id + "' is the id of " + other->kind + " " + other->path + ")";
  } else if (known.empty()) {
    message += " (the scenario defines no vessels and no ground boxes)";
  } else if (const std::string near = ClosestMatch(on.id, known); !near.empty()) {
    message += "; did you mean '" + near + "'?";
  } else {
    message += " (vessels and ground boxes:";
    for (const std::string& id : known)
      message += " " + id;
    message += ")";
  }
  sink_->Add(on.loc.mark, on.loc.key, std::move(message));
  return false;
}

bool Loader::CheckSupported(const PayloadEntry& p, const Vec3& p_WL) {
  const Loc& at = p.start->position_loc;
  const double half = p.size_m.z() / 2;
  const double bottom = p_WL.z() - half;
  const std::string where = "x = " + Fmt(p_WL.x()) + " m, y = " + Fmt(p_WL.y()) + " m";
  if (!contacts_on_) {
    sink_->Add(at.mark, at.key,
               "payload '" + p.id +
                   "' rests in W, but contacts are off (contacts.enabled: false): nothing would "
                   "hold it; turn contacts on and rest it on a ground box (contacts.ground) or "
                   "the seabed, or let it hang (no initial)");
    return false;
  }
  // The supports under its centre of gravity: ground box tops and the seabed.
  double below_z = -std::numeric_limits<double>::infinity();  // the highest top under its bottom
  std::string below;
  for (const GroundEntry& g : ground_) {
    if (!OverGroundTop(g, p_WL.x(), p_WL.y())) continue;
    const double top = GroundTop(g);
    if (std::abs(bottom - top) <= kRestTolerance_m) return true;
    if (top < bottom && top > below_z) {
      below_z = top;
      below = "the top of ground box '" + g.id + "' (z = " + Fmt(top) + " m)";
    }
  }
  if (seabed_shape_) {
    const double top = -water_depth_m_;
    if (std::abs(bottom - top) <= kRestTolerance_m) return true;
    if (bottom < top) {
      sink_->Add(at.mark, at.key,
                 "payload '" + p.id + "' would start in the seabed: its bottom at z = " +
                     Approx(bottom) + " m in W is below the seabed at z = " + Fmt(top) +
                     " m (environment.water_depth_m); on the seabed its centre is at z = " +
                     Approx(top + half));
      return false;
    }
    if (top > below_z) {
      below_z = top;
      below = "the seabed (z = " + Fmt(top) + " m)";
    }
  }
  std::string message = "payload '" + p.id + "' rests on nothing at " + where +
                        ": its bottom at z = " + Approx(bottom) + " m in W ";
  if (below.empty()) {
    message += "has no ground box's top under it (contacts.ground) and no seabed";
  } else {
    message += "is " + Approx(bottom - below_z) + " m above " + below + ", more than the " +
               Fmt(kRestTolerance_m * 1e3) + " mm a resting payload may be off it; on it its " +
               "centre is at z = " + Approx(below_z + half);
  }
  message += "; or let it hang (no initial)";
  sink_->Add(at.mark, at.key, std::move(message));
  return false;
}

bool Loader::CheckClearOfGround(const PayloadEntry& p, const RigidTransform& X_WL,
                                const std::string& where) {
  const Loc& at = p.start->position_loc;
  const double yaw = YawOf(X_WL);
  for (const GroundEntry& g : ground_) {
    const double depth =
        OverlapDepth(X_WL.p_AB, yaw, p.size_m, g.box.X_WS.p_AB, g.yaw_rad, g.box.size_m);
    if (depth <= kRestTolerance_m) continue;
    sink_->Add(at.mark, at.key,
               "payload '" + p.id + "' would start inside ground box '" + g.id + "' (" + g.path +
                   "): " + where + " its box overlaps the ground box by " + Approx(depth) +
                   " m (its bottom at z = " + Approx(X_WL.p_AB.z() - p.size_m.z() / 2) +
                   " m in W, the box's top at z = " + Fmt(GroundTop(g)) +
                   " m); move it clear, or rest it on the box's top");
    return false;
  }
  return true;
}

void Loader::ResolvePayloadStart(PayloadEntry* p, const std::vector<VesselEntry>& vessels,
                                 const std::vector<std::string>& vessel_ids) {
  const PayloadStart& s = *p->start;
  const Loc& at = s.position_loc;
  const double half = p->size_m.z() / 2;
  double z = s.z_m.value_or(0.0);
  const Quat q(Eigen::AngleAxisd(s.yaw_rad, Vec3::UnitZ()));
  if (s.on && !ResolveOn(*s.on, vessel_ids, &p->vessel_index, &p->ground_index)) return;
  if (!s.read_ok) return;  // reported there
  RigidTransform X_WL;     // the pose in W (a vessel level at its station)
  if (p->vessel_index >= 0) {
    const VesselEntry& v = vessels[static_cast<std::size_t>(p->vessel_index)];
    if (!v.spec) return;  // reported there
    const BoxHull& hull = v.spec->hull;
    if (std::abs(s.x_m) > hull.length_m / 2 || std::abs(s.y_m) > hull.beam_m / 2) {
      sink_->Add(at.mark, at.key,
                 "x = " + Fmt(s.x_m) + " m, y = " + Fmt(s.y_m) +
                     " m is not on the deck of vessel '" + v.id +
                     "' (|x| <= length_m / 2 = " + Fmt(hull.length_m / 2) +
                     " m, |y| <= beam_m / 2 = " + Fmt(hull.beam_m / 2) + " m, in V)");
      return;
    }
    // On the deck: the box's bottom on the deck top, z = depth - draft in V.
    const double deck_z = hull.depth_m - hull.draft_m;
    if (!s.z_m) z = deck_z + half;
    X_WL = StationPose(v) * RigidTransform{q, Vec3(s.x_m, s.y_m, z)};
    if (!CheckClearOfGround(*p, X_WL, "at its station on vessel '" + v.id + "',")) return;
  } else if (p->ground_index >= 0) {
    // On the ground box's top face: x, y (and yaw) in W.
    const GroundEntry& g = ground_[static_cast<std::size_t>(p->ground_index)];
    const double top = GroundTop(g);
    if (!OverGroundTop(g, s.x_m, s.y_m)) {
      const Eigen::Vector2d in = InGroundAxes(g, s.x_m, s.y_m);
      sink_->Add(at.mark, at.key,
                 "x = " + Fmt(s.x_m) + " m, y = " + Fmt(s.y_m) +
                     " m (in W) is not on the top of ground box '" + g.id + "': it is " +
                     Approx(in.x()) + " m, " + Approx(in.y()) +
                     " m from its centre along its axes, outside its half sizes " +
                     Fmt(g.box.size_m.x() / 2) + " m, " + Fmt(g.box.size_m.y() / 2) + " m");
      return;
    }
    if (!s.z_m) {
      z = top + half;  // the box's bottom on its top
    } else if (std::abs(*s.z_m - half - top) > kRestTolerance_m) {
      const double gap = *s.z_m - half - top;
      sink_->Add(at.mark, at.key,
                 "z = " + Fmt(*s.z_m) + " m puts the bottom of payload '" + p->id + "' " +
                     Approx(std::abs(gap)) + " m " + (gap > 0 ? "above" : "below") +
                     " the top of ground box '" + g.id + "' (z = " + Fmt(top) +
                     " m): " + (gap > 0 ? "it would not rest on it" : "it would start inside it") +
                     "; leave z out (its bottom on the top), or give z = " + Approx(top + half));
      return;
    }
    X_WL = {q, Vec3(s.x_m, s.y_m, z)};
    if (!CheckClearOfGround(*p, X_WL, "on it,")) return;
  } else {
    // on: world (z given): on a ground box's top or the seabed, clear of the other boxes.
    X_WL = {q, Vec3(s.x_m, s.y_m, z)};
    if (!CheckClearOfGround(*p, X_WL, "at its pose,")) return;
    if (!CheckSupported(*p, X_WL.p_AB)) return;
  }
  p->X_PL = {q, Vec3(s.x_m, s.y_m, z)};
  p->start_ok = true;
}

void Loader::CheckJustTaut(const CraneEntry& c, const PayloadEntry& p,
                           const std::vector<VesselEntry>& vessels) {
  // Vessels level at their stations.
  const Vec3 p_VT = InitialTip_V(c);
  const Vec3 p_WT =
      c.crane.vessel_index >= 0
          ? StationPose(vessels[static_cast<std::size_t>(c.crane.vessel_index)]) * p_VT
          : p_VT;
  const RigidTransform X_WL =
      p.vessel_index >= 0 ? StationPose(vessels[static_cast<std::size_t>(p.vessel_index)]) * p.X_PL
                          : p.X_PL;
  const Vec3 p_W_apex = X_WL * RiggingApex_L(c.crane.rigging);
  const Loc& at = c.hoist->mapping_loc;
  const bool gantry = c.crane.kind == CraneKind::kGantry;
  if (!(p_W_apex.z() < p_WT.z())) {
    sink_->Add(at.mark, at.key,
               "payload '" + p.id +
                   "' rests with its rigging's top at z = " + Approx(p_W_apex.z()) +
                   " m in W, not below " + TipName(c.crane) + " (z = " + Approx(p_WT.z()) +
                   (gantry ? " m): raise the hoist point or rest it lower"
                           : " m): luff up or rest it lower"));
    return;
  }
  const int falls = c.crane.rigging.wire.n_falls;
  const double taut = falls * (p_WT - p_W_apex).norm();
  const rigging::WinchModel& w = c.crane.rigging.winch;
  if (taut < w.min_paid_out_m || taut > w.max_paid_out_m) {
    sink_->Add(at.mark, at.key,
               "left out, the paid-out length starts just taut for resting payload '" + p.id +
                   "': " + std::to_string(falls) + " fall(s) x " +
                   Approx((p_WT - p_W_apex).norm()) + " m from " + TipName(c.crane) + " = " +
                   Approx(taut) + " m, outside [min_paid_out_m, max_paid_out_m] = [" +
                   Fmt(w.min_paid_out_m) + ", " + Fmt(w.max_paid_out_m) +
                   "]; move the payload or " + (gantry ? "the trolley" : "the boom") +
                   ", or change the hook limits");
  }
}

ContactsEntry Loader::ReadContacts(const MapReader& top) {
  ContactsEntry out;
  const auto m = top.Map("contacts", Need::kOptional,
                         {"enabled", "restitution", "friction", "seabed", "ground"});
  if (!m) return out;
  out.enabled = Flag(*m, "enabled").value_or(true);
  out.restitution =
      NumberIn(*m, "restitution", Need::kOptional, Closed(0.0, 1.0)).value_or(out.restitution);
  out.friction =
      NumberIn(*m, "friction", Need::kOptional, Closed(0.0, kMaxFriction)).value_or(out.friction);
  out.seabed = Flag(*m, "seabed").value_or(true);
  const auto list = m->List("ground", Need::kOptional);
  if (!list) return out;
  out.ground_loc = LocOf(*m, "ground");
  // Ground boxes are contact shapes: with contacts off there would be none (contradictory).
  if (!out.enabled) {
    m->Error("ground",
             "contacts are off (contacts.enabled: false), so the ground boxes would not be built "
             "and nothing would rest on them: remove ground, or turn contacts on");
  }
  if (list->size() > kMaxGroundBoxes) {
    m->Error("ground", "too many ground boxes: " + std::to_string(list->size()) +
                           " listed; the loader takes at most " + std::to_string(kMaxGroundBoxes) +
                           " (each is a contact shape paired with every payload)");
  }
  for (std::size_t g = 0; g < list->size(); ++g) {
    const YAML::Node item = (*list)[g];
    out.ground.push_back(ReadGround(item, m->PathOf("ground") + "[" + std::to_string(g) + "]",
                                    MarkOr(item, m->MarkOf("ground"))));
  }
  return out;
}

GroundEntry Loader::ReadGround(const YAML::Node& node, const std::string& path,
                               const YAML::Mark& where) {
  GroundEntry out;
  out.path = path;
  const std::size_t before = sink_->count();
  const MapReader m(sink_, node, path, where, {"id", "center_m", "size_m", "yaw_deg"});
  if (!m.valid()) return out;
  if (const auto id = ReadId(m, "ground box")) {
    out.id = *id;
    if (*id == "world") {
      m.Error("id",
              "'world' is reserved (payloads[j].initial.on: world puts a payload's pose in "
              "W); name the ground box after what it is: quay, yard, dock_wall");
    }
  }
  const auto center = Vector3(m, "center_m", Need::kRequired, Closed(-kMaxGround_m, kMaxGround_m));
  const auto size = Vector3(m, "size_m", Need::kRequired, Range{0.0, false, kMaxGround_m, true});
  out.yaw_rad =
      NumberIn(m, "yaw_deg", Need::kOptional, Closed(-kMaxSlewDeg, kMaxSlewDeg)).value_or(0.0) *
      kRadPerDeg;
  if (center) out.box.X_WS.p_AB = *center;
  if (size) out.box.size_m = *size;
  out.box.X_WS.q_AB = Quat(Eigen::AngleAxisd(out.yaw_rad, Vec3::UnitZ()));
  out.box.id = out.id;
  out.ok = sink_->count() == before;
  return out;
}

// Payload boxes against every vessel hull (keel to deck), the seabed, the ground boxes and each
// other (model_contacts.h).
void Loader::BuildContacts(const ContactsEntry& e, Model* model) {
  model->contacts = contact::ContactGeometry{};
  if (!e.enabled || model->payloads.empty()) return;
  std::vector<GroundBox> ground;
  for (const GroundEntry& g : e.ground)
    ground.push_back(g.box);
  model->contacts = MakeModelContacts(*model, {e.restitution, e.friction}, e.seabed, ground);
}

// One entry of environment.waves: a regular wave or an irregular sea, appended to *sea.
void Loader::ReadWave(const YAML::Node& node, const std::string& path, const YAML::Mark& where,
                      SeaState* sea) {
  const MapReader m(sink_, node, path, where,
                    {"type", "height_m", "period_s", "hs_m", "tp_s", "gamma", "direction_deg",
                     "phase_deg", "spreading", "frequencies", "seed"});
  if (!m.valid()) return;
  const std::size_t before = sink_->count();
  CheckType(m, {"regular", "jonswap", "pierson_moskowitz"});
  const std::string type = m.String("type", Need::kRequired).value_or("");
  const double direction_rad =
      NumberIn(m, "direction_deg", Need::kOptional, Closed(-360.0, 360.0)).value_or(0.0) *
      std::numbers::pi / 180.0;
  std::string problem;
  if (type == "regular") {
    for (const char* k : {"hs_m", "tp_s", "gamma", "spreading", "frequencies", "seed"}) {
      if (m.Has(k))
        m.Error(k, "not a key of a regular wave (height_m, period_s, direction_deg, phase_deg)");
    }
    RegularWave w;
    w.height_m = NumberIn(m, "height_m", Need::kRequired, kPositive).value_or(0.0);
    w.period_s = NumberIn(m, "period_s", Need::kRequired, kPositive).value_or(0.0);
    w.direction_rad = direction_rad;
    w.phase_rad = NumberIn(m, "phase_deg", Need::kOptional, Closed(-360.0, 360.0)).value_or(0.0) *
                  std::numbers::pi / 180.0;
    if (sink_->count() == before) problem = AddRegularWave(w, sea);
  } else if (type == "jonswap" || type == "pierson_moskowitz") {
    for (const char* k : {"height_m", "period_s", "phase_deg"}) {
      if (m.Has(k)) m.Error(k, "not a key of an irregular sea (hs_m, tp_s, ...)");
    }
    const double hs = NumberIn(m, "hs_m", Need::kRequired, kPositive).value_or(0.0);
    const double tp = NumberIn(m, "tp_s", Need::kRequired, kPositive).value_or(0.0);
    IrregularSea sea_spec;
    if (type == "jonswap") {
      const double gamma = NumberIn(m, "gamma", Need::kOptional, Closed(1.0, 10.0)).value_or(0.0);
      sea_spec.spectrum = JonswapSpectrum(hs, tp, gamma);
    } else {
      if (m.Has("gamma")) m.Error("gamma", "a Pierson-Moskowitz spectrum has no gamma");
      sea_spec.spectrum = PiersonMoskowitzSpectrum(hs, tp);
    }
    sea_spec.spreading = LongCrested(direction_rad);
    if (const auto sp = m.Map("spreading", Need::kOptional, {"type", "exponent", "directions"})) {
      CheckType(*sp, {"cos2s", "cosn"});
      const double exponent = NumberIn(*sp, "exponent", Need::kRequired, kPositive).value_or(1.0);
      const auto directions = sp->Integer("directions", Need::kOptional).value_or(15);
      if (directions < 1 || directions > 64) {
        sp->Error("directions", "must be in [1, 64] (got " + std::to_string(directions) + ")");
      }
      const int nd = static_cast<int>(std::clamp<long long>(directions, 1, 64));
      sea_spec.spreading = sp->String("type", Need::kRequired).value_or("") == "cosn"
                               ? CosNSpreading(direction_rad, exponent, nd)
                               : Cos2sSpreading(direction_rad, exponent, nd);
    }
    const auto frequencies = m.Integer("frequencies", Need::kOptional).value_or(200);
    if (frequencies < 1 || frequencies > kMaxWaveComponents) {
      m.Error("frequencies", "must be in [1, " + std::to_string(kMaxWaveComponents) + "] (got " +
                                 std::to_string(frequencies) + ")");
    }
    sea_spec.num_frequencies =
        static_cast<int>(std::clamp<long long>(frequencies, 1, kMaxWaveComponents));
    const auto seed = m.Integer("seed", Need::kRequired);
    if (seed && *seed < 0) m.Error("seed", "must be a non-negative integer");
    sea_spec.seed = static_cast<std::uint64_t>(std::max<long long>(seed.value_or(0), 0));
    if (sink_->count() == before) problem = AddIrregularSea(sea_spec, sea);
  }
  if (!problem.empty()) m.Error("type", problem);
}

// environment: water, current and waves.
void Loader::ReadEnvironment(const MapReader& top, Model* model) {
  const auto env = top.Map("environment", Need::kOptional,
                           {"water_density_kgpm3", "water_depth_m", "current_mps", "waves"});
  SeaEnvironment sea_env;
  sea_env.gravity_mps2 = model->gravity_mps2;
  if (env) {
    model->water_density_kgpm3 = NumberIn(*env, "water_density_kgpm3", Need::kOptional,
                                          Closed(kMinWaterDensity_kgpm3, kMaxWaterDensity_kgpm3))
                                     .value_or(model->water_density_kgpm3);
    sea_env.water_depth_m =
        NumberIn(*env, "water_depth_m", Need::kOptional, kPositive).value_or(sea_env.water_depth_m);
    if (const auto c = Vector3(*env, "current_mps", Need::kOptional)) {
      if (c->z() != 0.0) env->Error("current_mps", "a current is horizontal: its z must be 0");
      sea_env.current_W_mps = *c;
    }
  }
  sea_env.water_density_kgpm3 = model->water_density_kgpm3;
  model->sea = MakeCalmSea(sea_env);
  if (env) {
    ReadList(*env, "waves", Need::kOptional, 0, kMaxWaveComponents, "kMaxWaveComponents",
             [&](const YAML::Node& n, const std::string& path, const YAML::Mark& where) {
               ReadWave(n, path, where, &model->sea);
             });
  }
}

std::optional<Model> Loader::Load(const YAML::Node& doc, std::string* description) {
  Model model;
  const MapReader top(sink_, doc, "", YAML::Mark(),
                      {"liftsim_scenario", "name", "description", "simulation", "environment",
                       "vessels", "cranes", "payloads", "contacts"});
  if (!top.valid()) return std::nullopt;

  if (!top.Has("liftsim_scenario")) {
    top.Missing("liftsim_scenario", "the format version: start the file with 'liftsim_scenario: " +
                                        std::to_string(kScenarioFormatVersion) + "'");
  } else if (const auto version = top.Integer("liftsim_scenario", Need::kRequired);
             version && *version != kScenarioFormatVersion) {
    top.Error("liftsim_scenario", "unsupported format version " + std::to_string(*version) +
                                      "; this build reads version " +
                                      std::to_string(kScenarioFormatVersion));
  }
  ReadName(top, &model);
  *description = top.String("description", Need::kOptional).value_or("");

  if (const auto sim = top.Map("simulation", Need::kOptional, {"dt_s", "gravity_mps2"})) {
    model.dt_s =
        NumberIn(*sim, "dt_s", Need::kOptional, {0.0, false, kMaxDt_s, true}).value_or(model.dt_s);
    model.gravity_mps2 =
        NumberIn(*sim, "gravity_mps2", Need::kOptional, {0.0, false, kMaxGravity_mps2, true})
            .value_or(model.gravity_mps2);
  }
  ReadEnvironment(top, &model);
  water_density_kgpm3_ = model.water_density_kgpm3;
  gravity_mps2_ = model.gravity_mps2;
  water_depth_m_ = model.sea.water_depth_m;

  std::vector<VesselEntry> vessels;
  std::vector<PayloadEntry> payloads;
  std::vector<CraneEntry> cranes;
  ReadList(top, "vessels", Need::kOptional, 0, kMaxVessels, "kMaxVessels",
           [&](const YAML::Node& n, const std::string& path, const YAML::Mark& where) {
             vessels.push_back(ReadVessel(n, path, where));
           });
  ReadList(top, "payloads", Need::kOptional, 0, kMaxPayloads, "kMaxPayloads",
           [&](const YAML::Node& n, const std::string& path, const YAML::Mark& where) {
             payloads.push_back(ReadPayload(n, path, where));
           });
  ReadList(top, "cranes", Need::kRequired, 1, kMaxCranes, "kMaxCranes",
           [&](const YAML::Node& n, const std::string& path, const YAML::Mark& where) {
             cranes.push_back(ReadCrane(n, path, where));
           });
  const ContactsEntry contacts = ReadContacts(top);
  contacts_on_ = contacts.enabled;
  seabed_shape_ = contacts.enabled && contacts.seabed && std::isfinite(water_depth_m_);
  if (contacts.enabled) {
    std::copy_if(contacts.ground.begin(), contacts.ground.end(), std::back_inserter(ground_),
                 [](const GroundEntry& g) { return g.ok; });
  }
  // Every ground box pairs with every payload: the pairs must fit rt_core's contact geometry.
  if (contacts.enabled && !contacts.ground.empty() && !payloads.empty()) {
    const std::size_t np = payloads.size();
    const std::size_t others = vessels.size() + (seabed_shape_ ? 1 : 0) + contacts.ground.size();
    const std::size_t pairs = np * others + np * (np - 1) / 2;
    const std::size_t shapes = np + others;
    if (pairs > static_cast<std::size_t>(contact::kMaxContactPairs) ||
        shapes > static_cast<std::size_t>(contact::kMaxContactShapes)) {
      sink_->Add(contacts.ground_loc.mark, contacts.ground_loc.key,
                 std::to_string(contacts.ground.size()) + " ground boxes with " +
                     std::to_string(np) + " payload(s) make " + std::to_string(pairs) +
                     " contact pairs (each payload with each vessel, the seabed, each ground box "
                     "and each other payload) and " +
                     std::to_string(shapes) + " shapes; rt_core holds at most " +
                     std::to_string(contact::kMaxContactPairs) + " pairs (kMaxContactPairs) and " +
                     std::to_string(contact::kMaxContactShapes) +
                     " shapes (kMaxContactShapes): list fewer ground boxes");
    }
  }

  CheckUniqueIds();
  std::vector<std::string> vessel_ids, payload_ids;
  for (const VesselEntry& v : vessels)
    vessel_ids.push_back(v.id);
  for (const PayloadEntry& p : payloads)
    payload_ids.push_back(p.id);
  for (PayloadEntry& p : payloads) {
    if (p.start) ResolvePayloadStart(&p, vessels, vessel_ids);
  }
  std::vector<std::string> crane_ids;
  for (const CraneEntry& c : cranes)
    crane_ids.push_back(c.id);
  std::map<int, std::vector<const CraneEntry*>> hung_from;  // payload index -> cranes
  for (std::size_t i = 0; i < cranes.size(); ++i) {
    CraneEntry& c = cranes[i];
    const VesselEntry* vessel = nullptr;
    if (c.vessel) {
      c.crane.vessel_index = Resolve(*c.vessel, "vessel", vessel_ids);
      if (c.crane.vessel_index >= 0)
        vessel = &vessels[static_cast<std::size_t>(c.crane.vessel_index)];
    }
    if (c.payload) {
      c.crane.payload_index = Resolve(*c.payload, "payload", payload_ids);
      if (c.crane.payload_index >= 0) hung_from[c.crane.payload_index].push_back(&c);
    }
    // A trolley on another crane's portal: on that crane's rails and vessel (checked there).
    const bool on_portal = c.portal.has_value();
    if (on_portal) {
      if (!ResolvePortal(i, &cranes, crane_ids) || !c.ok) continue;
      if (c.crane.vessel_index >= 0)
        vessel = &vessels[static_cast<std::size_t>(c.crane.vessel_index)];
    }
    if (!c.ok) continue;
    if (vessel != nullptr && !vessel->spec) vessel = nullptr;
    if (vessel != nullptr && !on_portal) CheckCraneAgainstVessel(c, *vessel);
    const PayloadEntry* p = c.crane.payload_index >= 0
                                ? &payloads[static_cast<std::size_t>(c.crane.payload_index)]
                                : nullptr;
    const bool resting = p != nullptr && p->start.has_value();
    if (!c.hoist->initial_m && !resting) {
      const Loc& at = c.hoist->mapping_loc;
      sink_->Add(at.mark, at.key,
                 "missing required key 'initial_paid_out_m' (it may be left out, for a rope "
                 "just taut, only when the crane's payload starts resting: payloads[j].initial)");
    }
    if (p == nullptr || !p->ok) continue;
    const std::size_t before = sink_->count();
    BuildRigging(&c, *p);
    if (sink_->count() != before) continue;
    if (const std::string e = rigging::CheckRiggingModel(c.crane.rigging, p->mass_kg, model.dt_s);
        !e.empty()) {
      const Loc& at = c.rig ? c.rig->loc : c.wire_loc;
      sink_->Add(at.mark, at.key, e);
      continue;
    }
    if (!resting) {
      if (c.hoist->initial_m) CheckCraneAgainstPayload(c, *p, vessel);
    } else if (!c.hoist->initial_m && p->start_ok) {
      CheckJustTaut(c, *p, vessels);
    }
  }
  // A payload shared by cranes: each needs its own point on it.
  for (const auto& [j, on] : hung_from) {
    if (on.size() < 2) continue;
    const PayloadEntry& p = payloads[static_cast<std::size_t>(j)];
    for (const CraneEntry* c : on) {
      if (c->has_rigging) continue;
      std::string others;
      for (const CraneEntry* o : on) {
        if (o == c) continue;
        others += (others.empty() ? "'" : ", '") + o->id + "' (" + o->path + ")";
      }
      sink_->Add(c->payload->loc.mark, c->payload->loc.key,
                 "payload '" + p.id + "' is shared with crane " + others +
                     ": each crane on a shared payload needs its own rigging "
                     "(rigging.attachment_m: [x, y, z] for a single wire, or rigging.hook_mass_kg "
                     "and rigging.slings); otherwise the wires would all pull at the payload's "
                     "attachment_m");
    }
  }
  if (sink_->count() != 0) return std::nullopt;

  for (const VesselEntry& v : vessels) {
    VesselModel vessel;
    if (!v.database) {
      vessel = MakeBoxVessel(*v.spec, model.water_density_kgpm3, model.gravity_mps2);
    } else if (const std::string e = MakeDatabaseVessel(*v.database, &vessel); !e.empty()) {
      sink_->AddWithoutPosition("", e);
      return std::nullopt;
    }
    vessel.p_WV_station = v.p_WV_station;
    vessel.nonlinear_hydrostatics = v.nonlinear;
    vessel.dp = v.dp;
    vessel.dp_tuning = v.dp_tuning;
    vessel.yaw_station_rad = v.yaw_station_rad;
    model.vessels.push_back(std::move(vessel));
  }
  for (const PayloadEntry& p : payloads) {
    model.payloads.push_back(MakeBoxPayload(p.id, p.size_m, p.mass_kg));
  }
  for (const CraneEntry& c : cranes) {
    model.cranes.push_back(c.crane);  // its rigging built against its payload
    model.initial.cranes.push_back(c.initial);
  }
  // A vessel's mass includes its cranes: their structures must weigh less than it (reported at
  // the last crane on it with a structure; FinalizeModel checks the inertias too).
  for (std::size_t k = 0; k < model.vessels.size(); ++k) {
    double cranes_kg = 0.0;
    const CraneEntry* last = nullptr;
    for (const CraneEntry& c : cranes) {
      if (c.crane.vessel_index != static_cast<int>(k) || StructureMass_kg(c.crane) <= 0.0) continue;
      cranes_kg += StructureMass_kg(c.crane);
      last = &c;
    }
    const double vessel_kg = model.vessels[k].mass_kg;
    if (last == nullptr || cranes_kg < vessel_kg) continue;
    sink_->Add(last->structure_loc.mark, last->structure_loc.key,
               "the cranes on vessel '" + vessels[k].id + "' weigh " + Tonnes(cranes_kg) +
                   " t in all (their structure masses), not less than the vessel's own " +
                   Tonnes(vessel_kg) + " t: the vessel's mass properties include its " +
                   "cranes; lighten the structure or give the vessel its real mass");
  }
  if (sink_->count() != 0) return std::nullopt;
  // Resting payloads (one entry per payload when any rests, else none).
  const bool any_resting = std::any_of(payloads.begin(), payloads.end(),
                                       [](const PayloadEntry& p) { return p.start.has_value(); });
  if (any_resting) {
    for (const PayloadEntry& p : payloads) {
      InitialConditions::Payload init;
      init.resting = p.start.has_value();
      if (init.resting) {
        init.vessel_index = p.vessel_index;
        init.X_PL = p.X_PL;
      }
      model.initial.payloads.push_back(init);
    }
  }
  BuildContacts(contacts, &model);
  if (const std::string problem = FinalizeModel(&model); !problem.empty()) {
    sink_->AddWithoutPosition("", "the model is inconsistent: " + problem);
    return std::nullopt;
  }
  return model;
}

}  // namespace

LoadResult LoadScenarioText(std::string_view text, std::string_view file_name) {
  ErrorSink sink{std::string(file_name)};
  LoadResult result;
  try {
    // Not YAML::LoadAll: it never returns on some malformed text (see ScanDocuments).
    const internal::DocumentScan scan = internal::ScanDocuments(text, 3);
    if (scan.stuck) {
      const YAML::Mark at = scan.starts.back();
      const std::size_t pos = static_cast<std::size_t>(at.pos);
      sink.Add(at, "",
               "YAML syntax error: unexpected '" +
                   (pos < text.size() ? std::string(1, text[pos]) : std::string("end of file")) +
                   "'");
    } else if (scan.starts.empty()) {
      sink.Add(YAML::Mark(), "",
               "the file holds no YAML document; a scenario starts with 'liftsim_scenario: " +
                   std::to_string(kScenarioFormatVersion) + "'");
    } else {
      if (scan.starts.size() > 1) {
        sink.Add(scan.starts[1], "",
                 "a scenario file holds one YAML document; a second one starts here");
      }
      const YAML::Node doc = YAML::Load(std::string(text));  // the first document
      const std::filesystem::path dir = std::filesystem::path(std::string(file_name)).parent_path();
      Loader loader(&sink, dir.empty() ? std::string(".") : dir.string());
      std::string description;
      std::optional<Model> model = loader.Load(doc, &description);
      if (model && sink.count() == 0) {
        result.scenario = Scenario{std::move(*model), std::string(file_name), std::string(text),
                                   std::move(description)};
      }
    }
  } catch (const YAML::Exception& e) {
    // Syntax errors (ParserException) carry the position; e.msg is the bare message.
    sink.Add(e.mark, "", "YAML syntax error: " + e.msg);
  } catch (const std::exception& e) {
    sink.AddWithoutPosition("", std::string("internal error: ") + e.what());
  }
  if (sink.count() != 0) result.scenario.reset();
  result.errors = sink.TakeSorted();
  return result;
}

LoadResult LoadScenarioFile(const std::string& path) {
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(path, ec);
  std::string problem;
  if (ec || !std::filesystem::exists(status)) {
    problem = "cannot open: no such file";
  } else if (std::filesystem::is_directory(status)) {
    problem = "cannot open: is a directory";
  }
  std::ifstream in(path, std::ios::binary);
  if (problem.empty() && !in) problem = "cannot open: permission denied or unreadable";
  std::string text;
  if (problem.empty()) {
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    if (in.bad()) problem = "cannot read the file";
  }
  if (!problem.empty()) {
    LoadResult result;
    result.errors.push_back({path, 0, 0, "", problem});
    return result;
  }
  return LoadScenarioText(text, path);
}

}  // namespace liftsim::scenarios
