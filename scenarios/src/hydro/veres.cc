#include "liftsim/scenarios/hydro/veres.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <limits>
#include <numbers>

#include "liftsim/scenarios/hydro/rao.h"
#include "liftsim/scenarios/hydro/rigid_body.h"
#include "text_file.h"

namespace liftsim::scenarios::hydro {

using internal::IntsOnLine;
using internal::IsBlank;
using internal::Num;
using internal::NumbersOnLine;
using internal::ParseDouble;
using internal::ParseInt;
using internal::Quote;
using internal::TextFile;
using internal::Tokens;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDegToRad = kPi / 180.0;

const Eigen::Matrix<double, 6, 1> kAxisSigns =
    (Eigen::Matrix<double, 6, 1>() << -1, -1, 1, -1, -1, 1).finished();

// Reads the header (lines 1..10 or 1..11) of a .re1/.re7/.re8 file. `next` is set to the first
// line after it.
Result<VeresHeader> ReadHeader(const TextFile& file, bool re7, int* next) {
  VeresHeader h;
  for (int l = 1; l <= 6; ++l) {
    if (auto e = internal::ExpectLine(file, l, "the 6 text lines of the header")) return *e;
    h.text.emplace_back(file.line(l));
  }
  auto rho_g = NumbersOnLine(file, 7, 2, "RHO GRAV");
  if (!rho_g) return rho_g.error();
  h.water_density_kgpm3 = (*rho_g)[0];
  h.gravity_mps2 = (*rho_g)[1];
  if (!(h.water_density_kgpm3 > 0.0) || !(h.gravity_mps2 > 0.0)) {
    return file.Error(7, "RHO and GRAV must be positive");
  }
  auto dims = NumbersOnLine(file, 8, 3, "LPP BREADTH DRAUGHT");
  if (!dims) return dims.error();
  h.lpp_m = (*dims)[0];
  h.breadth_m = (*dims)[1];
  h.draught_m = (*dims)[2];
  if (!(h.lpp_m > 0.0) || !(h.breadth_m > 0.0) || !(h.draught_m > 0.0)) {
    return file.Error(8, "LPP, BREADTH and DRAUGHT must be positive");
  }
  auto cg = NumbersOnLine(file, 9, 2, "LCG VCG");
  if (!cg) return cg.error();
  h.lcg_m = (*cg)[0];
  h.vcg_m = (*cg)[1];
  int counts_line = 10;
  if (re7) {
    if (auto e = internal::ExpectLine(file, 10, "the version line or NVEL NHEAD NFREQ NDOF")) {
      return *e;
    }
    const auto tokens = Tokens(file.line(10));
    if (tokens.size() == 2) {
      h.version = 2;  // "-1 2"
      auto v = IntsOnLine(file, 10, 2, "the version line");
      if (!v) return v.error();
      if ((*v)[1] != 2) {
        return file.Error(
            10, "unknown .re7 version " + std::to_string((*v)[1]) + " (1 and 2 are known)");
      }
      counts_line = 11;
    }
  }
  auto counts = IntsOnLine(file, counts_line, 4, "NVEL NHEAD NFREQ NDOF");
  if (!counts) return counts.error();
  h.num_speeds = (*counts)[0];
  h.num_headings = (*counts)[1];
  h.num_frequencies = (*counts)[2];
  h.num_dofs = (*counts)[3];
  auto bound = [&](int v, int hi, const char* name) -> std::optional<HydroError> {
    if (v < 1 || v > hi) {
      return file.Error(counts_line, std::string(name) + " " + std::to_string(v) +
                                         " is outside 1.." + std::to_string(hi));
    }
    return std::nullopt;
  };
  if (auto e = bound(h.num_speeds, kMaxVeresSpeeds, "NVEL")) return *e;
  if (auto e = bound(h.num_headings, kMaxVeresHeadings, "NHEAD")) return *e;
  if (auto e = bound(h.num_frequencies, kMaxVeresFrequencies, "NFREQ")) return *e;
  if (h.num_dofs != 6) {
    return file.Error(counts_line,
                      "NDOF " + std::to_string(h.num_dofs) + ": only 6-DOF data is supported");
  }
  *next = counts_line + 1;
  return h;
}

Result<VeresSpeed> ReadSpeedLine(const TextFile& file, int line) {
  auto v = NumbersOnLine(file, line, 5, "VEL SINKAGE TRIM XMTN ZMTN");
  if (!v) return v.error();
  return VeresSpeed{(*v)[0], (*v)[1], (*v)[2], (*v)[3], (*v)[4]};
}

Result<Mat6> ReadMatrix(const TextFile& file, int first_line, const std::string& what) {
  Mat6 m;
  for (int r = 0; r < 6; ++r) {
    auto row = NumbersOnLine(file, first_line + r, 6, what + " row " + std::to_string(r + 1));
    if (!row) return row.error();
    for (int c = 0; c < 6; ++c)
      m(r, c) = (*row)[c];
  }
  return m;
}

// The single number on a heading or frequency line, checked against the grid of the first
// speed/heading block.
Result<double> ReadGridValue(const TextFile& file, int line, const char* what,
                             std::vector<double>* grid, std::size_t index, bool first_pass,
                             const char* unit) {
  auto v = NumbersOnLine(file, line, 1, what);
  if (!v) return v.error();
  const double value = (*v)[0];
  if (first_pass) {
    for (double g : *grid) {
      if (g == value) {
        return file.Error(
            line, std::string(what) + " " + Num(value) + " " + unit + " appears twice in the grid");
      }
    }
    grid->push_back(value);
  } else if ((*grid)[index] != value) {
    return file.Error(line, std::string(what) + " " + Num(value) + " " + unit + " differs from " +
                                Num((*grid)[index]) + " " + unit +
                                " at the same position of the first block");
  }
  return value;
}

}  // namespace

const VeresCoefficients::Block& VeresCoefficients::at(int speed, int heading, int frequency) const {
  const auto nh = heading_deg.size();
  const auto nf = omega_radps.size();
  return blocks[(static_cast<std::size_t>(speed) * nh + static_cast<std::size_t>(heading)) * nf +
                static_cast<std::size_t>(frequency)];
}

const Complex6& VeresTransferFunctions::at(int speed, int heading, int frequency) const {
  const auto nh = heading_deg.size();
  const auto nf = omega_radps.size();
  return values[(static_cast<std::size_t>(speed) * nh + static_cast<std::size_t>(heading)) * nf +
                static_cast<std::size_t>(frequency)];
}

Result<VeresCoefficients> ReadVeresRe7(const std::string& path) {
  auto read = TextFile::Read(path);
  if (!read) return read.error();
  const TextFile& file = *read;
  VeresCoefficients out;
  out.file = path;
  int line = 0;
  auto header = ReadHeader(file, /*re7=*/true, &line);
  if (!header) return header.error();
  out.header = *header;
  const VeresHeader& h = out.header;
  auto mass = ReadMatrix(file, line, "mass matrix");
  if (!mass) return mass.error();
  out.mass = *mass;
  line += 6;
  const bool v2 = h.version == 2;
  const int block_lines = 1 + (v2 ? 36 : 18) + 1;
  // The declared grid must fit in the file before anything is allocated for it.
  const long long needed = static_cast<long long>(h.num_speeds) *
                           (1 + static_cast<long long>(h.num_headings) *
                                    (1 + static_cast<long long>(h.num_frequencies) * block_lines));
  if (needed > file.line_count() - line + 1) {
    // Parse anyway to report the first missing line; the count check only prevents allocation.
  } else {
    out.blocks.reserve(static_cast<std::size_t>(h.num_speeds) * h.num_headings * h.num_frequencies);
  }
  for (int s = 0; s < h.num_speeds; ++s) {
    auto speed = ReadSpeedLine(file, line++);
    if (!speed) return speed.error();
    out.speeds.push_back(*speed);
    for (int ih = 0; ih < h.num_headings; ++ih) {
      auto heading = ReadGridValue(file, line++, "heading", &out.heading_deg,
                                   static_cast<std::size_t>(ih), s == 0, "deg");
      if (!heading) return heading.error();
      for (int iw = 0; iw < h.num_frequencies; ++iw) {
        const int block_start = line;
        auto w = ReadGridValue(file, line++, "frequency", &out.omega_radps,
                               static_cast<std::size_t>(iw), s == 0 && ih == 0, "rad/s");
        if (!w) return w.error();
        if (!(*w > 0.0)) return file.Error(block_start, "frequency must be positive");
        const std::string where = " (heading " + Num(*heading) + " deg, " + Num(*w) + " rad/s)";
        VeresCoefficients::Block b;
        struct Part {
          Mat6* m;
          const char* name;
          bool present;
        };
        const Part parts[] = {{&b.added_mass, "added mass", true},
                              {&b.added_mass_additional, "additional added mass", v2},
                              {&b.damping, "damping", true},
                              {&b.damping_additional, "additional damping", v2},
                              {&b.restoring, "restoring", true},
                              {&b.restoring_additional, "additional restoring", v2}};
        for (const Part& p : parts) {
          if (!p.present) continue;
          auto m = ReadMatrix(file, line, std::string(p.name) + where);
          if (!m) return m.error();
          *p.m = *m;
          line += 6;
        }
        auto roll = NumbersOnLine(file, line++, 3, "viscous roll damping Bv1 Bv2 Bv2L" + where);
        if (!roll) return roll.error();
        b.roll = {(*roll)[0], (*roll)[1], (*roll)[2]};
        out.blocks.push_back(b);
      }
    }
  }
  for (int l = line; l <= file.line_count(); ++l) {
    if (!IsBlank(file.line(l))) {
      return file.Error(l, "unexpected content after the last block (the header declares " +
                               std::to_string(h.num_speeds) + " speed(s), " +
                               std::to_string(h.num_headings) + " headings and " +
                               std::to_string(h.num_frequencies) + " frequencies)");
    }
  }
  return out;
}

Result<VeresTransferFunctions> ReadVeresTransferFunctions(const std::string& path) {
  auto read = TextFile::Read(path);
  if (!read) return read.error();
  const TextFile& file = *read;
  VeresTransferFunctions out;
  out.file = path;
  int line = 0;
  auto header = ReadHeader(file, /*re7=*/false, &line);
  if (!header) return header.error();
  out.header = *header;
  const VeresHeader& h = out.header;
  const long long needed = static_cast<long long>(h.num_speeds) *
                           (1 + static_cast<long long>(h.num_headings) *
                                    (1 + static_cast<long long>(h.num_frequencies) * 7));
  if (needed <= file.line_count() - line + 1) {
    out.values.reserve(static_cast<std::size_t>(h.num_speeds) * h.num_headings * h.num_frequencies);
  }
  for (int s = 0; s < h.num_speeds; ++s) {
    auto speed = ReadSpeedLine(file, line++);
    if (!speed) return speed.error();
    out.speeds.push_back(*speed);
    for (int ih = 0; ih < h.num_headings; ++ih) {
      auto heading = ReadGridValue(file, line++, "heading", &out.heading_deg,
                                   static_cast<std::size_t>(ih), s == 0, "deg");
      if (!heading) return heading.error();
      for (int iw = 0; iw < h.num_frequencies; ++iw) {
        const int wline = line;
        auto w = ReadGridValue(file, line++, "frequency", &out.omega_radps,
                               static_cast<std::size_t>(iw), s == 0 && ih == 0, "rad/s");
        if (!w) return w.error();
        if (!(*w > 0.0)) return file.Error(wline, "frequency must be positive");
        Complex6 x{};
        for (int d = 0; d < 6; ++d) {
          auto v = NumbersOnLine(file, line, 3, "DOF RE IM");
          if (!v) return v.error();
          if ((*v)[0] != d + 1) {
            return file.Error(line, "expected DOF " + std::to_string(d + 1) + ", found " +
                                        Quote(Tokens(file.line(line))[0]));
          }
          x[d] = {(*v)[1], (*v)[2]};
          ++line;
        }
        out.values.push_back(x);
      }
    }
  }
  for (int l = line; l <= file.line_count(); ++l) {
    if (!IsBlank(file.line(l))) {
      return file.Error(l, "unexpected content after the last block (the header declares " +
                               std::to_string(h.num_speeds) + " speed(s), " +
                               std::to_string(h.num_headings) + " headings and " +
                               std::to_string(h.num_frequencies) + " frequencies)");
    }
  }
  return out;
}

// ----------------------------------------------------------------------------------------- .hyd

Result<VeresHydrostatics> ReadVeresHyd(const std::string& path) {
  auto read = TextFile::Read(path);
  if (!read) return read.error();
  const TextFile& file = *read;
  struct Key {
    const char* label;  // the line starts with this (case-insensitive)
    double* target;
    bool found = false;
  };
  VeresHydrostatics out;
  out.file = path;
  Key keys[] = {{"Length between perpendiculars", &out.lpp_m},
                {"Breadth", &out.breadth_m},
                {"Draught", &out.draught_m},
                {"Displacement", &out.displacement_t},
                {"Vertical center of bouyancy", &out.kb_m},
                {"Vertical center of gravity", &out.vcg_m},
                {"Longitudinal center of bouyancy", &out.lcb_m},
                {"Longitudinal center of gravity", &out.lcg_m},
                {"Block coefficient", &out.block_coefficient},
                {"Water plane area coefficient", &out.waterplane_coefficient},
                {"Longitudinal metacentric height", &out.gm_longitudinal_m},
                {"Transverse metacentric height", &out.gm_transverse_m},
                {"Roll radius of gyration", &out.r44_m},
                {"Pitch radius of gyration", &out.r55_m},
                {"Yaw radius of gyration", &out.r66_m}};
  auto starts_with = [](std::string_view text, std::string_view prefix) {
    if (text.size() < prefix.size()) return false;
    for (std::size_t i = 0; i < prefix.size(); ++i) {
      if (std::tolower(static_cast<unsigned char>(text[i])) !=
          std::tolower(static_cast<unsigned char>(prefix[i]))) {
        return false;
      }
    }
    return true;
  };
  for (int l = 1; l <= file.line_count(); ++l) {
    std::string_view text = file.line(l);
    while (!text.empty() && (text.front() == ' ' || text.front() == '\t'))
      text.remove_prefix(1);
    for (Key& k : keys) {
      if (!starts_with(text, k.label)) continue;
      if (k.found) {
        return file.Error(l, std::string("'") + k.label + "' appears twice");
      }
      // The values are the trailing numeric tokens, '*' marking the applied one.
      const auto tokens = Tokens(text);
      std::vector<std::pair<double, bool>> values;
      for (auto it = tokens.rbegin(); it != tokens.rend(); ++it) {
        std::string_view t = *it;
        bool star = false;
        if (!t.empty() && t.back() == '*') {
          star = true;
          t.remove_suffix(1);
        }
        const auto v = ParseDouble(t);
        if (!v) break;
        values.insert(values.begin(), {*v, star});
      }
      if (values.empty()) {
        return file.Error(l, std::string("'") + k.label + "' has no value");
      }
      double value = values.back().first;
      for (const auto& [v, star] : values) {
        if (star) value = v;
      }
      *k.target = value;
      k.found = true;
      break;
    }
  }
  for (const Key& k : keys) {
    if (!k.found) return HydroError{path, 0, std::string("no '") + k.label + "' line"};
  }
  if (!(out.lpp_m > 0.0) || !(out.breadth_m > 0.0) || !(out.draught_m > 0.0) ||
      !(out.displacement_t > 0.0)) {
    return HydroError{path, 0, "Lpp, breadth, draught and displacement must be positive"};
  }
  return out;
}

// -------------------------------------------------------------------------------- conversion

double VeresHeadingToV(double heading_veres_deg) {
  double b = std::fmod(heading_veres_deg + 180.0, 360.0);
  if (b < 0.0) b += 360.0;
  if (b >= 180.0) b -= 360.0;
  return b * kDegToRad;
}

Mat6 VeresFrame::MatrixToV(const Mat6& k_R_veres) const {
  const Mat6 t = kAxisSigns.asDiagonal();
  return MatrixToOrigin(t * k_R_veres * t, p_VR_m);
}

Complex6 VeresFrame::VectorToV(const Complex6& x_R_veres, double wavenumber_radpm,
                               double heading_V_rad, bool motion) const {
  Complex6 x;
  for (int i = 0; i < 6; ++i)
    x[i] = kAxisSigns(i) * x_R_veres[i];
  x = motion ? MotionToOrigin(x, p_VR_m) : ForceToOrigin(x, p_VR_m);
  return Scale(x, WavePhaseAt(p_VR_m, wavenumber_radpm, heading_V_rad));
}

double VeresLoad::ViscousRollDamping(int i_frequency, double heading_V_rad) const {
  if (i_frequency < 0 || static_cast<std::size_t>(i_frequency) >= roll_damping_linear.size() ||
      roll_damping_linearized.size() != roll_damping_linear.size() || veres_heading_deg.empty() ||
      !std::isfinite(heading_V_rad)) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  const auto& row = roll_damping_linearized[static_cast<std::size_t>(i_frequency)];
  // VERES heading of this V heading, or of its mirror image (beta -> -beta).
  double h = std::fmod(heading_V_rad / kDegToRad - 180.0, 360.0);
  if (h < 0.0) h += 360.0;
  if (h > 180.0) h = 360.0 - h;
  double linearized = 0.0;
  const auto& hs = veres_heading_deg;
  if (hs.size() == 1) {
    linearized = row[0];
  } else {
    std::size_t hi = 1;
    while (hi + 1 < hs.size() && hs[hi] < h)
      ++hi;
    const double t = std::clamp((h - hs[hi - 1]) / (hs[hi] - hs[hi - 1]), 0.0, 1.0);
    linearized = (1.0 - t) * row[hi - 1] + t * row[hi];
  }
  return roll_damping_linear[static_cast<std::size_t>(i_frequency)] + linearized;
}

Result<VeresLoad> LoadVeres(const std::string& stem, const VeresOptions& options) {
  namespace fs = std::filesystem;
  auto exists = [](const std::string& p) {
    std::error_code ec;
    return fs::is_regular_file(p, ec);
  };
  VeresLoad out;
  HydroDatabase& db = out.database;

  const std::string f7 = stem + ".re7";
  if (!exists(f7)) return HydroError{f7, 0, "no such file (a VERES database needs the .re7)"};
  auto re7 = ReadVeresRe7(f7);
  if (!re7) return re7.error();
  out.files.push_back(f7);
  const VeresHeader& h = re7->header;
  out.header = h;
  if (options.speed_index < 0 || options.speed_index >= h.num_speeds) {
    return HydroError{f7, 0,
                      "speed index " + std::to_string(options.speed_index) +
                          " is outside the file's " + std::to_string(h.num_speeds) + " speed(s)"};
  }
  const int s = options.speed_index;
  out.speed = re7->speeds[static_cast<std::size_t>(s)];
  if (out.speed.speed_mps != 0.0) {
    return HydroError{f7, 0,
                      "speed " + Num(out.speed.speed_mps) +
                          " m/s: only zero-speed data converts to a HydroDatabase "
                          "(coefficients at forward speed depend on heading and encounter "
                          "frequency)"};
  }
  if (out.speed.sinkage_m != 0.0 || out.speed.trim_deg != 0.0) {
    out.notes.push_back(f7 + ": sinkage " + Num(out.speed.sinkage_m) + " m and trim " +
                        Num(out.speed.trim_deg) + " deg are ignored");
  }
  db.water_density_kgpm3 = h.water_density_kgpm3;
  db.gravity_mps2 = h.gravity_mps2;
  db.water_depth_m = std::numeric_limits<double>::infinity();
  out.notes.push_back(
      "water depth taken as infinite (VERES strip theory, deep-water wave "
      "numbers k = w^2 / g)");

  VeresFrame frame;
  frame.p_VR_m = Vec3(-out.speed.x_motion_m, 0.0, out.speed.z_motion_m - h.draught_m);
  out.p_VR_m = frame.p_VR_m;

  // Frequencies: ascending order for the database.
  const auto nw = re7->omega_radps.size();
  const auto nh = re7->heading_deg.size();
  std::vector<std::size_t> w_order(nw);
  for (std::size_t i = 0; i < nw; ++i)
    w_order[i] = i;
  std::sort(w_order.begin(), w_order.end(), [&](std::size_t a, std::size_t b) {
    return re7->omega_radps[a] < re7->omega_radps[b];
  });
  std::vector<std::size_t> h_order(nh);
  for (std::size_t i = 0; i < nh; ++i)
    h_order[i] = i;
  std::sort(h_order.begin(), h_order.end(), [&](std::size_t a, std::size_t b) {
    return re7->heading_deg[a] < re7->heading_deg[b];
  });
  for (std::size_t i : h_order) {
    const double hd = re7->heading_deg[i];
    if (hd < 0.0 || hd > 180.0) {
      return HydroError{f7, 0,
                        "heading " + Num(hd) +
                            " deg outside 0..180 deg (VERES lists one side of a "
                            "centreline-symmetric hull)"};
    }
    out.veres_heading_deg.push_back(hd);
  }

  // A, B, C are heading independent at zero speed: take heading 0 of the file and check.
  db.has_mass = true;
  db.mass = frame.MatrixToV(re7->mass);
  db.has_restoring = true;
  for (std::size_t k = 0; k < nw; ++k) {
    const std::size_t iw = w_order[k];
    const auto& b0 = re7->at(s, 0, static_cast<int>(iw));
    for (std::size_t ih = 1; ih < nh; ++ih) {
      const auto& b = re7->at(s, static_cast<int>(ih), static_cast<int>(iw));
      const auto differs = [](const Mat6& x, const Mat6& y) {
        return (x - y).norm() > 1e-6 * std::max(1.0, x.norm());
      };
      if (differs(b.added_mass, b0.added_mass) || differs(b.damping, b0.damping) ||
          differs(b.restoring, b0.restoring)) {
        return HydroError{f7, 0,
                          "the coefficients at " + Num(re7->omega_radps[iw]) +
                              " rad/s differ between headings " + Num(re7->heading_deg[0]) +
                              " and " + Num(re7->heading_deg[ih]) + " deg (zero speed expected)"};
      }
    }
    db.omega_radps.push_back(re7->omega_radps[iw]);
    Mat6 a = b0.added_mass;
    Mat6 b = b0.damping;
    Mat6 c = b0.restoring;
    if (options.include_additional_matrices) {
      a += b0.added_mass_additional;
      b += b0.damping_additional;
      c += b0.restoring_additional;
    }
    db.added_mass.push_back(frame.MatrixToV(a));
    db.damping.push_back(frame.MatrixToV(b));
    if (k == 0) db.restoring = frame.MatrixToV(c);
    out.additional_added_mass.push_back(frame.MatrixToV(b0.added_mass_additional));
    out.additional_damping.push_back(frame.MatrixToV(b0.damping_additional));
    out.additional_restoring.push_back(frame.MatrixToV(b0.restoring_additional));
    out.roll_damping_linear.push_back(b0.roll.linear);
    out.roll_damping_quadratic.push_back(b0.roll.quadratic);
    std::vector<double> lin;
    for (std::size_t ih : h_order) {
      lin.push_back(re7->at(s, static_cast<int>(ih), static_cast<int>(iw)).roll.linearized);
    }
    out.roll_damping_linearized.push_back(lin);
  }
  for (std::size_t k = 1; k < nw; ++k) {
    const auto& b = re7->at(s, 0, static_cast<int>(w_order[k]));
    const Mat6 c = options.include_additional_matrices ? Mat6(b.restoring + b.restoring_additional)
                                                       : b.restoring;
    if ((frame.MatrixToV(c) - db.restoring).norm() > 1e-6 * db.restoring.norm()) {
      out.notes.push_back(f7 +
                          ": the restoring differs between frequencies; the lowest "
                          "frequency's is used");
      break;
    }
  }
  if (h.version == 2) {
    out.notes.push_back(
        f7 + (options.include_additional_matrices
                  ? ": additional (tank) matrices added to A, B and C"
                  : ": additional (tank) matrices kept apart (VeresLoad::additional_*)"));
  }

  // Headings in V: beta = h + 180 deg, mirrored to the port side when asked.
  std::vector<double> v_headings;  // ascending
  std::vector<int> source;         // index into h_order, negative - 1 for a mirror image
  for (std::size_t k = 0; k < h_order.size(); ++k) {
    v_headings.push_back(VeresHeadingToV(out.veres_heading_deg[k]));
    source.push_back(static_cast<int>(k));
  }
  // VERES 0..180 deg maps to beta -180..0 deg, ascending.
  if (options.mirror_port_starboard) {
    for (std::size_t k = h_order.size(); k-- > 0;) {
      const double beta = -v_headings[k];
      if (beta <= 1e-12) continue;  // beta = 0 is its own mirror image
      v_headings.push_back(beta);
      source.push_back(-static_cast<int>(k) - 1);
    }
    out.notes.push_back(
        "headings mirrored to the port side (symmetric hull): sway, roll and yaw "
        "change sign");
  }
  for (std::size_t k = 1; k < v_headings.size(); ++k) {
    if (!(v_headings[k] > v_headings[k - 1])) {
      return HydroError{f7, 0, "the converted headings are not ascending"};
    }
  }

  auto convert_table = [&](const VeresTransferFunctions& tf, bool motion,
                           std::vector<double>* omega, std::vector<double>* heading,
                           std::vector<Complex6>* values) -> std::optional<HydroError> {
    if (tf.header.num_speeds != h.num_speeds || tf.heading_deg.size() != nh ||
        tf.omega_radps.size() != nw) {
      return HydroError{tf.file, 0, "the grid (speeds, headings, frequencies) differs from " + f7};
    }
    for (std::size_t i = 0; i < nh; ++i) {
      if (tf.heading_deg[i] != re7->heading_deg[i]) {
        return HydroError{tf.file, 0,
                          "heading " + Num(tf.heading_deg[i]) + " deg differs from " + f7 + "'s " +
                              Num(re7->heading_deg[i]) + " deg"};
      }
    }
    for (std::size_t i = 0; i < nw; ++i) {
      if (tf.omega_radps[i] != re7->omega_radps[i]) {
        return HydroError{tf.file, 0,
                          "frequency " + Num(tf.omega_radps[i]) + " rad/s differs from " + f7 +
                              "'s " + Num(re7->omega_radps[i]) + " rad/s"};
      }
    }
    if (tf.speeds[static_cast<std::size_t>(s)].x_motion_m != out.speed.x_motion_m ||
        tf.speeds[static_cast<std::size_t>(s)].z_motion_m != out.speed.z_motion_m) {
      return HydroError{tf.file, 0, "the motion-coordinate origin differs from " + f7 + "'s"};
    }
    *omega = db.omega_radps;
    *heading = v_headings;
    values->clear();
    values->reserve(nw * v_headings.size());
    const Eigen::Matrix<double, 6, 1> mirror =
        (Eigen::Matrix<double, 6, 1>() << 1, -1, 1, -1, 1, -1).finished();
    for (std::size_t k = 0; k < nw; ++k) {
      const std::size_t iw = w_order[k];
      const double wavenumber = WaveNumber(re7->omega_radps[iw], h.gravity_mps2, db.water_depth_m);
      for (std::size_t j = 0; j < v_headings.size(); ++j) {
        const int src = source[j];
        const std::size_t kh = static_cast<std::size_t>(src >= 0 ? src : -src - 1);
        const Complex6& raw = tf.at(s, static_cast<int>(h_order[kh]), static_cast<int>(iw));
        Complex6 x = frame.VectorToV(raw, wavenumber, v_headings[kh], motion);
        if (src < 0) {
          for (int d = 0; d < 6; ++d)
            x[d] *= mirror(d);
        }
        values->push_back(x);
      }
    }
    return std::nullopt;
  };

  const std::string f8 = stem + ".re8";
  if (exists(f8)) {
    auto re8 = ReadVeresTransferFunctions(f8);
    if (!re8) return re8.error();
    out.files.push_back(f8);
    if (auto e = convert_table(*re8, false, &db.excitation_omega_radps, &db.excitation_heading_rad,
                               &db.excitation)) {
      return *e;
    }
  } else if (options.require_re8) {
    return HydroError{f8, 0,
                      "no such file (wave excitation; set require_re8 = false to load "
                      "without it)"};
  }
  const std::string f1 = stem + ".re1";
  if (exists(f1)) {
    auto re1 = ReadVeresTransferFunctions(f1);
    if (!re1) return re1.error();
    out.files.push_back(f1);
    if (auto e =
            convert_table(*re1, true, &db.rao_omega_radps, &db.rao_heading_rad, &db.motion_rao)) {
      return *e;
    }
  }
  const std::string fh = stem + ".hyd";
  if (exists(fh)) {
    auto hyd = ReadVeresHyd(fh);
    if (!hyd) return hyd.error();
    out.files.push_back(fh);
    out.hydrostatics = *hyd;
  }
  for (std::size_t i = 0; i < out.files.size(); ++i) {
    if (i) db.source += ", ";
    db.source += out.files[i];
  }
  return out;
}

}  // namespace liftsim::scenarios::hydro
