#include "alloc/cbba_agent.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "alloc/cbba_table.h"

namespace garcia::alloc {

namespace {

void check_time(double time) {
  if (!std::isfinite(time) || time <= 0)
    throw std::invalid_argument("cbba: time " + std::to_string(time) +
                                " must be finite and > 0");
}

}  // namespace

CbbaAgent::CbbaAgent(int self, int agents, std::span<const double> own_costs,
                     CostMatrix task_task, const CbbaConfig& config)
    : self_(self), scorer_(own_costs, std::move(task_task), config) {
  if (agents < 1 || self < 0 || self >= agents)
    throw std::invalid_argument("cbba: agent " + std::to_string(self) + " of " +
                                std::to_string(agents) + " agents is out of range");
  const int m = scorer_.tasks();
  max_bundle_ = config.bundle_length == 0 ? m : std::min(config.bundle_length, m);
  bids_.assign(static_cast<std::size_t>(m), 0.0);
  winners_.assign(static_cast<std::size_t>(m), kNoWinner);
  timestamps_.assign(static_cast<std::size_t>(agents), 0.0);
}

bool CbbaAgent::build_bundle(double time) {
  check_time(time);
  timestamps_[static_cast<std::size_t>(self_)] =
      std::max(timestamps_[static_cast<std::size_t>(self_)], time);
  bool added = false;
  std::vector<char> held(bids_.size(), 0);
  for (int j : bundle_) held[static_cast<std::size_t>(j)] = 1;
  while (static_cast<int>(bundle_.size()) < max_bundle_) {
    int best_task = -1;
    CbbaInsertion best;
    for (int j = 0; j < tasks(); ++j) {
      const auto ju = static_cast<std::size_t>(j);
      if (held[ju]) continue;
      const CbbaInsertion ins = scorer_.best_insertion(path_, j);
      if (!cbba_outbids(ins.marginal, self_, bids_[ju], winners_[ju])) continue;  // h_ij = 0
      if (best_task < 0 || ins.marginal > best.marginal) {  // ties: the lower task
        best = ins;
        best_task = j;
      }
    }
    if (best_task < 0) break;
    const auto bu = static_cast<std::size_t>(best_task);
    bundle_.push_back(best_task);
    path_.insert(path_.begin() + best.position, best_task);
    bids_[bu] = best.marginal;
    winners_[bu] = self_;
    held[bu] = 1;
    added = true;
  }
  if (added || !built_) last_change_ = time;
  built_ = true;
  return added;
}

CbbaMessage CbbaAgent::message() const {
  return {bids_, winners_, timestamps_};
}

void CbbaAgent::check_message(int from, const CbbaMessage& msg, double time) const {
  check_time(time);
  const int n = agents(), m = tasks();
  if (from < 0 || from >= n || from == self_)
    throw std::invalid_argument("cbba: agent " + std::to_string(self_) +
                                " got a message from agent " + std::to_string(from) +
                                ", not another agent of 0.." + std::to_string(n - 1));
  if (static_cast<int>(msg.bids.size()) != m || static_cast<int>(msg.winners.size()) != m ||
      static_cast<int>(msg.timestamps.size()) != n)
    throw std::invalid_argument(
        "cbba: message from agent " + std::to_string(from) + " has " +
        std::to_string(msg.bids.size()) + " bids, " + std::to_string(msg.winners.size()) +
        " winners, " + std::to_string(msg.timestamps.size()) + " timestamps; expected " +
        std::to_string(m) + ", " + std::to_string(m) + ", " + std::to_string(n));
  for (int j = 0; j < m; ++j) {
    const auto ju = static_cast<std::size_t>(j);
    if (!std::isfinite(msg.bids[ju]) || msg.bids[ju] < 0 || msg.winners[ju] < kNoWinner ||
        msg.winners[ju] >= n)
      throw std::invalid_argument("cbba: message from agent " + std::to_string(from) +
                                  ": task " + std::to_string(j) +
                                  " has a bad bid or winner (bids finite >= 0, winners -1.." +
                                  std::to_string(n - 1) + ")");
  }
  for (double s : msg.timestamps)
    if (!std::isfinite(s))
      throw std::invalid_argument("cbba: message from agent " + std::to_string(from) +
                                  " has a timestamp that is not finite");
}

bool CbbaAgent::receive(int from, const CbbaMessage& msg, double time) {
  check_message(from, msg, time);
  bool changed = false;
  for (std::size_t j = 0; j < bids_.size(); ++j) {
    const CbbaAction a = cbba_receiver_action(self_, from, msg.bids[j], msg.winners[j], bids_[j],
                                              winners_[j], msg.timestamps, timestamps_);
    double y = bids_[j];
    int z = winners_[j];
    if (a == CbbaAction::kUpdate) {
      y = msg.bids[j];
      z = msg.winners[j];
    } else if (a == CbbaAction::kReset) {
      y = 0;
      z = kNoWinner;
    }
    changed |= y != bids_[j] || z != winners_[j];
    bids_[j] = y;
    winners_[j] = z;
  }
  // Timestamps, after the table has compared the old ones: the sender directly now, every
  // other agent the newer of the two views.
  for (std::size_t k = 0; k < timestamps_.size(); ++k) {
    if (static_cast<int>(k) == self_) continue;
    timestamps_[k] = static_cast<int>(k) == from ? std::max(timestamps_[k], time)
                                                 : std::max(timestamps_[k], msg.timestamps[k]);
  }
  auto& own = timestamps_[static_cast<std::size_t>(self_)];
  own = std::max(own, time);
  changed |= release_after_outbid();
  if (changed) last_change_ = time;
  return changed;
}

bool CbbaAgent::release_after_outbid() {
  std::size_t cut = 0;
  while (cut < bundle_.size() && winners_[static_cast<std::size_t>(bundle_[cut])] == self_) ++cut;
  if (cut == bundle_.size()) return false;
  // Tasks added after the lost one were bid for on a path that held it: their bids no longer
  // hold, so they are reset (eq. 6 of the paper) where this agent still holds them; an entry
  // another agent has already won is that agent's news and is kept.
  for (std::size_t n = cut + 1; n < bundle_.size(); ++n) {
    const auto j = static_cast<std::size_t>(bundle_[n]);
    if (winners_[j] == self_) {
      bids_[j] = 0;
      winners_[j] = kNoWinner;
    }
  }
  for (std::size_t n = cut; n < bundle_.size(); ++n)
    path_.erase(std::find(path_.begin(), path_.end(), bundle_[n]));
  bundle_.resize(cut);
  return true;
}

void CbbaAgent::add_agent(int at) {
  if (at < 0 || at > agents())
    throw std::invalid_argument("cbba: agent index " + std::to_string(at) + " is outside 0.." +
                                std::to_string(agents()));
  if (self_ >= at) ++self_;
  for (int& z : winners_)
    if (z >= at) ++z;
  timestamps_.insert(timestamps_.begin() + at, 0.0);
}

bool CbbaAgent::converged(double now, double quiet) const {
  return built_ && now - last_change_ >= quiet;
}

}  // namespace garcia::alloc
