#include "verify/equivalence.hpp"

#include <algorithm>
#include <boost/math/distributions/normal.hpp>
#include <cmath>
#include <stdexcept>
#include <string>

namespace vaup::verify {

namespace {

const boost::math::normal kStandardNormal;

bool inside(const Interval& i, double margin) {
  return i.low > -margin && i.high < margin;
}

// Power as a function of the distance d from base in one direction (+1 or -1).
double power_at(double base, double d, int direction, int n1, int n2, double alpha) {
  const double alt = std::clamp(base + direction * d, 0.0, 1.0);
  return two_share_power(alt, base, n1, n2, alpha);
}

}  // namespace

std::string_view equivalence_name(Equivalence e) {
  switch (e) {
    case Equivalence::Equivalent:
      return "equivalent";
    case Equivalence::Inconclusive:
      return "inconclusive";
    case Equivalence::Different:
      return "different";
  }
  return "inconclusive";
}

EquivalenceVerdict tost_share_difference(int x1, int n1, int x2, int n2, double margin,
                                         double alpha) {
  if (!(margin > 0 && margin <= 1))
    throw std::invalid_argument("equivalence margin " + std::to_string(margin) +
                                " is not in (0, 1]");
  if (!(alpha > 0 && alpha < 0.5))
    throw std::invalid_argument("alpha " + std::to_string(alpha) + " is not in (0, 0.5)");
  EquivalenceVerdict v;
  v.difference = share_difference(x1, n1, x2, n2, 1 - alpha);
  v.tost = share_difference(x1, n1, x2, n2, 1 - 2 * alpha);
  if (std::abs(v.difference.estimate) < margin) {
    // The interval at level 1 - 2a shrinks to the estimate as a grows to 0.5: bisect on a.
    double lo = 1e-15;
    double hi = 0.5 - 1e-12;
    if (inside(share_difference(x1, n1, x2, n2, 1 - 2 * lo), margin)) {
      v.p_tost = lo;
    } else {
      for (int k = 0; k < 200 && hi - lo > 1e-13; ++k) {
        const double mid = (lo + hi) / 2;
        (inside(share_difference(x1, n1, x2, n2, 1 - 2 * mid), margin) ? hi : lo) = mid;
      }
      v.p_tost = hi;
    }
  }
  if (v.difference.low > 0 || v.difference.high < 0)
    v.verdict = Equivalence::Different;
  else if (inside(v.tost, margin))
    v.verdict = Equivalence::Equivalent;
  else
    v.verdict = Equivalence::Inconclusive;
  return v;
}

double two_share_power(double p1, double p2, int n1, int n2, double alpha) {
  if (n1 < 1 || n2 < 1) throw std::invalid_argument("power: samples need at least one trial");
  if (!(p1 >= 0 && p1 <= 1 && p2 >= 0 && p2 <= 1))
    throw std::invalid_argument("power: shares outside [0, 1]");
  if (!(alpha > 0 && alpha < 1)) throw std::invalid_argument("power: alpha outside (0, 1)");
  const double z = boost::math::quantile(kStandardNormal, 1 - alpha / 2);
  const double pbar = (n1 * p1 + n2 * p2) / (n1 + n2);
  const double null_sd = std::sqrt(pbar * (1 - pbar) * (1.0 / n1 + 1.0 / n2));
  const double alt_sd = std::sqrt(p1 * (1 - p1) / n1 + p2 * (1 - p2) / n2);
  const double excess = std::abs(p1 - p2) - z * null_sd;
  if (alt_sd == 0) return excess > 0 ? 1.0 : 0.0;
  return boost::math::cdf(kStandardNormal, excess / alt_sd);
}

std::optional<double> minimum_detectable_difference(double base, int n1, int n2, double alpha,
                                                    double power) {
  if (!(base >= 0 && base <= 1)) throw std::invalid_argument("power: base share outside [0, 1]");
  if (!(power > 0 && power < 1)) throw std::invalid_argument("power: target outside (0, 1)");
  std::optional<double> best;
  for (int direction : {1, -1}) {
    const double room = direction > 0 ? 1 - base : base;
    if (room <= 0 || power_at(base, room, direction, n1, n2, alpha) < power) continue;
    double lo = 0;
    double hi = room;
    while (hi - lo > 1e-12) {
      const double mid = (lo + hi) / 2;
      (mid > 0 && power_at(base, mid, direction, n1, n2, alpha) >= power ? hi : lo) = mid;
    }
    if (!best || hi < *best) best = hi;
  }
  return best;
}

}  // namespace vaup::verify
