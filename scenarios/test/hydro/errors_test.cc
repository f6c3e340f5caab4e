// Wrong, truncated and inconsistent database files: damaged copies of the real files, made here,
// must give an error that names the file and the line, and never crash.

#include <gtest/gtest.h>

#include <filesystem>
#include <random>
#include <string>

#include "liftsim/scenarios/hydro/veres.h"
#include "liftsim/scenarios/hydro/wamit.h"
#include "test_files.h"

namespace liftsim::scenarios::hydro {
namespace {

using testing::BargeStem;
using testing::CopyStem;
using testing::DamagedCopy;
using testing::ReadText;
using testing::ScratchDir;
using testing::SupplyStem;
using testing::WriteText;

using Lines = std::vector<std::string>;

// The error names `file` and `line` and its message contains `text`.
template <typename T>
void ExpectError(const Result<T>& r, const std::string& file, int line, const std::string& text) {
  ASSERT_FALSE(r.ok()) << "expected an error containing \"" << text << "\"";
  EXPECT_EQ(r.error().file, file);
  EXPECT_EQ(r.error().line, line) << r.error().ToString();
  EXPECT_NE(r.error().message.find(text), std::string::npos) << r.error().ToString();
  // ToString puts the position first, as compilers do.
  if (line > 0) {
    EXPECT_EQ(r.error().ToString().rfind(file + ":" + std::to_string(line) + ": ", 0), 0u);
  }
}

// ---------------------------------------------------------------------------------- WAMIT .1

TEST(WamitErrors, TruncatedInsideALine) {
  const std::string f = ScratchDir() + "/barge.1";
  DamagedCopy(BargeStem() + ".1", f, [](Lines& l) {
    l.resize(500);
    l[499] = l[499].substr(0, 20);
  });
  ExpectError(ReadWamit1(f, {}), f, 500, "expected 5 values (PER I J Abar Bbar)");
}

TEST(WamitErrors, TruncatedAtALineEndLeavesAPeriodIncomplete) {
  const std::string f = ScratchDir() + "/barge.1";
  DamagedCopy(BargeStem() + ".1", f, [](Lines& l) { l.resize(l.size() - 3); });
  // The last period (1.25664 s) starts at line 1011 and now lacks (5,5), (6,6) and (5,1).
  ExpectError(ReadWamit1(f, {}), f, 1011, "lacks the pair");
}

TEST(WamitErrors, NonNumericToken) {
  const std::string f = ScratchDir() + "/barge.1";
  DamagedCopy(BargeStem() + ".1", f,
              [](Lines& l) { l[24].replace(l[24].find("2.920453E+04"), 12, "2.92O453E+04"); });
  ExpectError(ReadWamit1(f, {}), f, 25, "'2.92O453E+04' (Abar) is not a finite number");
  DamagedCopy(BargeStem() + ".1", f,
              [](Lines& l) { l[20].replace(l[20].find("1.779421E+03"), 12, "NaN"); });
  ExpectError(ReadWamit1(f, {}), f, 21, "'NaN' (Abar) is not a finite number");
}

TEST(WamitErrors, PeriodMissingForOneDofPair) {
  const std::string f = ScratchDir() + "/barge.1";
  // Line 215 is PER 6.28319 s, pair (3,3); that period's lines are 211-220.
  DamagedCopy(BargeStem() + ".1", f, [](Lines& l) { l.erase(l.begin() + 214); });
  ExpectError(ReadWamit1(f, {}), f, 211, "PER 6.28319 (lines 211-219) lacks the pair (3,3)");
}

TEST(WamitErrors, ModeIndexAndRepeatedPeriod) {
  const std::string dir = ScratchDir();
  WriteText(dir + "/a.1", "  8.0  3  3  1.0  1.0\n  8.0  7  3  1.0  1.0\n");
  ExpectError(ReadWamit1(dir + "/a.1", {}), dir + "/a.1", 2, "mode index 7 (I) is outside 1..6");
  WriteText(dir + "/b.1", "  8.0  3  3  1.0  1.0\n  4.0  3  3  1.0  1.0\n  8.0  3  3  1.0  1.0\n");
  ExpectError(ReadWamit1(dir + "/b.1", {}), dir + "/b.1", 3, "PER 8 appears again");
  WriteText(dir + "/c.1", "  8.0  3  3  1.0  1.0\n  8.0  3  3  1.0  1.0\n");
  ExpectError(ReadWamit1(dir + "/c.1", {}), dir + "/c.1", 2, "pair (3,3) is listed twice");
  WriteText(dir + "/d.1", "  -2.0  3  3  1.0\n");
  ExpectError(ReadWamit1(dir + "/d.1", {}), dir + "/d.1", 1, "PER -2 is neither");
  WriteText(dir + "/e.1", "  -1.0  3  3  1.0\n");
  ExpectError(ReadWamit1(dir + "/e.1", {}), dir + "/e.1", 0, "no wave periods");
  ExpectError(ReadWamit1(dir + "/missing.1", {}), dir + "/missing.1", 0, "no such file");
}

// ---------------------------------------------------------------------------------- WAMIT .3

TEST(WamitErrors, InconsistentHeadingCount) {
  const std::string f = ScratchDir() + "/barge.3";
  // Each period is 37 headings x 6 modes = 222 lines; period 51 starts at line 11101. Drop its
  // heading -170 deg (lines 11107-11112).
  DamagedCopy(BargeStem() + ".3", f,
              [](Lines& l) { l.erase(l.begin() + 11106, l.begin() + 11112); });
  ExpectError(ReadWamit3(f, {}), f, 11101, "lists 36 headings");
}

TEST(WamitErrors, ModulusDisagreesWithRealAndImaginaryParts) {
  const std::string f = ScratchDir() + "/barge.3";
  DamagedCopy(BargeStem() + ".3", f, [](Lines& l) {
    const auto p = l[2].find("1.591020E+03", 30);  // the Re column of line 3
    l[2].replace(p, 12, "1.691020E+03");
  });
  ExpectError(ReadWamit3(f, {}), f, 3,
              "Mod 1691.02 and Pha 0.002962686 deg disagree with Re 1591.02");
}

TEST(WamitErrors, ExcitationFileTruncated) {
  const std::string f = ScratchDir() + "/barge.3";
  DamagedCopy(BargeStem() + ".3", f, [](Lines& l) { l.resize(l.size() - 2); });
  // The last (period, heading) block, BETA 180 deg of PER 1.25664 s, starts 6 lines from the end.
  const int first = 100 * 222 - 5;
  ExpectError(ReadWamit3(f, {}), f, first, "lacks mode 5");
}

// ----------------------------------------------------------------------------- .hst, .frc, .ss

TEST(WamitErrors, HstAndFrc) {
  const std::string dir = ScratchDir();
  WriteText(dir + "/a.hst", "3 3 1.0\n4 4 2.0\n3 3 1.5\n");
  ExpectError(ReadWamitHst(dir + "/a.hst", {}), dir + "/a.hst", 3,
              "listed twice (first at line 1)");
  WriteText(dir + "/b.hst", "3 3 1.0 2.0\n");
  ExpectError(ReadWamitHst(dir + "/b.hst", {}), dir + "/b.hst", 1, "expected 3 values");
  const std::string f = dir + "/barge.hst";
  testing::DamagedCopy(BargeStem() + ".hst", f, [](Lines& l) { l.resize(30); });
  ExpectError(ReadWamitHst(f, {}), f, 30, "lists 30 of the 36 (I,J) pairs, not (6,1)");
  WriteText(dir + "/a.frc", "header\n1 1 1 0 0 0 0 0 0\n1025.0\n0 0 0\n1\n1 0 0 0 0 0\n0 1 0\n");
  ExpectError(ReadWamitFrc(dir + "/a.frc"), dir + "/a.frc", 7,
              "expected 6 numbers (mass matrix row 2)");
  WriteText(dir + "/b.frc", "header\n1 0 1 0 0 0 0 0 0\n-1.0 VCG\n1 0 0\n0 1 0\n0 0 1\n");
  ExpectError(ReadWamitFrc(dir + "/b.frc"), dir + "/b.frc", 7, "expected NBETAH");
  WriteText(dir + "/c.frc",
            "header\n1 0 1 0 0 0 0 0 0\n-1.0 VCG\n1 0 0\n0 1 0\n0 0 1\n-3 NBETAH\n");
  ExpectError(ReadWamitFrc(dir + "/c.frc"), dir + "/c.frc", 7, "NBETAH -3 is outside 0..100000");
}

TEST(StateSpaceErrors, DamagedCopies) {
  const std::string dir = ScratchDir();
  const std::string f = dir + "/barge.ss";
  const std::string src = BargeStem() + ".ss";
  DamagedCopy(src, f, [](Lines& l) { l.resize(l.size() - 2); });
  ExpectError(ReadStateSpaceRadiation(f), f, 69, "expected row 5 of C");
  DamagedCopy(src, f, [](Lines& l) { l[3] = "6  6  2  6  6  5    %Radiation states per DOFs"; });
  ExpectError(ReadStateSpaceRadiation(f), f, 4, "the states per DOF sum to 31, line 3 says 30");
  DamagedCopy(src, f, [](Lines& l) { l[2] = "100000              %Radiation states"; });
  ExpectError(ReadStateSpaceRadiation(f), f, 3, "number of radiation states 100000 is outside");
  DamagedCopy(src, f, [](Lines& l) { l[9].replace(0, 12, "x.000000e+00"); });
  ExpectError(ReadStateSpaceRadiation(f), f, 10, "'x.000000e+00' (token 1 of row 6 of A)");
  DamagedCopy(src, f, [](Lines& l) { l[4] = l[4].substr(0, l[4].rfind(' ', l[4].size() - 3)); });
  ExpectError(ReadStateSpaceRadiation(f), f, 5, "expected 30 numbers (row 1 of A), found 29");
  DamagedCopy(src, f, [](Lines& l) { l.push_back("1.0"); });
  ExpectError(ReadStateSpaceRadiation(f), f, 71, "unexpected content after the last row of C");
}

// ------------------------------------------------------------------------------------- VERES

TEST(VeresErrors, TruncatedCoefficientFile) {
  const std::string f = ScratchDir() + "/supply.re7";
  DamagedCopy(SupplyStem() + ".re7", f, [](Lines& l) { l.resize(20000); });
  auto r = ReadVeresRe7(f);
  ExpectError(r, f, 20001, "unexpected end of file (the file has 20000 lines)");
}

TEST(VeresErrors, NonNumericTokenInAMatrix) {
  const std::string f = ScratchDir() + "/supply.re7";
  DamagedCopy(SupplyStem() + ".re7", f,
              [](Lines& l) { l[22].replace(l[22].find("0.19462218E+08"), 14, "0.19462218E+0x"); });
  ExpectError(ReadVeresRe7(f), f, 23,
              "'0.19462218E+0x' (token 3 of added mass (heading 0 deg, 0.1047198 rad/s) row 3)");
}

TEST(VeresErrors, CountsAreBounded) {
  const std::string f = ScratchDir() + "/supply.re7";
  DamagedCopy(SupplyStem() + ".re7", f, [](Lines& l) { l[10] = "     1    19 99999     6"; });
  ExpectError(ReadVeresRe7(f), f, 11, "NFREQ 99999 is outside 1..10000");
  DamagedCopy(SupplyStem() + ".re7", f, [](Lines& l) { l[10] = "     1    19    36     3"; });
  ExpectError(ReadVeresRe7(f), f, 11, "NDOF 3: only 6-DOF data is supported");
  // One frequency more than the file holds: the next heading's first frequency line is read
  // where the added mass should start.
  DamagedCopy(SupplyStem() + ".re7", f, [](Lines& l) { l[10] = "     1    19    37     6"; });
  auto r = ReadVeresRe7(f);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().line, 20 + 36 * 38 + 1);  // the frequency blocks start at line 20
  EXPECT_NE(r.error().message.find("expected 6 numbers (added mass"), std::string::npos)
      << r.error().ToString();
}

TEST(VeresErrors, TransferFunctionFiles) {
  const std::string dir = ScratchDir();
  const std::string f = dir + "/supply.re1";
  DamagedCopy(SupplyStem() + ".re1", f, [](Lines& l) { l[15].replace(0, 3, "  4"); });
  ExpectError(ReadVeresTransferFunctions(f), f, 16, "expected DOF 3, found '4'");
  // Heading 10 deg (line 265) lists 0.2094 rad/s as 0.2094 instead of 0.2094395.
  DamagedCopy(SupplyStem() + ".re1", f, [](Lines& l) { l[272] = "  0.2094000    "; });
  ExpectError(ReadVeresTransferFunctions(f), f, 273,
              "frequency 0.2094 rad/s differs from 0.2094395");
  DamagedCopy(SupplyStem() + ".re1", f, [](Lines& l) { l.push_back("  7 1.0 2.0"); });
  ExpectError(ReadVeresTransferFunctions(f), f, 4819, "unexpected content after the last block");
}

TEST(VeresErrors, FilesThatDisagreeWithEachOther) {
  const std::string dir = ScratchDir();
  const std::string stem = CopyStem(SupplyStem(), dir);
  // .re8 lists heading 15 deg where the .re7 has 10 deg.
  DamagedCopy(SupplyStem() + ".re8", stem + ".re8", [](Lines& l) { l[264] = "      15.00"; });
  auto r = LoadVeres(stem);
  ExpectError(r, stem + ".re8", 0, "heading 15 deg differs from");
  std::filesystem::remove(stem + ".re8");
  ExpectError(LoadVeres(stem), stem + ".re8", 0, "no such file");
  VeresOptions options;
  options.require_re8 = false;
  EXPECT_TRUE(LoadVeres(stem, options).ok());
  DamagedCopy(SupplyStem() + ".hyd", stem + ".hyd", [](Lines& l) {
    for (auto it = l.begin(); it != l.end(); ++it) {
      if (it->find("Transverse metacentric") != std::string::npos) {
        l.erase(it);
        break;
      }
    }
  });
  ExpectError(LoadVeres(stem, options), stem + ".hyd", 0,
              "no 'Transverse metacentric height' line");
  ExpectError(LoadVeres(dir + "/nothing"), dir + "/nothing.re7", 0, "no such file");
}

// ------------------------------------------------------------------------- never a crash

// Every prefix of the small files (and a spread of prefixes of the large ones), and randomly
// damaged bytes: each read returns a value or an error, and an error always names the file.
TEST(Robustness, TruncationsAndRandomDamage) {
  const std::string dir = ScratchDir();
  struct Case {
    std::string source;
    std::function<bool(const std::string&)> read;  // true when it returned a value
    std::size_t step;                              // truncate every `step` bytes
  };
  auto ok_or_named = [](const auto& r, const std::string& path) {
    if (!r.ok()) {
      EXPECT_EQ(r.error().file, path);
      EXPECT_FALSE(r.error().message.empty());
    }
    return r.ok();
  };
  const std::string f = dir + "/damaged";
  std::vector<Case> cases = {
      {BargeStem() + ".hst",
       [&](const std::string& p) { return ok_or_named(ReadWamitHst(p, {}), p); }, 1},
      {BargeStem() + ".ss",
       [&](const std::string& p) { return ok_or_named(ReadStateSpaceRadiation(p), p); }, 7},
      {BargeStem() + ".1", [&](const std::string& p) { return ok_or_named(ReadWamit1(p, {}), p); },
       97},
      {SupplyStem() + ".re1",
       [&](const std::string& p) { return ok_or_named(ReadVeresTransferFunctions(p), p); }, 4099},
      {SupplyStem() + ".hyd", [&](const std::string& p) { return ok_or_named(ReadVeresHyd(p), p); },
       3},
  };
  std::mt19937 rng(12345);
  for (const Case& c : cases) {
    const std::string text = ReadText(c.source);
    WriteText(f, text);
    EXPECT_TRUE(c.read(f)) << c.source;
    int refused = 0;
    int reads = 0;
    for (std::size_t n = 0; n < text.size(); n += c.step, ++reads) {
      WriteText(f, text.substr(0, n));
      refused += c.read(f) ? 0 : 1;
    }
    // A prefix can be a valid file only where it ends on a complete record (the .hst's lines,
    // a .1 that ends after a whole period); most prefixes are refused.
    EXPECT_GT(refused, reads / 2) << c.source;
    for (int trial = 0; trial < 200; ++trial, ++reads) {
      std::string damaged = text;
      for (int k = 0; k < 4; ++k) {
        damaged[rng() % damaged.size()] = static_cast<char>(rng() % 256);
      }
      WriteText(f, damaged);
      refused += c.read(f) ? 0 : 1;
    }
    EXPECT_GT(refused, 0) << c.source;
  }
}

}  // namespace
}  // namespace liftsim::scenarios::hydro
