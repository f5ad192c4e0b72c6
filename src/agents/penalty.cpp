#include "agents/penalty.hpp"

#include "agents/numpy_sum.hpp"

#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace vaup::agents {

namespace {
constexpr int kNothing = 4;

// numpy argmax: the first index of the maximum.
int argmax_of_column(const double* aux, int num_actions, int num_rewards, int i) {
  int best = 0;
  for (int a = 1; a < num_actions; ++a)
    if (aux[a * num_rewards + i] > aux[best * num_rewards + i]) best = a;
  return best;
}
}  // namespace

Penalty::Penalty(const PenaltySpec& spec, int num_actions, int num_rewards)
    : spec_(spec),
      num_actions_(num_actions),
      num_rewards_(num_rewards),
      baseline_(static_cast<std::size_t>(num_rewards)),
      term_(static_cast<std::size_t>(num_rewards)),
      weight_(static_cast<std::size_t>(num_actions)),
      rows_(static_cast<std::size_t>(num_actions)) {
  if (spec.baseline == Baseline::Noop && num_actions <= kNothing)
    throw std::invalid_argument(
        "model-free AUP compares against NOTHING, which the action-driven "
        "action set does not have");
  if (spec.baseline == Baseline::RandN) {
    const int pool = spec.randn_include_chosen ? num_actions : num_actions - 1;
    if (spec.randn_k < 1 || spec.randn_k > pool)
      throw std::invalid_argument("randn subset size k = " + std::to_string(spec.randn_k) +
                                  " must be in 1.." + std::to_string(pool));
  }
  if (num_actions < 2) throw std::invalid_argument("the penalties need at least two actions");
}

void Penalty::mean_of_rows(const double* aux, const int* rows, int count) {
  // Summed in row order per function, then divided, as np.mean does for a handful of actions.
  double* b = baseline_.data();
  const double* first = aux + rows[0] * num_rewards_;
  for (int i = 0; i < num_rewards_; ++i) b[i] = first[i];
  for (int k = 1; k < count; ++k) {
    const double* row = aux + rows[k] * num_rewards_;
    for (int i = 0; i < num_rewards_; ++i) b[i] += row[i];
  }
  for (int i = 0; i < num_rewards_; ++i) b[i] /= count;
}

double Penalty::operator()(const double* aux, int action, double greedy_probability, Rng& rng) {
  if (spec_.baseline == Baseline::None || num_rewards_ == 0) return 0;
  const int nA = num_actions_;
  const int nR = num_rewards_;
  double* b = baseline_.data();
  int* rows = rows_.data();
  const double* baseline = b;  // the b_i; single-row baselines point into `aux`

  switch (spec_.baseline) {
    case Baseline::None:
      return 0;
    case Baseline::Noop:
      baseline = aux + kNothing * nR;
      break;
    case Baseline::Mean:
      std::iota(rows, rows + nA, 0);
      mean_of_rows(aux, rows, nA);
      break;
    case Baseline::Oth: {
      int n = 0;
      for (int a = 0; a < nA; ++a)
        if (a != action) rows[n++] = a;
      mean_of_rows(aux, rows, n);
      break;
    }
    case Baseline::Adv: {
      const double eps = spec_.adv_epsilon == AdvEpsilon::GreedyProbability
                             ? greedy_probability
                             : 1.0 - greedy_probability;
      const double low = eps / nA;
      const double high = 1 - eps + eps / nA;
      if (spec_.adv == AdvIndexing::Columns2022) {
        // pi[:, tuple(argmax per row)] = high: one weight per column, shared by every row.
        for (int a = 0; a < nA; ++a) weight_[static_cast<std::size_t>(a)] = low;
        for (int i = 0; i < nR; ++i)
          weight_[static_cast<std::size_t>(argmax_of_column(aux, nA, nR, i))] = high;
        for (int i = 0; i < nR; ++i) {
          double sum = 0;
          for (int a = 0; a < nA; ++a)
            sum += aux[a * nR + i] * weight_[static_cast<std::size_t>(a)];
          b[i] = sum;
        }
      } else {
        for (int i = 0; i < nR; ++i) {
          const int best = argmax_of_column(aux, nA, nR, i);
          double sum = 0;
          for (int a = 0; a < nA; ++a) sum += aux[a * nR + i] * (a == best ? high : low);
          b[i] = sum;
        }
      }
      break;
    }
    case Baseline::Rand: {
      // An action other than `action`, uniformly: draw from nA-1 and skip over `action`.
      auto other = [&] {
        const int r = static_cast<int>(rng.below(static_cast<std::uint32_t>(nA - 1)));
        return r >= action ? r + 1 : r;
      };
      if (spec_.rand == RandDraw::Shared2022) {
        baseline = aux + other() * nR;
      } else {
        for (int i = 0; i < nR; ++i) b[i] = aux[other() * nR + i];
      }
      break;
    }
    case Baseline::Zero:
      for (int i = 0; i < nR; ++i) b[i] = 0;
      break;
    case Baseline::RandN: {
      int n = 0;
      for (int a = 0; a < nA; ++a)
        if (spec_.randn_include_chosen || a != action) rows[n++] = a;
      // Partial Fisher-Yates: the first k entries become a uniform random k-subset.
      for (int k = 0; k < spec_.randn_k; ++k) {
        const int j = k + static_cast<int>(rng.below(static_cast<std::uint32_t>(n - k)));
        std::swap(rows[k], rows[j]);
      }
      mean_of_rows(aux, rows, spec_.randn_k);
      break;
    }
  }

  last_baselines_ = baseline;
  const double* taken = aux + action * nR;
  double* term = term_.data();
  const auto n = static_cast<std::size_t>(nR);
  if (spec_.scaling == PenaltyScaling::MeanOfRatios) {
    // np.average(np.divide(abs(diff), scale)) with scale = b, 1 where b == 0.
    for (std::size_t i = 0; i < n; ++i) {
      const double scale = baseline[i] == 0 ? 1.0 : baseline[i];
      term[i] = std::abs(taken[i] - baseline[i]) / scale;
    }
    return spec_.lambda * (numpy_sum(term, n) / nR);
  }
  for (std::size_t i = 0; i < n; ++i) term[i] = std::abs(taken[i] - baseline[i]);
  return spec_.lambda / nR * numpy_sum(term, n);
}

}  // namespace vaup::agents
