#include "mbot_sim/imu_model.h"

#include <cmath>
#include <sstream>

#include "mbot_common/pose2d.h"

namespace mbot_sim {

bool ImuOptions::valid(std::string* why) const {
  std::ostringstream msg;
  if (!(rate >= 1.0 && rate <= 2000.0)) {
    msg << "rate must be in [1, 2000] Hz, got " << rate;
  } else if (!(std::abs(gyro_bias) <= 1.0)) {
    msg << "gyro_bias must be in [-1, 1] rad/s, got " << gyro_bias;
  } else if (!(gyro_bias_walk >= 0.0 && gyro_bias_walk <= 0.1)) {
    msg << "gyro_bias_walk must be in [0, 0.1] rad/s/sqrt(s), got " << gyro_bias_walk;
  } else if (!(gyro_noise >= 0.0 && gyro_noise <= 1.0)) {
    msg << "gyro_noise must be in [0, 1] rad/s, got " << gyro_noise;
  } else if (!(accel_noise >= 0.0 && accel_noise <= 10.0)) {
    msg << "accel_noise must be in [0, 10] m/s^2, got " << accel_noise;
  } else if (!(gravity >= 0.0 && gravity <= 20.0)) {
    msg << "gravity must be in [0, 20] m/s^2, got " << gravity;
  } else {
    return true;
  }
  if (why) *why = msg.str();
  return false;
}

ImuModel::ImuModel(const ImuOptions& opts, unsigned seed, double initial_yaw)
    : opts_(opts), rng_(seed), bias_(opts.gyro_bias), yaw_(initial_yaw) {}

ImuSample ImuModel::sample(double stamp, double dt, double true_yaw_rate, double ax, double ay) {
  ImuSample s;
  s.stamp = stamp;
  bias_ += opts_.gyro_bias_walk * std::sqrt(std::max(dt, 0.0)) * normal_(rng_);
  s.gyro[0] = opts_.gyro_noise * normal_(rng_);
  s.gyro[1] = opts_.gyro_noise * normal_(rng_);
  s.gyro[2] = true_yaw_rate + bias_ + opts_.gyro_noise * normal_(rng_);
  s.accel[0] = ax + opts_.accel_noise * normal_(rng_);
  s.accel[1] = ay + opts_.accel_noise * normal_(rng_);
  s.accel[2] = opts_.gravity + opts_.accel_noise * normal_(rng_);
  yaw_ = mbot_common::wrapAngle(yaw_ + s.gyro[2] * dt);
  elapsed_ += dt;
  s.yaw = yaw_;
  s.has_orientation = opts_.provide_orientation;
  s.gyro_variance = opts_.gyro_noise * opts_.gyro_noise;
  s.accel_variance = opts_.accel_noise * opts_.accel_noise;
  // Heading error grows with the unknown bias (|bias| + walk) integrated over time.
  const double bias_sigma = std::abs(opts_.gyro_bias) + opts_.gyro_bias_walk * std::sqrt(elapsed_);
  s.yaw_variance = 1e-4 + std::pow(bias_sigma * elapsed_, 2);
  return s;
}

}  // namespace mbot_sim
