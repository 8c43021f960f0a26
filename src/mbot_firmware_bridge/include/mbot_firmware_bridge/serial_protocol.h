// The MBot Classic serial protocol (Pico firmware <-> host): packed little-endian payloads,
// framing with two checksums, and a streaming decoder with byte-by-byte resynchronisation.
// See /work/shared/specs/mbot_serial_protocol.md. Core library: no ROS headers.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace mbot_firmware_bridge {
namespace serial {

constexpr uint8_t kSync = 0xFF;
constexpr uint8_t kVersion = 0xFE;
constexpr size_t kHeaderSize = 7;  ///< sync, version, length (2), length checksum, topic (2)
constexpr size_t kMaxPayload = 76;

/// Topic ids. Host -> Pico: TIMESYNC .. MOTOR_VEL_CMD; Pico -> host: the rest.
enum class Topic : uint16_t {
  kTimesync = 201,
  kOdometry = 210,
  kOdometryReset = 211,
  kVelCmd = 214,
  kImu = 220,
  kEncoders = 221,
  kEncodersReset = 222,
  kAnalogIn = 223,
  kMotorPwmCmd = 230,
  kMotorVelCmd = 231,
  kMotorVel = 232,
  kMotorPwm = 233,
  kVel = 234,
};

/// Every topic of the protocol.
const std::array<Topic, 13>& allTopics();
/// Payload size of `topic` in bytes, or 0 when the id is not a known topic.
size_t payloadSize(uint16_t topic);
const char* topicName(uint16_t topic);

/// checksum(bytes) = 255 - (sum of the bytes mod 256).
uint8_t checksum(const uint8_t* data, size_t n);

// Payloads (fields in order, packed little-endian on the wire). Array index 0 = left motor,
// 1 = right, 2 unused on the Classic.
struct Timestamp {
  static constexpr size_t kSize = 8;
  int64_t utime = 0;
};
struct Pose2D {  // ODOMETRY, ODOMETRY_RESET
  static constexpr size_t kSize = 20;
  int64_t utime = 0;
  float x = 0, y = 0, theta = 0;
};
struct Twist2D {  // VEL_CMD, VEL
  static constexpr size_t kSize = 20;
  int64_t utime = 0;
  float vx = 0, vy = 0, wz = 0;
};
struct Encoders {  // ENCODERS, ENCODERS_RESET
  static constexpr size_t kSize = 48;
  int64_t utime = 0;
  std::array<int64_t, 3> ticks{};
  std::array<int32_t, 3> delta_ticks{};
  int32_t delta_time_us = 0;
};
struct Imu {
  static constexpr size_t kSize = 76;
  int64_t utime = 0;
  std::array<float, 3> gyro{};        ///< rad/s
  std::array<float, 3> accel{};       ///< m/s^2
  std::array<float, 3> mag{};
  std::array<float, 3> angles_rpy{};  ///< rad
  std::array<float, 4> angles_quat{}; ///< w, x, y, z
  float temp = 0;
};
struct MotorVel {  // MOTOR_VEL, MOTOR_VEL_CMD
  static constexpr size_t kSize = 20;
  int64_t utime = 0;
  std::array<float, 3> velocity{};  ///< rad/s
};
struct MotorPwm {  // MOTOR_PWM, MOTOR_PWM_CMD
  static constexpr size_t kSize = 20;
  int64_t utime = 0;
  std::array<float, 3> pwm{};  ///< duty -1..1
};
struct Analog {  // ANALOG_IN
  static constexpr size_t kSize = 32;
  int64_t utime = 0;
  std::array<int16_t, 4> raw{};
  std::array<float, 4> volts{};
};

bool operator==(const Timestamp& a, const Timestamp& b);
bool operator==(const Pose2D& a, const Pose2D& b);
bool operator==(const Twist2D& a, const Twist2D& b);
bool operator==(const Encoders& a, const Encoders& b);
bool operator==(const Imu& a, const Imu& b);
bool operator==(const MotorVel& a, const MotorVel& b);
bool operator==(const MotorPwm& a, const MotorPwm& b);
bool operator==(const Analog& a, const Analog& b);

// Payload (de)serialisation. serialize appends exactly T::kSize bytes; parse needs exactly
// T::kSize bytes and returns false otherwise.
void serialize(const Timestamp& m, std::vector<uint8_t>* out);
void serialize(const Pose2D& m, std::vector<uint8_t>* out);
void serialize(const Twist2D& m, std::vector<uint8_t>* out);
void serialize(const Encoders& m, std::vector<uint8_t>* out);
void serialize(const Imu& m, std::vector<uint8_t>* out);
void serialize(const MotorVel& m, std::vector<uint8_t>* out);
void serialize(const MotorPwm& m, std::vector<uint8_t>* out);
void serialize(const Analog& m, std::vector<uint8_t>* out);
bool parse(const std::vector<uint8_t>& in, Timestamp* m);
bool parse(const std::vector<uint8_t>& in, Pose2D* m);
bool parse(const std::vector<uint8_t>& in, Twist2D* m);
bool parse(const std::vector<uint8_t>& in, Encoders* m);
bool parse(const std::vector<uint8_t>& in, Imu* m);
bool parse(const std::vector<uint8_t>& in, MotorVel* m);
bool parse(const std::vector<uint8_t>& in, MotorPwm* m);
bool parse(const std::vector<uint8_t>& in, Analog* m);

/// A frame as received: topic id and payload bytes (checksums verified, length matched).
struct Packet {
  uint16_t topic = 0;
  std::vector<uint8_t> payload;
  bool operator==(const Packet& o) const { return topic == o.topic && payload == o.payload; }
};

/// A whole frame (header, payload, checksum) for `topic` with `payload`. Throws
/// std::invalid_argument for an unknown topic or a payload of the wrong size.
std::vector<uint8_t> encodeFrame(uint16_t topic, const std::vector<uint8_t>& payload);

/// A whole frame for a typed message; throws std::invalid_argument when T is not the
/// payload type of `topic` (its size differs).
template <typename T>
std::vector<uint8_t> encode(Topic topic, const T& msg) {
  std::vector<uint8_t> payload;
  payload.reserve(T::kSize);
  serialize(msg, &payload);
  return encodeFrame(static_cast<uint16_t>(topic), payload);
}

/// Rejected frames by kind, and bytes discarded while searching for a frame start.
struct DecoderStats {
  uint64_t frames = 0;                 ///< frames decoded
  uint64_t bad_version = 0;            ///< 0xFF not followed by 0xFE
  uint64_t bad_length_checksum = 0;    ///< header checksum mismatch
  uint64_t unknown_topic = 0;          ///< topic id not in the protocol
  uint64_t length_mismatch = 0;        ///< length differs from the topic's payload size
  uint64_t bad_payload_checksum = 0;   ///< checksum over topic + payload mismatch
  uint64_t skipped_bytes = 0;          ///< bytes before a 0xFF, discarded
  uint64_t rejected() const {
    return bad_version + bad_length_checksum + unknown_topic + length_mismatch +
           bad_payload_checksum;
  }
  std::string summary() const;
};

/// Streaming decoder: feed it arbitrary chunks; it returns the complete frames and keeps a
/// partial one for the next call (never waits for bytes). After a rejected frame the search
/// restarts at the byte after that frame's 0xFF.
class FrameDecoder {
 public:
  /// Decodes what it can from `data`, appending packets to `out`; returns how many.
  size_t feed(const uint8_t* data, size_t n, std::vector<Packet>* out);
  size_t feed(const std::vector<uint8_t>& data, std::vector<Packet>* out) {
    return feed(data.data(), data.size(), out);
  }
  /// Drops any partial frame (e.g. after a reconnect). Counters are kept.
  void reset() { buf_.clear(); pos_ = 0; }
  const DecoderStats& stats() const { return stats_; }
  size_t buffered() const { return buf_.size() - pos_; }

 private:
  std::vector<uint8_t> buf_;
  size_t pos_ = 0;
  DecoderStats stats_;
};

}  // namespace serial
}  // namespace mbot_firmware_bridge
