#include "mbot_explore/target_selector.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "mbot_common/params.h"

namespace mbot_explore {

bool TargetSelectorOptions::valid(std::string* why) const {
  mbot_common::ParamCheck c(why);
  c.atLeast("cost_weight", cost_weight, 0.0)
      .atLeast("gain_weight", gain_weight, 0.0)
      .atLeast("min_frontier_length", min_frontier_length, 0.0, "m")
      .above("replan_period", replan_period, 0.0, "s")
      .atLeast("hysteresis", hysteresis, 0.0)
      .above("reached_distance", reached_distance, 0.0, "m")
      .above("progress_timeout", progress_timeout, 0.0, "s")
      .above("progress_distance", progress_distance, 0.0, "m")
      .above("blacklist_radius", blacklist_radius, 0.0, "m")
      .above("match_radius", match_radius, 0.0, "m")
      .above("revisit_delay", revisit_delay, 0.0, "s");
  return c.ok();
}

TargetSelector::TargetSelector(const TargetSelectorOptions& opts) : opts_(opts) {
  std::string why;
  if (!opts_.valid(&why)) throw std::invalid_argument("TargetSelectorOptions: " + why);
}

void TargetSelector::reset() {
  target_ = Target();
  switches_ = 0;
  blacklisted_count_ = 0;
  retried_ = false;
  blacklist_.clear();
}

bool TargetSelector::applies(const BlacklistEntry& b, double x, double y, double now, bool staged) const {
  return (!b.staged || staged) && std::hypot(b.x - x, b.y - y) <= opts_.blacklist_radius &&
         (b.until < 0.0 || now < b.until);
}

bool TargetSelector::isBlacklisted(double x, double y, double now, bool staged) const {
  for (const auto& b : blacklist_)
    if (applies(b, x, y, now, staged)) return true;
  return false;
}

void TargetSelector::addReached(double now, double x, double y, bool staged, const char* why) {
  for (auto& b : blacklist_) {
    if (b.reached && b.staged == staged && std::hypot(b.x - x, b.y - y) <= opts_.blacklist_radius) {
      // Twice here: a frontier that is not seen from there, or one that keeps coming back as the
      // map is redrawn (a few cells at a wall end); skipped until the retry.
      b.until = -1.0;
      b.why = why;
      return;
    }
  }
  BlacklistEntry e{x, y, why, retried_};
  e.until = now + opts_.revisit_delay;
  e.reached = true;
  e.staged = staged;
  blacklist_.push_back(e);
}

void TargetSelector::addBlacklist(double x, double y, const std::string& why) {
  blacklist_.push_back(BlacklistEntry{x, y, why, retried_});
  ++blacklisted_count_;
}

void TargetSelector::reportPlanFailure(const std::string& why) {
  if (!target_.active) return;
  addBlacklist(target_.x, target_.y, "plan failed: " + why);
  target_.active = false;
}

void TargetSelector::commit(double now, const Candidate& c, double cost) {
  target_.active = true;
  target_.frontier_id = c.frontier_id;
  target_.x = c.x;
  target_.y = c.y;
  target_.cost = cost;
  target_.gain_m2 = c.gain_m2;
  target_.score = score(cost, c.gain_m2);
  target_.chosen_at = now;
  target_.staged = c.staged;
  evaluated_at_ = now;
  best_cost_ = cost;
  progress_at_ = now;
}

Decision TargetSelector::decide(double now, double rx, double ry, const std::vector<Candidate>& candidates,
                                const PathCostFn& cost_fn) {
  Decision d;
  struct Scored {
    const Candidate* c;
    double cost;
    double score;
  };
  std::vector<Scored> pool;  // reachable, not blacklisted
  bool waiting = false;
  auto build = [&]() {
    pool.clear();
    waiting = false;
    d.reachable = d.unreachable = 0;
    for (const auto& c : candidates) {
      if (!c.found) continue;
      const double cost = cost_fn(c.x, c.y) + c.extra_cost;
      if (!std::isfinite(cost)) {
        ++d.unreachable;
        continue;
      }
      if (isBlacklisted(c.x, c.y, now, c.staged)) {
        // Only a recently reached area (it comes back): wait instead of giving up.
        bool only_recent = true;
        for (const auto& b : blacklist_)
          if (applies(b, c.x, c.y, now, c.staged)) only_recent &= b.reached && b.until >= 0.0;
        waiting |= only_recent;
        continue;
      }
      pool.push_back({&c, cost, score(cost, c.gain_m2)});
    }
    d.reachable = static_cast<int>(pool.size());
  };
  // The best of the pool; frontiers shorter than min_frontier_length only when no longer one.
  auto best = [&]() -> const Scored* {
    const Scored* b = nullptr;
    bool long_exists = false;
    for (const auto& s : pool) long_exists |= s.c->length_m >= opts_.min_frontier_length;
    for (const auto& s : pool) {
      if (long_exists && s.c->length_m < opts_.min_frontier_length) continue;
      if (!b || s.score < b->score) b = &s;
    }
    return b;
  };
  build();

  if (target_.active) {
    const Scored* match = nullptr;
    double md = opts_.match_radius;
    for (const auto& s : pool) {
      const double dist = std::hypot(s.c->x - target_.x, s.c->y - target_.y);
      if (dist <= md) {
        md = dist;
        match = &s;
      }
    }
    if (std::hypot(rx - target_.x, ry - target_.y) <= opts_.reached_distance) {
      d.why = "target reached";
      // A frontier that is still there once its goal is reached cannot be seen from there: its
      // area is skipped like a blacklisted one (not counted as given up; retried at the end).
      addReached(now, target_.x, target_.y, target_.staged, "reached");
      target_.active = false;
      build();
    } else if (!match) {
      // The report's algorithm drives on to a target whose frontier it has seen on the way, until
      // it is reached or its time threshold (replan_period) has passed.
      const double kept = opts_.keep_target_when_seen && now - evaluated_at_ < opts_.replan_period
                              ? cost_fn(target_.x, target_.y)
                              : std::numeric_limits<double>::infinity();
      if (std::isfinite(kept)) {
        target_.cost = kept;
      } else {
        d.why = "target's frontier gone, unreachable or unsafe";
        // Like a reached target: a frontier that comes back here within revisit_delay waits, and
        // one that is gone a second time is left for the final retry (frontiers that flicker as
        // SLAM redraws the map once cost a generated maze 80 s of driving between them).
        addReached(now, target_.x, target_.y, target_.staged, "frontier gone");
        target_.active = false;
      }
    } else {
      d.goal_moved = std::hypot(match->c->x - target_.x, match->c->y - target_.y) > opts_.reached_distance;
      target_.frontier_id = match->c->frontier_id;
      target_.x = match->c->x;
      target_.y = match->c->y;
      target_.cost = match->cost;
      target_.gain_m2 = match->c->gain_m2;
      target_.score = match->score;
      target_.staged = match->c->staged;
      if (d.goal_moved) {  // the frontier recedes as the map grows: that is progress too
        best_cost_ = match->cost;
        progress_at_ = now;
      } else if (match->cost <= best_cost_ - opts_.progress_distance) {
        best_cost_ = match->cost;
        progress_at_ = now;
      }
      if (now - progress_at_ > opts_.progress_timeout) {
        addBlacklist(target_.x, target_.y, "no progress");
        target_.active = false;
        d.why = "no progress towards the target: blacklisted";
        build();
      } else if (now - evaluated_at_ >= opts_.replan_period) {
        evaluated_at_ = now;
        const Scored* b = best();
        if (b && b != match && b->score < match->score - opts_.hysteresis) {
          commit(now, *b->c, b->cost);
          ++switches_;
          d.switched = true;
          d.new_target = true;
          d.why = "a better target";
        }
      }
    }
  }

  if (!target_.active) {
    const Scored* b = best();
    if (!b && !waiting && !retried_ && !blacklist_.empty()) {
      retried_ = true;  // the final retry: blacklisted areas get one more chance
      blacklist_.clear();
      build();
      b = best();
      d.why += d.why.empty() ? "retrying blacklisted areas" : "; retrying blacklisted areas";
    }
    if (b) {
      commit(now, *b->c, b->cost);
      d.new_target = true;
    }
  }
  d.kind = target_.active ? Decision::Kind::kTarget : (waiting ? Decision::Kind::kWaiting : Decision::Kind::kExhausted);
  d.target = target_;
  if (!target_.active) d.target.active = false;
  return d;
}

}  // namespace mbot_explore
