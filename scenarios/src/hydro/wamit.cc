#include "liftsim/scenarios/hydro/wamit.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <numbers>
#include <set>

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

int RotationalCount(int i, int j) {
  return (i >= 3 ? 1 : 0) + (j >= 3 ? 1 : 0);
}

std::string PairText(int i, int j) {
  return "(" + std::to_string(i + 1) + "," + std::to_string(j + 1) + ")";
}

// First non-blank line at or after `line`; line_count() + 1 if none.
int NextContentLine(const TextFile& file, int line) {
  while (line <= file.line_count() && IsBlank(file.line(line)))
    ++line;
  return line;
}

// True when the line's first token is not a number (a NUMHDR header line).
bool IsHeaderLine(const TextFile& file, int line) {
  const auto tokens = Tokens(file.line(line));
  return !tokens.empty() && !ParseDouble(tokens[0]).has_value();
}

std::optional<HydroError> CheckScaling(const WamitScaling& s, const std::string& file) {
  if (!(s.water_density_kgpm3 > 0.0) || !std::isfinite(s.water_density_kgpm3)) {
    return HydroError{file, 0, "water density must be positive, got " + Num(s.water_density_kgpm3)};
  }
  if (!(s.gravity_mps2 > 0.0) || !std::isfinite(s.gravity_mps2)) {
    return HydroError{file, 0, "gravity must be positive, got " + Num(s.gravity_mps2)};
  }
  if (!(s.ulen_m > 0.0) || !std::isfinite(s.ulen_m)) {
    return HydroError{file, 0, "ULEN must be positive, got " + Num(s.ulen_m)};
  }
  return std::nullopt;
}

// A mode index token (1..6).
std::optional<HydroError> ModeIndex(const TextFile& file, int line, std::string_view token,
                                    const char* name, int* out) {
  const auto v = ParseInt(token);
  if (!v) {
    return file.Error(line, Quote(token) + " (" + name + ") is not an integer mode index");
  }
  if (*v < 1 || *v > 6) {
    return file.Error(line, "mode index " + std::to_string(*v) + " (" + name +
                                ") is outside 1..6: only single-body databases without "
                                "generalized modes are supported");
  }
  *out = *v - 1;
  return std::nullopt;
}

}  // namespace

// ------------------------------------------------------------------------------------------ .1

Result<WamitRadiation> ReadWamit1(const std::string& path, const WamitScaling& scaling) {
  if (auto e = CheckScaling(scaling, path)) return *e;
  auto read = TextFile::Read(path);
  if (!read) return read.error();
  const TextFile& file = *read;

  struct Entry {
    double a = 0.0;
    double b = 0.0;
  };
  struct Block {
    double period = 0.0;
    int first_line = 0;
    int last_line = 0;
    std::map<std::pair<int, int>, Entry> entries;
  };
  std::vector<Block> blocks;
  std::map<double, int> block_of_period;

  int line = NextContentLine(file, 1);
  if (line <= file.line_count() && IsHeaderLine(file, line)) line = NextContentLine(file, line + 1);
  for (; line <= file.line_count(); line = NextContentLine(file, line + 1)) {
    const auto tokens = Tokens(file.line(line));
    if (tokens.size() != 4 && tokens.size() != 5) {
      return file.Error(line,
                        "expected 5 values (PER I J Abar Bbar), or 4 (PER I J Abar) for "
                        "PER = -1 and 0, found " +
                            std::to_string(tokens.size()));
    }
    const auto period = ParseDouble(tokens[0]);
    if (!period) return file.Error(line, Quote(tokens[0]) + " (PER) is not a finite number");
    const bool limit = (*period == -1.0 || *period == 0.0);
    if (!limit && !(*period > 0.0)) {
      return file.Error(line, "PER " + Num(*period) +
                                  " is neither a wave period (> 0) nor a limit (-1: zero "
                                  "frequency, 0: infinite frequency)");
    }
    if (!limit && tokens.size() != 5) {
      return file.Error(line, "expected 5 values (PER I J Abar Bbar) for a wave period, found 4");
    }
    int i = 0;
    int j = 0;
    if (auto e = ModeIndex(file, line, tokens[1], "I", &i)) return *e;
    if (auto e = ModeIndex(file, line, tokens[2], "J", &j)) return *e;
    Entry entry;
    const auto a = ParseDouble(tokens[3]);
    if (!a) return file.Error(line, Quote(tokens[3]) + " (Abar) is not a finite number");
    entry.a = *a;
    if (tokens.size() == 5) {
      const auto b = ParseDouble(tokens[4]);
      if (!b) return file.Error(line, Quote(tokens[4]) + " (Bbar) is not a finite number");
      entry.b = *b;
    }
    if (blocks.empty() || blocks.back().period != *period) {
      if (auto it = block_of_period.find(*period); it != block_of_period.end()) {
        return file.Error(line, "PER " + Num(*period) +
                                    " appears again; its lines started at line " +
                                    std::to_string(blocks[it->second].first_line) +
                                    " (each period must be one block of lines)");
      }
      block_of_period[*period] = static_cast<int>(blocks.size());
      blocks.push_back(Block{*period, line, line, {}});
    }
    Block& block = blocks.back();
    block.last_line = line;
    if (!block.entries.emplace(std::make_pair(i, j), entry).second) {
      return file.Error(line,
                        "pair " + PairText(i, j) + " is listed twice for PER " + Num(*period));
    }
  }

  WamitRadiation out;
  out.file = path;
  const double rho = scaling.water_density_kgpm3;
  const double L = scaling.ulen_m;
  const Block* reference = nullptr;
  std::vector<const Block*> waves;
  for (const Block& block : blocks) {
    if (block.period == -1.0 || block.period == 0.0) {
      Mat6 a = Mat6::Zero();
      for (const auto& [ij, e] : block.entries) {
        a(ij.first, ij.second) = e.a * rho * std::pow(L, 3 + RotationalCount(ij.first, ij.second));
      }
      if (block.period == -1.0) {
        out.has_zero_frequency = true;
        out.added_mass_zero = a;
      } else {
        out.has_infinite_frequency = true;
        out.added_mass_infinite = a;
      }
      continue;
    }
    if (reference == nullptr) {
      reference = &block;
    } else {
      for (const auto& [ij, e] : reference->entries) {
        if (!block.entries.count(ij)) {
          return file.Error(
              block.first_line,
              "PER " + Num(block.period) + " (lines " + std::to_string(block.first_line) + "-" +
                  std::to_string(block.last_line) + ") lacks the pair " +
                  PairText(ij.first, ij.second) + " that PER " + Num(reference->period) +
                  " (line " + std::to_string(reference->first_line) + ") lists");
        }
      }
      for (const auto& [ij, e] : block.entries) {
        if (!reference->entries.count(ij)) {
          return file.Error(
              block.first_line,
              "PER " + Num(block.period) + " (lines " + std::to_string(block.first_line) + "-" +
                  std::to_string(block.last_line) + ") lists the pair " +
                  PairText(ij.first, ij.second) + " that PER " + Num(reference->period) +
                  " (line " + std::to_string(reference->first_line) + ") lacks");
        }
      }
    }
    waves.push_back(&block);
  }
  if (waves.empty()) {
    return HydroError{path, 0,
                      "no wave periods (PER > 0): the file holds no frequency-dependent data"};
  }
  for (const auto& [ij, e] : reference->entries)
    out.pairs.push_back(ij);
  std::sort(waves.begin(), waves.end(),
            [](const Block* x, const Block* y) { return x->period > y->period; });
  for (const Block* block : waves) {
    const double omega = 2.0 * kPi / block->period;
    Mat6 a = Mat6::Zero();
    Mat6 b = Mat6::Zero();
    for (const auto& [ij, e] : block->entries) {
      const double scale = rho * std::pow(L, 3 + RotationalCount(ij.first, ij.second));
      a(ij.first, ij.second) = e.a * scale;
      b(ij.first, ij.second) = e.b * scale * omega;
    }
    out.omega_radps.push_back(omega);
    out.added_mass.push_back(a);
    out.damping.push_back(b);
  }
  return out;
}

// ------------------------------------------------------------------------------------ .3 / .4

namespace {

enum class WaveTableKind { kExcitation, kMotion };

Result<WamitWaveTable> ReadWaveTable(const std::string& path, const WamitScaling& scaling,
                                     WaveTableKind kind) {
  if (auto e = CheckScaling(scaling, path)) return *e;
  auto read = TextFile::Read(path);
  if (!read) return read.error();
  const TextFile& file = *read;

  struct Line {
    int line;
    int mode;
    double mod, pha_deg, re, im;
  };
  struct HeadingBlock {
    double beta_deg;
    int first_line;
    std::vector<Line> lines;
  };
  struct PeriodBlock {
    double period;
    int first_line;
    std::vector<HeadingBlock> headings;
  };
  std::vector<PeriodBlock> periods;
  std::set<double> seen_periods;

  int line = NextContentLine(file, 1);
  if (line <= file.line_count() && IsHeaderLine(file, line)) line = NextContentLine(file, line + 1);
  for (; line <= file.line_count(); line = NextContentLine(file, line + 1)) {
    auto values = NumbersOnLine(file, line, 7, "PER BETA I Mod Pha Re Im");
    if (!values) return values.error();
    const std::vector<double>& v = *values;
    const double period = v[0];
    if (period == -1.0 || period == 0.0) continue;  // limits: not part of the wave table
    if (!(period > 0.0)) {
      return file.Error(line, "PER " + Num(period) + " is not a wave period (> 0)");
    }
    int mode = 0;
    if (auto e = ModeIndex(file, line, Tokens(file.line(line))[2], "I", &mode)) return *e;
    if (periods.empty() || periods.back().period != period) {
      if (!seen_periods.insert(period).second) {
        return file.Error(
            line, "PER " + Num(period) + " appears again (each period must be one block of lines)");
      }
      periods.push_back(PeriodBlock{period, line, {}});
    }
    PeriodBlock& pb = periods.back();
    if (pb.headings.empty() || pb.headings.back().beta_deg != v[1]) {
      for (const HeadingBlock& hb : pb.headings) {
        if (hb.beta_deg == v[1]) {
          return file.Error(line, "BETA " + Num(v[1]) + " deg appears again for PER " +
                                      Num(period) + " (first at line " +
                                      std::to_string(hb.first_line) + ")");
        }
      }
      pb.headings.push_back(HeadingBlock{v[1], line, {}});
    }
    HeadingBlock& hb = pb.headings.back();
    for (const Line& l : hb.lines) {
      if (l.mode == mode) {
        return file.Error(line, "mode " + std::to_string(mode + 1) + " is listed twice for PER " +
                                    Num(period) + ", BETA " + Num(v[1]) + " deg");
      }
    }
    hb.lines.push_back(Line{line, mode, v[3], v[4], v[5], v[6]});
  }
  if (periods.empty()) return HydroError{path, 0, "no wave periods (PER > 0) in the file"};

  // The grid must be complete: every period lists the same headings (in the same order) and
  // every (period, heading) the same modes.
  const PeriodBlock& ref = periods.front();
  const HeadingBlock& ref_heading = ref.headings.front();
  std::array<bool, 6> modes{};
  for (const Line& l : ref_heading.lines)
    modes[l.mode] = true;
  for (const PeriodBlock& pb : periods) {
    if (pb.headings.size() != ref.headings.size()) {
      return file.Error(pb.first_line,
                        "PER " + Num(pb.period) + " lists " + std::to_string(pb.headings.size()) +
                            " headings, PER " + Num(ref.period) + " (line " +
                            std::to_string(ref.first_line) + ") lists " +
                            std::to_string(ref.headings.size()) + ": the grid must be complete");
    }
    for (std::size_t h = 0; h < pb.headings.size(); ++h) {
      const HeadingBlock& hb = pb.headings[h];
      if (hb.beta_deg != ref.headings[h].beta_deg) {
        return file.Error(hb.first_line, "heading " + std::to_string(h + 1) + " of PER " +
                                             Num(pb.period) + " is BETA " + Num(hb.beta_deg) +
                                             " deg, but " + Num(ref.headings[h].beta_deg) +
                                             " deg for PER " + Num(ref.period) + " (line " +
                                             std::to_string(ref.headings[h].first_line) + ")");
      }
      std::array<bool, 6> here{};
      for (const Line& l : hb.lines)
        here[l.mode] = true;
      if (here != modes) {
        for (int m = 0; m < 6; ++m) {
          if (here[m] != modes[m]) {
            return file.Error(hb.first_line,
                              "PER " + Num(pb.period) + ", BETA " + Num(hb.beta_deg) + " deg " +
                                  (here[m] ? "lists" : "lacks") + " mode " + std::to_string(m + 1) +
                                  ", which PER " + Num(ref.period) + ", BETA " +
                                  Num(ref_heading.beta_deg) + " deg (line " +
                                  std::to_string(ref_heading.first_line) + ") " +
                                  (here[m] ? "lacks" : "lists"));
          }
        }
      }
    }
  }

  // Mod and Pha must agree with Re and Im (a damaged digit shows up here). Tiny values next to
  // the mode's largest one carry no meaningful phase (WAMIT prints noise there).
  std::array<double, 6> max_mod{};
  for (const PeriodBlock& pb : periods) {
    for (const HeadingBlock& hb : pb.headings) {
      for (const Line& l : hb.lines)
        max_mod[l.mode] = std::max(max_mod[l.mode], std::abs(l.mod));
    }
  }
  for (const PeriodBlock& pb : periods) {
    for (const HeadingBlock& hb : pb.headings) {
      for (const Line& l : hb.lines) {
        const std::complex<double> polar = std::polar(l.mod, l.pha_deg * kDegToRad);
        const std::complex<double> rect(l.re, l.im);
        if (l.mod < 0.0 ||
            std::abs(polar - rect) > 1e-3 * std::abs(l.mod) + 1e-6 * max_mod[l.mode]) {
          return file.Error(l.line, "Mod " + Num(l.mod) + " and Pha " + Num(l.pha_deg) +
                                        " deg disagree with Re " + Num(l.re) + " and Im " +
                                        Num(l.im));
        }
      }
    }
  }

  // Sort: ascending frequency (descending period), ascending heading.
  std::vector<std::size_t> period_order(periods.size());
  for (std::size_t i = 0; i < periods.size(); ++i)
    period_order[i] = i;
  std::sort(period_order.begin(), period_order.end(),
            [&](std::size_t a, std::size_t b) { return periods[a].period > periods[b].period; });
  std::vector<std::size_t> heading_order(ref.headings.size());
  for (std::size_t i = 0; i < heading_order.size(); ++i)
    heading_order[i] = i;
  std::sort(heading_order.begin(), heading_order.end(), [&](std::size_t a, std::size_t b) {
    return ref.headings[a].beta_deg < ref.headings[b].beta_deg;
  });

  WamitWaveTable out;
  out.file = path;
  out.modes_present = modes;
  const double rho = scaling.water_density_kgpm3;
  const double g = scaling.gravity_mps2;
  const double L = scaling.ulen_m;
  for (std::size_t h : heading_order)
    out.heading_rad.push_back(ref.headings[h].beta_deg * kDegToRad);
  out.values.reserve(periods.size() * heading_order.size());
  for (std::size_t p : period_order) {
    out.omega_radps.push_back(2.0 * kPi / periods[p].period);
    for (std::size_t h : heading_order) {
      Complex6 x{};
      for (const Line& l : periods[p].headings[h].lines) {
        const bool rotation = l.mode >= 3;
        const double scale = kind == WaveTableKind::kExcitation
                                 ? rho * g * std::pow(L, rotation ? 3 : 2)
                                 : (rotation ? 1.0 / L : 1.0);
        x[l.mode] = std::complex<double>(l.re, l.im) * scale;
      }
      out.values.push_back(x);
    }
  }
  return out;
}

}  // namespace

Result<WamitWaveTable> ReadWamit3(const std::string& path, const WamitScaling& scaling) {
  return ReadWaveTable(path, scaling, WaveTableKind::kExcitation);
}

Result<WamitWaveTable> ReadWamit4(const std::string& path, const WamitScaling& scaling) {
  return ReadWaveTable(path, scaling, WaveTableKind::kMotion);
}

// ----------------------------------------------------------------------------------------- .hst

Result<Mat6> ReadWamitHst(const std::string& path, const WamitScaling& scaling) {
  if (auto e = CheckScaling(scaling, path)) return *e;
  auto read = TextFile::Read(path);
  if (!read) return read.error();
  const TextFile& file = *read;
  Mat6 c = Mat6::Zero();
  std::array<std::array<int, 6>, 6> seen{};
  int count = 0;
  int line = NextContentLine(file, 1);
  if (line <= file.line_count() && IsHeaderLine(file, line)) line = NextContentLine(file, line + 1);
  for (; line <= file.line_count(); line = NextContentLine(file, line + 1)) {
    const auto tokens = Tokens(file.line(line));
    if (tokens.size() != 3) {
      return file.Error(line,
                        "expected 3 values (I J Cbar), found " + std::to_string(tokens.size()));
    }
    int i = 0;
    int j = 0;
    if (auto e = ModeIndex(file, line, tokens[0], "I", &i)) return *e;
    if (auto e = ModeIndex(file, line, tokens[1], "J", &j)) return *e;
    const auto value = ParseDouble(tokens[2]);
    if (!value) return file.Error(line, Quote(tokens[2]) + " (Cbar) is not a finite number");
    if (seen[i][j] != 0) {
      return file.Error(line, "pair " + PairText(i, j) + " is listed twice (first at line " +
                                  std::to_string(seen[i][j]) + ")");
    }
    seen[i][j] = line;
    c(i, j) = *value * scaling.water_density_kgpm3 * scaling.gravity_mps2 *
              std::pow(scaling.ulen_m, 2 + RotationalCount(i, j));
    ++count;
  }
  // WAMIT writes all 36 pairs of a body; fewer means a damaged or truncated file.
  if (count != 36) {
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j) {
        if (seen[i][j] == 0) {
          return HydroError{path, file.line_count(),
                            "lists " + std::to_string(count) + " of the 36 (I,J) pairs, not " +
                                PairText(i, j) + " (WAMIT writes all 36: truncated?)"};
        }
      }
    }
  }
  return c;
}

// ----------------------------------------------------------------------------------------- .frc

namespace {

// Sequential reader of a WAMIT input file whose values may be followed by comments.
class FrcCursor {
 public:
  explicit FrcCursor(const TextFile& file) : file_(file) {}

  // The next non-blank line, or an error naming `what`.
  Result<int> Next(std::string_view what) {
    line_ = NextContentLine(file_, line_ + 1);
    if (auto e = internal::ExpectLine(file_, line_, what)) return *e;
    return line_;
  }
  // `count` leading numbers of the next line.
  Result<std::vector<double>> Numbers(int count, std::string_view what) {
    auto l = Next(what);
    if (!l) return l.error();
    return NumbersOnLine(file_, *l, count, what, /*allow_trailing=*/true);
  }
  // A leading integer in [lo, hi] on the next line.
  Result<int> Int(int lo, int hi, std::string_view what) {
    auto l = Next(what);
    if (!l) return l.error();
    auto v = IntsOnLine(file_, *l, 1, what, /*allow_trailing=*/true);
    if (!v) return v.error();
    const int value = (*v)[0];
    if (value < lo || value > hi) {
      return file_.Error(*l, std::string(what) + " " + std::to_string(value) + " is outside " +
                                 std::to_string(lo) + ".." + std::to_string(hi));
    }
    return value;
  }
  // `count` numbers spread over as many lines as needed (up to the comment on each line).
  std::optional<HydroError> Skip(long long count, std::string_view what) {
    while (count > 0) {
      auto l = Next(what);
      if (!l) return l.error();
      const auto tokens = Tokens(file_.line(*l));
      long long here = 0;
      for (auto t : tokens) {
        if (!ParseDouble(t) || here == count) break;
        ++here;
      }
      if (here == 0) {
        return file_.Error(
            *l, Quote(tokens[0]) + " is not a number (expected " + std::string(what) + ")");
      }
      count -= here;
    }
    return std::nullopt;
  }
  Result<Mat6> Matrix(std::string_view what) {
    Mat6 m;
    for (int r = 0; r < 6; ++r) {
      auto row = Numbers(6, std::string(what) + " row " + std::to_string(r + 1));
      if (!row) return row.error();
      for (int c = 0; c < 6; ++c)
        m(r, c) = (*row)[c];
    }
    return m;
  }
  int line() const { return line_; }

 private:
  const TextFile& file_;
  int line_ = 0;
};

int LeadingNumberCount(std::string_view line) {
  int n = 0;
  for (auto t : Tokens(line)) {
    if (!ParseDouble(t)) break;
    ++n;
  }
  return n;
}

}  // namespace

Result<WamitFrc> ReadWamitFrc(const std::string& path, int form) {
  if (form < 0 || form > 2) return HydroError{path, 0, "frc form must be 0 (detect), 1 or 2"};
  auto read = TextFile::Read(path);
  if (!read) return read.error();
  const TextFile& file = *read;
  FrcCursor cur(file);
  WamitFrc out;
  out.file = path;
  if (auto l = cur.Next("the header line"); !l) return l.error();
  {
    auto l = cur.Next("IOPTN(1..9)");
    if (!l) return l.error();
    if (auto v = IntsOnLine(file, *l, 1, "IOPTN", true); !v) return v.error();
  }
  if (form == 0) {
    // Form 1 has three numbers (the 2nd row of XPRDCT) on the 5th content line, form 2 one
    // integer (IMASS).
    int l = 0;
    int content = 0;
    for (int i = 1; i <= file.line_count(); ++i) {
      if (IsBlank(file.line(i))) continue;
      if (++content == 5) {
        l = i;
        break;
      }
    }
    if (l == 0) return HydroError{path, file.line_count(), "truncated: too few lines for a .frc"};
    const int n = LeadingNumberCount(file.line(l));
    if (n >= 3) {
      form = 1;
    } else if (n == 1) {
      form = 2;
    } else {
      return file.Error(l,
                        "cannot tell the .frc form: expected 3 numbers (XPRDCT, form 1) or "
                        "IMASS (form 2)");
    }
  }
  out.form = form;
  if (form == 1) {
    auto vcg = cur.Numbers(1, "VCG");
    if (!vcg) return vcg.error();
    out.vcg_m = (*vcg)[0];
    out.p_G_m = Vec3(0.0, 0.0, out.vcg_m);
    for (int r = 0; r < 3; ++r) {
      auto row = cur.Numbers(3, "XPRDCT row " + std::to_string(r + 1));
      if (!row) return row.error();
      for (int c = 0; c < 3; ++c)
        out.radii_of_gyration_m(r, c) = (*row)[c];
    }
  } else {
    auto rho = cur.Numbers(1, "RHO");
    if (!rho) return rho.error();
    if (!((*rho)[0] > 0.0)) return file.Error(cur.line(), "RHO must be positive");
    out.water_density_kgpm3 = (*rho)[0];
    auto cg = cur.Numbers(3, "XCG YCG ZCG");
    if (!cg) return cg.error();
    out.p_G_m = Vec3((*cg)[0], (*cg)[1], (*cg)[2]);
    out.vcg_m = (*cg)[2];
    auto imass = cur.Int(0, 1, "IMASS");
    if (!imass) return imass.error();
    if (*imass == 1) {
      auto m = cur.Matrix("mass matrix");
      if (!m) return m.error();
      out.has_mass_matrix = true;
      out.mass_matrix = *m;
    }
    auto idamp = cur.Int(0, 1, "IDAMP");
    if (!idamp) return idamp.error();
    if (*idamp == 1) {
      auto m = cur.Matrix("external damping matrix");
      if (!m) return m.error();
      out.has_external_damping = true;
      out.external_damping = *m;
    }
    auto istif = cur.Int(0, 1, "ISTIF");
    if (!istif) return istif.error();
    if (*istif == 1) {
      auto m = cur.Matrix("external stiffness matrix");
      if (!m) return m.error();
      out.has_external_stiffness = true;
      out.external_stiffness = *m;
    }
  }
  auto nbetah = cur.Int(0, 100000, "NBETAH");
  if (!nbetah) return nbetah.error();
  if (auto e = cur.Skip(*nbetah, "BETAH values")) return *e;
  auto nfield = cur.Int(0, 10000000, "NFIELD");
  if (!nfield) return nfield.error();
  if (auto e = cur.Skip(3LL * *nfield, "XFIELD coordinates")) return *e;
  return out;
}

Mat6 MassMatrixFromFrcForm1(const WamitFrc& frc, double mass_kg, double x_G_m, double y_G_m) {
  Mat6 m = Mat6::Zero();
  const Vec3 c(x_G_m, y_G_m, frc.vcg_m);
  const Mat3 s = Skew(c);
  m.topLeftCorner<3, 3>() = mass_kg * Mat3::Identity();
  m.topRightCorner<3, 3>() = -mass_kg * s;
  m.bottomLeftCorner<3, 3>() = mass_kg * s;
  for (int r = 0; r < 3; ++r) {
    for (int col = 0; col < 3; ++col) {
      const double radius = frc.radii_of_gyration_m(r, col);
      m(3 + r, 3 + col) = mass_kg * radius * std::abs(radius);
    }
  }
  return m;
}

// ------------------------------------------------------------------------------------------ .ss

Result<StateSpaceRadiation> ReadStateSpaceRadiation(const std::string& path) {
  auto read = TextFile::Read(path);
  if (!read) return read.error();
  const TextFile& file = *read;
  StateSpaceRadiation ss;
  ss.file = path;
  if (auto e = internal::ExpectLine(file, 1, "the header line")) return *e;
  ss.header = std::string(file.line(1));
  auto enabled = IntsOnLine(file, 2, 6, "the 6 enabled-DOF flags", true);
  if (!enabled) return enabled.error();
  for (int i = 0; i < 6; ++i) {
    const int flag = (*enabled)[i];
    if (flag != 0 && flag != 1) {
      return file.Error(2, "enabled-DOF flag " + std::to_string(i + 1) + " is " +
                               std::to_string(flag) + ", not 0 or 1");
    }
    ss.enabled_dofs[i] = flag == 1;
  }
  auto n_line = IntsOnLine(file, 3, 1, "the number of radiation states", true);
  if (!n_line) return n_line.error();
  const int n = (*n_line)[0];
  if (n < 1 || n > kMaxStateSpaceStates) {
    return file.Error(3, "number of radiation states " + std::to_string(n) + " is outside 1.." +
                             std::to_string(kMaxStateSpaceStates));
  }
  auto per_dof = IntsOnLine(file, 4, 6, "the radiation states per DOF", true);
  if (!per_dof) return per_dof.error();
  int sum = 0;
  for (int i = 0; i < 6; ++i) {
    const int k = (*per_dof)[i];
    if (k < 0 || k > n) {
      return file.Error(4, "states of DOF " + std::to_string(i + 1) + " (" + std::to_string(k) +
                               ") outside 0.." + std::to_string(n));
    }
    if (k > 0 && !ss.enabled_dofs[i]) {
      return file.Error(4, "DOF " + std::to_string(i + 1) + " is disabled on line 2 but has " +
                               std::to_string(k) + " states");
    }
    ss.states_per_dof[i] = k;
    sum += k;
  }
  if (sum != n) {
    return file.Error(4, "the states per DOF sum to " + std::to_string(sum) + ", line 3 says " +
                             std::to_string(n));
  }
  // Every remaining line is a matrix row: N rows of A, N of B, 6 of C.
  const long long expected_lines = 4LL + 2LL * n + 6;
  if (file.line_count() < expected_lines) {
    const int first_missing = file.line_count() + 1;
    std::string what = first_missing <= 4 + n ? "row " + std::to_string(first_missing - 4) + " of A"
                       : first_missing <= 4 + 2 * n
                           ? "row " + std::to_string(first_missing - 4 - n) + " of B"
                           : "row " + std::to_string(first_missing - 4 - 2 * n) + " of C";
    return file.Error(first_missing, "unexpected end of file (the file has " +
                                         std::to_string(file.line_count()) + " lines, " +
                                         std::to_string(expected_lines) + " expected for " +
                                         std::to_string(n) + " states): expected " + what);
  }
  ss.a.resize(n, n);
  ss.b.resize(n, 6);
  ss.c.resize(6, n);
  for (int r = 0; r < n; ++r) {
    auto row = NumbersOnLine(file, 5 + r, n, "row " + std::to_string(r + 1) + " of A");
    if (!row) return row.error();
    for (int c = 0; c < n; ++c)
      ss.a(r, c) = (*row)[c];
  }
  for (int r = 0; r < n; ++r) {
    auto row = NumbersOnLine(file, 5 + n + r, 6, "row " + std::to_string(r + 1) + " of B");
    if (!row) return row.error();
    for (int c = 0; c < 6; ++c)
      ss.b(r, c) = (*row)[c];
  }
  for (int r = 0; r < 6; ++r) {
    auto row = NumbersOnLine(file, 5 + 2 * n + r, n, "row " + std::to_string(r + 1) + " of C");
    if (!row) return row.error();
    for (int c = 0; c < n; ++c)
      ss.c(r, c) = (*row)[c];
  }
  for (int l = 5 + 2 * n + 6; l <= file.line_count(); ++l) {
    if (!IsBlank(file.line(l))) {
      return file.Error(l, "unexpected content after the last row of C");
    }
  }
  return ss;
}

Eigen::Matrix<std::complex<double>, 6, 6> StateSpaceFrequencyResponse(const StateSpaceRadiation& ss,
                                                                      double omega_radps) {
  const int n = ss.num_states();
  Eigen::MatrixXcd m = -ss.a.cast<std::complex<double>>();
  m.diagonal().array() += std::complex<double>(0.0, omega_radps);
  const Eigen::MatrixXcd x = m.partialPivLu().solve(ss.b.cast<std::complex<double>>());
  Eigen::Matrix<std::complex<double>, 6, 6> k = ss.c.cast<std::complex<double>>() * x;
  (void)n;
  return k;
}

// ------------------------------------------------------------------------------------- LoadWamit

Result<WamitLoad> LoadWamit(const std::string& stem, const WamitOptions& options) {
  if (auto e = CheckScaling(options.scaling, stem)) return *e;
  if (!(options.water_depth_m > 0.0)) {
    return HydroError{stem, 0, "water depth must be positive (infinity for deep water)"};
  }
  namespace fs = std::filesystem;
  auto exists = [](const std::string& p) {
    std::error_code ec;
    return fs::is_regular_file(p, ec);
  };
  WamitLoad out;
  HydroDatabase& db = out.database;
  db.water_density_kgpm3 = options.scaling.water_density_kgpm3;
  db.gravity_mps2 = options.scaling.gravity_mps2;
  db.water_depth_m = options.water_depth_m;

  // Radiation (.1) is required.
  const std::string f1 = stem + ".1";
  if (!exists(f1))
    return HydroError{f1, 0, "no such file (a WAMIT database needs at least the .1)"};
  auto radiation = ReadWamit1(f1, options.scaling);
  if (!radiation) return radiation.error();
  out.files.push_back(f1);
  db.omega_radps = radiation->omega_radps;
  db.added_mass = radiation->added_mass;
  db.damping = radiation->damping;
  db.has_added_mass_zero = radiation->has_zero_frequency;
  db.added_mass_zero = radiation->added_mass_zero;
  db.has_added_mass_infinite = radiation->has_infinite_frequency;
  db.added_mass_infinite = radiation->added_mass_infinite;
  if (!db.has_added_mass_infinite) {
    out.notes.push_back(f1 + ": no infinite-frequency limit (PER = 0)");
  }

  const std::string f3 = stem + ".3";
  if (exists(f3)) {
    auto exc = ReadWamit3(f3, options.scaling);
    if (!exc) return exc.error();
    out.files.push_back(f3);
    db.excitation_omega_radps = exc->omega_radps;
    db.excitation_heading_rad = exc->heading_rad;
    db.excitation = exc->values;
    for (int m = 0; m < 6; ++m) {
      if (!exc->modes_present[m]) {
        out.notes.push_back(f3 + ": mode " + std::to_string(m + 1) + " not listed, taken as zero");
      }
    }
  } else {
    out.notes.push_back(f3 + ": absent, no wave excitation");
  }

  const std::string f4 = stem + ".4";
  if (exists(f4)) {
    auto rao = ReadWamit4(f4, options.scaling);
    if (!rao) return rao.error();
    out.files.push_back(f4);
    db.rao_omega_radps = rao->omega_radps;
    db.rao_heading_rad = rao->heading_rad;
    db.motion_rao = rao->values;
  }

  const std::string ffrc = stem + ".frc";
  if (exists(ffrc)) {
    auto frc = ReadWamitFrc(ffrc, options.frc_form);
    if (!frc) return frc.error();
    out.files.push_back(ffrc);
    out.frc = *frc;
  }

  // Mass matrix and the CoG for the gravity terms.
  std::optional<double> mass_kg;
  Vec3 p_VG = Vec3::Zero();
  if (options.mass) {
    if (!(options.mass->mass_kg > 0.0))
      return HydroError{stem, 0, "options.mass: mass must be positive"};
    db.has_mass = true;
    db.mass = RigidBodyMassMatrix(*options.mass);
    mass_kg = options.mass->mass_kg;
    p_VG = options.mass->p_VG_m;
    out.notes.push_back("mass matrix from the options (m = " + Num(*mass_kg) + " kg)");
  } else if (out.frc && out.frc->form == 2 && out.frc->has_mass_matrix) {
    db.has_mass = true;
    db.mass = out.frc->mass_matrix;
    mass_kg = out.frc->mass_matrix(0, 0);
    p_VG = out.frc->p_G_m;
    out.notes.push_back(ffrc + ": mass matrix from IMASS (form 2), CoG from XCG YCG ZCG");
  } else if (out.frc && out.frc->form == 1 && options.frc_mass_kg) {
    db.has_mass = true;
    mass_kg = *options.frc_mass_kg;
    db.mass = MassMatrixFromFrcForm1(*out.frc, *mass_kg, options.frc_x_G_m, options.frc_y_G_m);
    p_VG = Vec3(options.frc_x_G_m, options.frc_y_G_m, out.frc->vcg_m);
    out.notes.push_back(ffrc + ": mass matrix from VCG and XPRDCT (form 1) with m = " +
                        Num(*mass_kg) + " kg from the options");
  } else {
    out.notes.push_back("no mass matrix: give the mass properties (no .frc with a mass)");
  }
  if (out.frc && out.frc->has_external_stiffness) {
    out.notes.push_back(ffrc + ": external stiffness (ISTIF) read but not added to the restoring");
  }

  const std::string fhst = stem + ".hst";
  if (exists(fhst)) {
    auto hst = ReadWamitHst(fhst, options.scaling);
    if (!hst) return hst.error();
    out.files.push_back(fhst);
    out.hydrostatic_restoring = *hst;
    if (options.hst_includes_gravity) {
      db.has_restoring = true;
      db.restoring = *hst;
      out.notes.push_back(fhst + ": taken as including the gravity terms (as WAMIT writes it)");
    } else if (mass_kg) {
      const Mat6 gravity = GravityRestoring(*mass_kg, p_VG, db.gravity_mps2);
      db.has_restoring = true;
      db.restoring = *hst + gravity;
      out.notes.push_back(fhst + ": hydrostatics only; added the gravity terms C44 = C55 += " +
                          Num(gravity(3, 3)) + " (-m g z_G), C46 += " + Num(gravity(3, 5)) +
                          ", C56 += " + Num(gravity(4, 5)) + " N m/rad");
    } else {
      out.notes.push_back(fhst +
                          ": hydrostatics only and no mass given: restoring left out "
                          "(has_restoring false; see hydrostatic_restoring)");
    }
  } else {
    out.notes.push_back(fhst + ": absent, no restoring");
  }

  const std::string fss = stem + ".ss";
  if (exists(fss)) {
    auto ss = ReadStateSpaceRadiation(fss);
    if (!ss) return ss.error();
    out.files.push_back(fss);
    out.state_space = std::move(*ss);
  }

  for (std::size_t i = 0; i < out.files.size(); ++i) {
    if (i) db.source += ", ";
    db.source += out.files[i];
  }
  return out;
}

}  // namespace liftsim::scenarios::hydro
