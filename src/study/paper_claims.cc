#include "study/paper_claims.h"

#include <fmt/format.h>

#include "core/format.h"
#include "study/paper_verdicts.h"

namespace rotoraero::paper {

const std::vector<Figure>& Figures() {
  static const std::vector<Figure> f = {
      {4,
       "stiff-x_I",
       "lag1",
       0,
       "Stiff in-plane configuration stability; first lag mode; real part of characteristic "
       "exponent vs μ",
       true,
       {"with coincident CG and EA (x_I = 0) the first lag mode becomes unstable within the "
        "range of advance ratios considered.",
        "moving the CG ahead of the EA (x_I > 0) is stabilizing and eliminates the lag "
        "instability (Conclusion 1).",
        "with x_I < 0 the stability of the first lag mode increases, but the blade becomes "
        "unstable in torsion."}},
      {5,
       "stiff-x_I",
       "",
       0.3,
       "Stiff in-plane blade configuration; torsional response of the blade tip; μ = 0.3",
       false,
       {"moving the CG behind the EA (x_I < 0) drastically increases the torsional response "
        "(Conclusion 2)."}},
      {6,
       "stiff-x_A",
       "lag1",
       0,
       "Stiff in-plane configuration stability; first lag mode; real part of characteristic "
       "exponent vs μ",
       false,
       {"(through Conclusion 3) moving the AC behind the EA (x_A < 0) acts like moving the CG "
        "ahead: it should stabilize the first lag mode and remove its instability."}},
      {7,
       "stiff-x_A",
       "",
       0.3,
       "Stiff in-plane blade configuration; torsional response of the blade tip; μ = 0.3",
       false,
       {"moving the AC ahead of the EA (x_A > 0) produces large torsional responses, much as "
        "moving the CG behind the EA."}},
      {8,
       "soft-x_I",
       "torsion1",
       0,
       "Soft in-plane configuration stability; first torsion mode; real part of characteristic "
       "exponent vs μ",
       true,
       {"a negative x_I reduces the torsional stability and triggers an instability for μ > 0.4.",
        "a nonzero CG offset of either sign degrades the torsional stability (mild coalescence "
        "of torsion1, 3.14/rev, and flap2, 3.46/rev)."}},
      {9,
       "soft-x_I",
       "",
       0.4,
       "Soft in-plane blade configuration; torsional response of the blade tip; μ = 0.4",
       false,
       {"as for the stiff blade, moving the CG behind the EA sharply increases the torsional "
        "response (Conclusion 2)."}},
      {10,
       "soft-x_A",
       "torsion1",
       0,
       "Soft in-plane configuration stability; first torsion mode; real part of characteristic "
       "exponent vs μ",
       false,
       {"the first torsion mode is strongly destabilized by moving the AC behind the EA "
        "(x_A < 0) and becomes unstable for μ > 0.45."}},
      {11,
       "soft-x_A",
       "flap1",
       0,
       "Soft in-plane configuration stability; first flap mode; real part of characteristic "
       "exponent vs μ",
       false,
       {"no statement in the text beyond the figure."}},
      {12,
       "soft-x_A",
       "",
       0.4,
       "Soft in-plane blade configuration; torsional response of the blade tip; μ = 0.4",
       false,
       {"moving the AC ahead of the EA is very similar to moving the CG behind it (compare "
        "Fig. 9)."}},
  };
  return f;
}

std::string VerdictRules() {
  return fmt::format(
      "How the verdicts are decided: a statement about stability is *reproduced* when it holds "
      "at every advance ratio of the figure (or, for an instability, when the real part "
      "crosses zero), *partly* when it holds at some (or the predicted instability stays "
      "within {}-{} per rev of neutral); a \"large\" or \"sharp\" increase of the tip "
      "torsion is a peak-to-peak ratio of at least {} (partly: above {}); Table 1 is "
      "reproduced within the paper's own {:.0f} % spread between its two programs (partly: "
      "{:.0f} %). Each stability item is computed twice: with the paper's basis and with the "
      "converged default basis of `analyze` and `sweep`.\n\n",
      FormatDouble(kNeutralBand), FormatDouble(kNearNeutral), FormatDouble(kLargeRatio),
      FormatDouble(kPartRatio), 100 * kTable1Spread, 100 * kTable1Partly);
}

}  // namespace rotoraero::paper
