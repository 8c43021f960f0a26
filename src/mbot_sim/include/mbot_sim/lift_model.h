// The forklift's lift: a DC gear motor on the firmware's motor slot 2 driving the forks through a
// lead screw, with its quadrature encoder, hard stops at the bottom and the top of the travel,
// optionally a jam part-way (a hard stop mid-travel) and swapped motor wires. A first-order
// duty-to-speed law with a dead band and a gravity load (the same form as mbot_forklift's test
// plant). Core library: no ROS headers.
#pragma once

#include <cstdint>
#include <random>
#include <string>

namespace mbot_sim {

/// Truth of the lift. Heights are of the forks above their lowest position [m], 0 at the bottom
/// stop; duties are the firmware's slot-2 duty, positive = up (before the wiring).
struct LiftModelOptions {
  double speed_per_duty = 0.1;   ///< [m/s per duty] steady-state speed per duty beyond the dead band
  double time_constant = 0.05;   ///< [s] first-order lag of the fork speed (0: none)
  double dead_band = 0.03;       ///< [duty] static friction: |duty - load| up to this gives no motion
  double speed_noise = 0.0005;   ///< [m/s] std dev of the speed noise while driven
  double meters_per_tick = 1e-5; ///< [m/tick] fork travel per encoder count (lead screw)
  double max_travel = 0.10;      ///< [m] the top hard stop (the bottom one is 0)
  double jam_height = -1.0;      ///< [m] a hard stop the forks cannot pass (from either side); < 0: none
  int wiring = 1;                ///< +-1: -1 = the motor's wires swapped (duty up drives the forks down)
  double start_height = 0.0;     ///< [m] height at start; the encoder counts 0 there

  bool valid(std::string* why = nullptr) const;
  /// Steady-state fork speed [m/s] for a firmware duty and a load [duty] (a carried pallet's
  /// weight, opposing upward motion): d = wiring * duty - load, 0 when |d| <= dead_band, else
  /// (d -+ dead_band) * speed_per_duty.
  double steadyStateSpeed(double duty, double load_duty) const;
};

class LiftModel {
 public:
  LiftModel(const LiftModelOptions& opts, unsigned seed);

  /// Draws this step's speed noise (call at each physics tick); nothing is drawn while the
  /// motor is not driven (static friction holds the forks).
  void drawNoise(double dt);
  /// Integrates over `dt` [s] with the firmware's `duty` held and `load_duty` carried. The height
  /// stays within the hard stops (0, max_travel, the jam) and within [lo, hi] (further hard
  /// stops, e.g. a pocket's ceiling; a bound beyond the current height never moves the forks):
  /// at a stop the forks stop dead (speed 0, the motor stalls). Returns true when a stop held
  /// the forks during the step.
  bool integrate(double duty, double load_duty, double lo, double hi, double dt);

  /// True when integrate(duty, load_duty, ...) would not move the forks (stopped, not driven).
  bool resting(double duty, double load_duty) const {
    return speed_ == 0.0 && opts_.steadyStateSpeed(duty, load_duty) == 0.0;
  }
  double height() const { return height_; }  ///< [m] true fork height above the bottom stop
  double speed() const { return speed_ + noise_; }  ///< [m/s] current fork speed, positive = up
  /// Encoder counts, positive = up, 0 at start: floor(height / meters_per_tick) -
  /// floor(start_height / meters_per_tick).
  int64_t ticks() const;
  /// floor(height / meters_per_tick) (a millionth of a count against rounding).
  int64_t countsAt(double height) const;
  const LiftModelOptions& options() const { return opts_; }

 private:
  LiftModelOptions opts_;
  std::mt19937 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  double height_ = 0.0;
  double speed_ = 0.0;  ///< lagged speed without noise [m/s]
  double noise_ = 0.0;
  bool driven_ = false;
  bool above_jam_ = false;  ///< the forks started above jam_height (so stay above it)
  int64_t tick_offset_ = 0;
};

}  // namespace mbot_sim
