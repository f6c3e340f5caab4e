#include "joystick_map_file.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <optional>
#include <sstream>
#include <utility>

#include "liftsim/io/dbc.h"

namespace liftsim::app {
namespace {

// Collects "file:line:col: key: message" errors (yaml-cpp marks are 0-based).
class Errors {
 public:
  explicit Errors(std::string file) : file_(std::move(file)) {}
  void Add(const YAML::Mark& mark, const std::string& key, const std::string& message) {
    std::string s = file_;
    if (mark.line >= 0) {
      s += ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
    }
    s += ": ";
    if (!key.empty()) s += key + ": ";
    errors_.push_back({mark.line, mark.column, s + message});
  }
  // In file order (errors without a position first).
  std::vector<std::string> Take() {
    std::stable_sort(errors_.begin(), errors_.end(), [](const Entry& a, const Entry& b) {
      return std::pair(a.line, a.column) < std::pair(b.line, b.column);
    });
    std::vector<std::string> out;
    for (Entry& e : errors_)
      out.push_back(std::move(e.text));
    errors_.clear();
    return out;
  }
  bool empty() const { return errors_.empty(); }

 private:
  struct Entry {
    int line;
    int column;
    std::string text;
  };
  std::string file_;
  std::vector<Entry> errors_;
};

std::string Join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

// Reports keys of a mapping that are not in `known`; false if the node is not a mapping.
bool CheckKeys(const YAML::Node& node, const std::string& path,
               std::initializer_list<const char*> known, Errors* errors) {
  if (!node.IsMap()) {
    errors->Add(node.Mark(), path, "expected a mapping");
    return false;
  }
  for (const auto& kv : node) {
    const std::string key = kv.first.Scalar();
    bool found = false;
    for (const char* k : known)
      found = found || key == k;
    if (!found) {
      std::string list;
      for (const char* k : known)
        list += std::string(list.empty() ? "" : ", ") + k;
      errors->Add(kv.first.Mark(), Join(path, key), "unknown key (expected one of " + list + ")");
    }
  }
  return true;
}

std::optional<double> Number(const YAML::Node& node, const std::string& path, Errors* errors) {
  if (node.IsScalar() && node.Tag() != "!") {
    const std::string& s = node.Scalar();
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (!s.empty() && end != nullptr && *end == '\0' && std::isfinite(v)) return v;
  }
  errors->Add(
      node.Mark(), path,
      "expected a number, got '" + (node.IsScalar() ? node.Scalar() : std::string("?")) + "'");
  return std::nullopt;
}

// A decimal or 0x-hex integer.
std::optional<long long> Integer(const YAML::Node& node, const std::string& path, Errors* errors) {
  if (node.IsScalar() && node.Tag() != "!") {
    const std::string& s = node.Scalar();
    char* end = nullptr;
    const long long v = std::strtoll(s.c_str(), &end, 0);
    if (!s.empty() && end != nullptr && *end == '\0') return v;
  }
  errors->Add(
      node.Mark(), path,
      "expected an integer, got '" + (node.IsScalar() ? node.Scalar() : std::string("?")) + "'");
  return std::nullopt;
}

std::optional<std::string> Text(const YAML::Node& node, const std::string& path, Errors* errors) {
  if (node.IsScalar()) return node.Scalar();
  errors->Add(node.Mark(), path, "expected a string");
  return std::nullopt;
}

std::optional<bool> Bool(const YAML::Node& node, const std::string& path, Errors* errors) {
  if (node.IsScalar()) {
    const std::string& s = node.Scalar();
    if (s == "true") return true;
    if (s == "false") return false;
  }
  errors->Add(node.Mark(), path, "expected true or false");
  return std::nullopt;
}

// message: BJM1 | BJM2 | BJM3 | EJM1.
bool ReadMessage(const YAML::Node& node, const std::string& path, std::uint32_t* pgn,
                 io::JoystickProfile* profile, Errors* errors) {
  const std::optional<std::string> s = Text(node, path, errors);
  if (!s) return false;
  const struct {
    const char* name;
    std::uint32_t pgn;
  } names[] = {{"BJM1", io::kPgnBjm1},
               {"BJM2", io::kPgnBjm2},
               {"BJM3", io::kPgnBjm3},
               {"EJM1", io::kPgnEjm1}};
  for (const auto& n : names) {
    if (*s == n.name) {
      *pgn = n.pgn;
      *profile = n.pgn == io::kPgnEjm1 ? io::JoystickProfile::kEjm : io::JoystickProfile::kBjm;
      return true;
    }
  }
  errors->Add(node.Mark(), path,
              "unknown message '" + *s + "' (expected BJM1, BJM2, BJM3 or EJM1)");
  return false;
}

void ReadSourceAddress(const YAML::Node& node, const std::string& path, int* sa, Errors* errors) {
  if (node.IsScalar() && node.Scalar() == "any") {
    *sa = io::kAnySourceAddress;
    return;
  }
  const std::optional<long long> v = Integer(node, path, errors);
  if (!v) return;
  if (*v < 0 || *v > 255) {
    errors->Add(node.Mark(), path, "must be 0..255 (or any)");
    return;
  }
  *sa = static_cast<int>(*v);
}

// One axis: {message, axis, gain, source_address, deadband, curve, factor | exponent} or
// {dbc, signal, neutral, full, gain, deadband, curve, ...}.
void ReadAxis(const YAML::Node& node, const std::string& path, io::AxisBinding* b, Errors* errors) {
  if (!CheckKeys(node, path,
                 {"message", "axis", "dbc", "signal", "neutral", "full", "gain", "source_address",
                  "deadband", "curve", "factor", "exponent"},
                 errors)) {
    return;
  }
  *b = io::AxisBinding{};
  const bool j1939 = static_cast<bool>(node["message"]);
  const bool dbc = static_cast<bool>(node["dbc"]);
  if (j1939 == dbc) {
    errors->Add(node.Mark(), path, "give exactly one of 'message' (BJM1/BJM2/BJM3/EJM1) or 'dbc'");
    return;
  }
  if (j1939) {
    ReadMessage(node["message"], Join(path, "message"), &b->pgn, &b->profile, errors);
    if (node["signal"] || node["neutral"] || node["full"]) {
      errors->Add(node.Mark(), path, "'signal', 'neutral' and 'full' belong to 'dbc' axes");
    }
    if (!node["axis"]) {
      errors->Add(node.Mark(), path, "missing key 'axis' (x, y or theta)");
    } else if (const auto a = Text(node["axis"], Join(path, "axis"), errors)) {
      if (*a == "x") {
        b->axis = io::JoystickAxis::kX;
      } else if (*a == "y") {
        b->axis = io::JoystickAxis::kY;
      } else if (*a == "theta") {
        b->axis = io::JoystickAxis::kTheta;
      } else {
        errors->Add(node["axis"].Mark(), Join(path, "axis"), "expected x, y or theta");
      }
    }
  } else {
    b->profile = io::JoystickProfile::kDbc;
    if (const auto m = Text(node["dbc"], Join(path, "dbc"), errors)) b->dbc.message = *m;
    if (!node["signal"]) {
      errors->Add(node.Mark(), path, "missing key 'signal' (the DBC signal)");
    } else if (const auto s = Text(node["signal"], Join(path, "signal"), errors)) {
      b->dbc.signal = *s;
    }
    if (node["axis"]) errors->Add(node["axis"].Mark(), Join(path, "axis"), "not used with 'dbc'");
    if (node["neutral"]) {
      if (const auto v = Number(node["neutral"], Join(path, "neutral"), errors))
        b->dbc.neutral = *v;
    }
    if (!node["full"]) {
      errors->Add(node.Mark(), path, "missing key 'full' (the physical value at full deflection)");
    } else if (const auto v = Number(node["full"], Join(path, "full"), errors)) {
      b->dbc.full = *v;
    }
  }
  if (node["gain"]) {
    if (const auto v = Number(node["gain"], Join(path, "gain"), errors)) b->gain = *v;
  }
  if (node["source_address"]) {
    ReadSourceAddress(node["source_address"], Join(path, "source_address"), &b->source_address,
                      errors);
  }
  if (node["deadband"]) {
    if (const auto v = Number(node["deadband"], Join(path, "deadband"), errors)) b->deadband = *v;
  }
  std::string curve = "linear";
  if (node["curve"]) {
    if (const auto c = Text(node["curve"], Join(path, "curve"), errors)) curve = *c;
  }
  if (curve == "linear") {
    b->curve = {io::ResponseCurveKind::kLinear, 0.0};
    if (node["factor"] || node["exponent"]) {
      errors->Add(node.Mark(), path, "'factor' / 'exponent' need curve: expo / power");
    }
  } else if (curve == "expo") {
    b->curve = {io::ResponseCurveKind::kExpo, 0.0};
    if (!node["factor"]) {
      errors->Add(node["curve"].Mark(), path, "curve expo needs 'factor' (0..1)");
    } else if (const auto v = Number(node["factor"], Join(path, "factor"), errors)) {
      b->curve.factor = *v;
    }
  } else if (curve == "power") {
    b->curve = {io::ResponseCurveKind::kPower, 0.0};
    if (!node["exponent"]) {
      errors->Add(node["curve"].Mark(), path, "curve power needs 'exponent' (> 0)");
    } else if (const auto v = Number(node["exponent"], Join(path, "exponent"), errors)) {
      b->curve.factor = *v;
    }
  } else {
    errors->Add(node["curve"].Mark(), Join(path, "curve"), "expected linear, expo or power");
  }
}

// One button: {message, button, source_address} or {dbc, signal, pressed}.
void ReadButton(const YAML::Node& node, const std::string& path, io::ButtonBinding* b,
                Errors* errors) {
  if (!CheckKeys(node, path, {"message", "button", "dbc", "signal", "pressed", "source_address"},
                 errors)) {
    return;
  }
  *b = io::ButtonBinding{};
  const bool j1939 = static_cast<bool>(node["message"]);
  const bool dbc = static_cast<bool>(node["dbc"]);
  if (j1939 == dbc) {
    errors->Add(node.Mark(), path, "give exactly one of 'message' (BJM1/BJM2/BJM3) or 'dbc'");
    return;
  }
  if (j1939) {
    ReadMessage(node["message"], Join(path, "message"), &b->pgn, &b->profile, errors);
    if (!node["button"]) {
      errors->Add(node.Mark(), path, "missing key 'button' (1..12)");
    } else if (const auto v = Integer(node["button"], Join(path, "button"), errors)) {
      b->button = static_cast<int>(std::clamp<long long>(*v, -1, 1000));
    }
  } else {
    b->profile = io::JoystickProfile::kDbc;
    if (const auto m = Text(node["dbc"], Join(path, "dbc"), errors)) b->dbc.message = *m;
    if (!node["signal"]) {
      errors->Add(node.Mark(), path, "missing key 'signal' (the DBC signal)");
    } else if (const auto s = Text(node["signal"], Join(path, "signal"), errors)) {
      b->dbc.signal = *s;
    }
    if (node["pressed"]) {
      if (const auto v = Integer(node["pressed"], Join(path, "pressed"), errors)) {
        b->dbc.pressed_raw = *v;
      }
    }
  }
  if (node["source_address"]) {
    ReadSourceAddress(node["source_address"], Join(path, "source_address"), &b->source_address,
                      errors);
  }
}

bool UsesDbc(const io::JoystickMapping& m) {
  for (const io::AxisBinding* a : {&m.slew, &m.luff, &m.hoist, &m.jib, &m.travel, &m.trolley}) {
    if (a->profile == io::JoystickProfile::kDbc) return true;
  }
  for (const io::ButtonBinding* b :
       {&m.emergency_stop, &m.deadman, &m.ahc_toggle, &m.constant_tension_toggle, &m.mops_toggle}) {
    if (b->profile == io::JoystickProfile::kDbc) return true;
  }
  return false;
}

void ReadCrane(const YAML::Node& node, const std::string& path, io::JoystickMapping* m,
               Errors* errors) {
  if (!CheckKeys(node, path, {"axes", "buttons", "deadman_required"}, errors)) return;
  if (const YAML::Node axes = node["axes"]) {
    // Given axes replace the defaults: axes not listed are unbound.
    const struct {
      const char* key;
      io::AxisBinding* b;
    } all[] = {{"slew", &m->slew}, {"luff", &m->luff},     {"hoist", &m->hoist},
               {"jib", &m->jib},   {"travel", &m->travel}, {"trolley", &m->trolley}};
    for (const auto& e : all)
      *e.b = io::AxisBinding{};
    const std::string p = Join(path, "axes");
    if (CheckKeys(axes, p, {"slew", "luff", "hoist", "jib", "travel", "trolley"}, errors)) {
      for (const auto& e : all) {
        if (axes[e.key]) ReadAxis(axes[e.key], Join(p, e.key), e.b, errors);
      }
    }
  }
  if (const YAML::Node buttons = node["buttons"]) {
    const std::string p = Join(path, "buttons");
    if (CheckKeys(buttons, p, {"emergency_stop", "deadman", "ahc", "constant_tension", "mops"},
                  errors)) {
      const struct {
        const char* key;
        io::ButtonBinding* b;
      } all[] = {{"emergency_stop", &m->emergency_stop},
                 {"deadman", &m->deadman},
                 {"ahc", &m->ahc_toggle},
                 {"constant_tension", &m->constant_tension_toggle},
                 {"mops", &m->mops_toggle}};
      for (const auto& e : all) {
        if (buttons[e.key]) ReadButton(buttons[e.key], Join(p, e.key), e.b, errors);
      }
    }
  }
  if (node["deadman_required"]) {
    if (const auto v = Bool(node["deadman_required"], Join(path, "deadman_required"), errors)) {
      m->deadman_required = *v;
    }
  }
}

}  // namespace

JoystickMapLoad ParseJoystickMap(std::string_view text, const std::string& name,
                                 const std::string& base_dir) {
  JoystickMapLoad result;
  Errors errors(name);
  YAML::Node loaded;
  try {
    loaded = YAML::Load(std::string(text));
  } catch (const YAML::Exception& e) {
    errors.Add(e.mark, "", e.msg);
    result.errors = errors.Take();
    return result;
  }
  const YAML::Node& doc = loaded;  // const: lookups never add keys
  if (!doc.IsMap()) {
    errors.Add(doc.Mark(), "", "expected a mapping starting with 'liftsim_joystick_map: 1'");
    result.errors = errors.Take();
    return result;
  }
  CheckKeys(doc, "",
            {"liftsim_joystick_map", "dbc", "watchdog_ms", "max_frames_per_step", "cranes"},
            &errors);
  YAML::Mark dbc_mark = doc.Mark();
  if (!doc["liftsim_joystick_map"]) {
    errors.Add(doc.Mark(), "liftsim_joystick_map",
               "missing (a joystick map starts with 'liftsim_joystick_map: 1')");
  } else if (const auto v = Integer(doc["liftsim_joystick_map"], "liftsim_joystick_map", &errors);
             v && *v != kJoystickMapFormatVersion) {
    errors.Add(doc["liftsim_joystick_map"].Mark(), "liftsim_joystick_map",
               "unsupported version " + std::to_string(*v) + " (this liftsim reads 1)");
  }
  if (doc["dbc"]) {
    dbc_mark = doc["dbc"].Mark();
    if (const auto s = Text(doc["dbc"], "dbc", &errors)) {
      const std::filesystem::path p(*s);
      result.map.dbc_path = p.is_absolute() || base_dir.empty()
                                ? p.string()
                                : (std::filesystem::path(base_dir) / p).lexically_normal().string();
    }
  }
  if (doc["watchdog_ms"]) {
    if (const auto v = Number(doc["watchdog_ms"], "watchdog_ms", &errors)) {
      if (*v < 10.0 || *v > 10000.0) {
        errors.Add(doc["watchdog_ms"].Mark(), "watchdog_ms", "must be in [10, 10000] ms");
      } else {
        result.map.watchdog_timeout_ns = std::llround(*v * 1e6);
      }
    }
  }
  if (doc["max_frames_per_step"]) {
    if (const auto v = Integer(doc["max_frames_per_step"], "max_frames_per_step", &errors)) {
      if (*v < 1 || *v > 4096) {
        errors.Add(doc["max_frames_per_step"].Mark(), "max_frames_per_step", "must be 1..4096");
      } else {
        result.map.max_frames_per_step = static_cast<int>(*v);
      }
    }
  }
  std::vector<YAML::Mark> crane_marks;
  if (!doc["cranes"]) {
    errors.Add(doc.Mark(), "cranes", "missing (a list with one entry per --can input)");
  } else if (!doc["cranes"].IsSequence()) {
    errors.Add(doc["cranes"].Mark(), "cranes", "expected a list");
  } else {
    const YAML::Node cranes = doc["cranes"];
    for (std::size_t i = 0; i < cranes.size(); ++i) {
      io::JoystickMapping m;
      ReadCrane(cranes[i], "cranes[" + std::to_string(i) + "]", &m, &errors);
      result.map.cranes.push_back(m);
      crane_marks.push_back(cranes[i].Mark());
    }
  }
  if (!errors.empty()) {
    result.errors = errors.Take();
    return result;
  }

  // Resolve the DBC bindings, then check each crane's mapping.
  bool any_dbc = false;
  for (const io::JoystickMapping& m : result.map.cranes)
    any_dbc = any_dbc || UsesDbc(m);
  io::DbcDatabase db;
  if (any_dbc) {
    if (result.map.dbc_path.empty()) {
      errors.Add(doc.Mark(), "dbc", "'dbc' inputs need a DBC file: add 'dbc: FILE'");
    } else {
      io::DbcLoadResult loaded = io::LoadDbcFile(result.map.dbc_path);
      if (!loaded.ok()) {
        errors.Add(dbc_mark, "dbc", loaded.error);
      } else {
        db = std::move(loaded.database);
      }
    }
  }
  if (errors.empty()) {
    for (std::size_t i = 0; i < result.map.cranes.size(); ++i) {
      const std::string path = "cranes[" + std::to_string(i) + "]";
      io::JoystickMapping& m = result.map.cranes[i];
      std::string e = any_dbc ? io::ResolveDbcBindings(db, &m) : "";
      if (e.empty()) e = io::CheckJoystickMapping(m);
      if (!e.empty()) errors.Add(crane_marks[i], path, e);
    }
  }
  result.errors = errors.Take();
  return result;
}

JoystickMapLoad LoadJoystickMapFile(const std::string& path) {
  std::ifstream f(path);
  if (!f) {
    JoystickMapLoad r;
    r.errors.push_back(path + ": cannot open the joystick map file");
    return r;
  }
  std::stringstream ss;
  ss << f.rdbuf();
  return ParseJoystickMap(ss.str(), path, std::filesystem::path(path).parent_path().string());
}

io::CanCommandInputConfig CanInputConfigFor(const JoystickMapFile* map, std::size_t index) {
  io::CanCommandInputConfig config;
  config.crane_index = static_cast<int>(index);
  if (map == nullptr) return config;
  config.watchdog_timeout_ns = map->watchdog_timeout_ns;
  config.max_frames_per_step = map->max_frames_per_step;
  if (index < map->cranes.size()) config.mapping = map->cranes[index];
  return config;
}

}  // namespace liftsim::app
