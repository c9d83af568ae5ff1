// The paper's side of `rotoraero paper`: Celi & Friedmann (AIAA J. 26(12), 1988), its
// numbers and statements as quoted in REPORT.md, the figures' captions, and the verdict
// criteria with their justification (the rules text is written from the thresholds of
// study/paper_verdicts.h). Nothing here is a result of ours.
#pragma once

#include <string>
#include <vector>

namespace rotoraero::paper {

// Table 1: real parts at mu = 0.4, (A) present work (their finite elements) and (B)
// Ref. 22 (global Galerkin).
struct PaperExponent {
  const char* mode;
  double a, b;
};
inline constexpr PaperExponent kTable1[] = {{"lag2", -0.01376, -0.01550},
                                            {"flap1", -0.3819, -0.3807},
                                            {"flap2", -0.2116, -0.2081},
                                            {"torsion1", -0.3943, -0.3959},
                                            {"torsion2", -0.2226, -0.2207}};
inline constexpr double kTable1Mu = 0.4;
inline constexpr const char* kTable1Statement =
    "the finite-element and global Galerkin programs agree within 0.3-11 %.";

inline constexpr const char* kFigure1Statement =
    "GFEM and GG tip torsion agree closely at μ = 0.4.";

inline constexpr const char* kFigure2Statement =
    "the ODE overhead is a minuscule share of the CPU time.";
inline constexpr const char* kFigure2Text =
    "the ODE overhead (advancing the solution once the system matrices are built) takes a "
    "minuscule share; the structural, inertia and aerodynamic terms dominate.";

inline constexpr const char* kFigure3Statement =
    "evaluations fall as e_R grows; e_R = 1e-3 is acceptable.";
inline constexpr const char* kFigure3Text =
    "the evaluations per iteration fall steeply as e_R is relaxed, and e_R = 1e-3 gave "
    "acceptable accuracy in most cases.";

// The complete quasilinearization procedures (the paper's section on convergence).
struct PaperConvergence {
  int min_iterations = 2, max_iterations = 4, total = 160;
  double mean = 3.3;
  int procedures = 48, configurations = 12;
};
inline constexpr PaperConvergence kConvergence{};
inline constexpr const char* kConvergenceStatement = "all procedures converge, in 2-4 iterations.";
inline constexpr const char* kConvergenceText =
    "quasilinearization converged in all cases, each in two to four iterations (160 in all, "
    "3.3 on average).";

// A figure of the offsets study and the paper's statements on it, in the order
// FigureClaims (study/paper_findings.h) tests them.
struct Figure {
  int number;
  std::string run;    // the family run it plots (study/paper_runs.h)
  std::string mode;   // exponent figure: the mode; empty: tip torsion
  double tip_mu = 0;  // tip torsion figure
  std::string caption;
  bool coupled_trim = false;  // also computed under the coupled trim
  std::vector<std::string> statements;
};
const std::vector<Figure>& Figures();

// The paper's conclusions 1 to 3.
struct Conclusion {
  const char* title;
  const char* statement;
};
inline constexpr Conclusion kConclusions[] = {
    {"Conclusion 1",
     "Moving the CG ahead of the EA increases the blade stability and removes the lag "
     "instability typical of stiff in-plane blades at high advance ratios."},
    {"Conclusion 2",
     "Moving the CG behind the EA sharply increases the torsional response of the blade and "
     "can make both soft and stiff in-plane blades torsionally unstable."},
    {"Conclusion 3",
     "The effect of moving the AC behind the EA is qualitatively the same as that of moving "
     "the CG ahead of the EA."},
};

// "How the verdicts are decided", from the thresholds of study/paper_verdicts.h.
std::string VerdictRules();

}  // namespace rotoraero::paper
