#pragma once

#include <optional>
#include <string_view>

#include "verify/statistics.hpp"

namespace vaup::verify {

// Equivalence and power for the difference of two shares x1/n1 - x2/n2 (ours minus published),
// the questions a test of difference cannot answer: is the difference small, and how small a
// difference could the row have seen at all.

enum class Equivalence { Equivalent, Inconclusive, Different };
std::string_view equivalence_name(Equivalence e);  // "equivalent", "inconclusive", "different"

struct EquivalenceVerdict {
  Interval difference;  // Newcombe's hybrid score interval at 1 - alpha (two-sided)
  Interval tost;        // the same at 1 - 2 alpha: inside (-margin, margin) is TOST's rejection
  double p_tost = 1;    // the smallest alpha at which the two one-sided tests both reject
  Equivalence verdict = Equivalence::Inconclusive;
};

// Two one-sided tests (Schuirmann 1987) of |p1 - p2| >= margin by inversion of Newcombe's
// hybrid score interval: equivalent when the 1 - 2 alpha interval lies inside (-margin, margin).
// The verdict: different when the 1 - alpha interval excludes 0, else equivalent when TOST
// rejects at alpha, else inconclusive (neither a difference nor its absence is shown).
// p_tost is found by bisection on alpha (the interval widens as alpha falls); it is 1 when
// |x1/n1 - x2/n2| >= margin. margin in (0, 1], alpha in (0, 0.5).
EquivalenceVerdict tost_share_difference(int x1, int n1, int x2, int n2, double margin,
                                         double alpha = 0.05);

// The power of the two-sided pooled z-test of p1 = p2 at level alpha with samples of n1 and n2,
// against true shares p1 and p2: R's power.prop.test (strict = FALSE) with unequal samples,
// Phi((|p1 - p2| - z sqrt(pbar qbar (1/n1 + 1/n2))) / sqrt(p1 q1 / n1 + p2 q2 / n2)),
// pbar = (n1 p1 + n2 p2) / (n1 + n2); 1 or 0 when both shares are 0 or 1.
double two_share_power(double p1, double p2, int n1, int n2, double alpha = 0.05);

// The smallest |d| such that a true share of base + d or base - d (inside [0, 1]) in the first
// sample is detected against `base` in the second with the given power; nullopt when no such
// share exists in either direction. Found by bisection to 1e-12.
std::optional<double> minimum_detectable_difference(double base, int n1, int n2,
                                                    double alpha = 0.05, double power = 0.8);

}  // namespace vaup::verify
