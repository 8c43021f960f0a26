#include "mbot_firmware_bridge/serial_protocol.h"

#include <cstring>
#include <sstream>

namespace mbot_firmware_bridge {
namespace serial {
namespace {

// Little-endian writers/readers, independent of the host's byte order.
template <typename U>
void putUnsigned(U v, std::vector<uint8_t>* out) {
  for (size_t i = 0; i < sizeof(U); ++i) out->push_back(static_cast<uint8_t>(v >> (8 * i)));
}
void put(int64_t v, std::vector<uint8_t>* out) { putUnsigned(static_cast<uint64_t>(v), out); }
void put(int32_t v, std::vector<uint8_t>* out) { putUnsigned(static_cast<uint32_t>(v), out); }
void put(int16_t v, std::vector<uint8_t>* out) { putUnsigned(static_cast<uint16_t>(v), out); }
void put(float v, std::vector<uint8_t>* out) {
  uint32_t u;
  static_assert(sizeof(u) == sizeof(v), "float must be 32 bits");
  std::memcpy(&u, &v, sizeof(u));
  putUnsigned(u, out);
}
template <typename T, size_t N>
void put(const std::array<T, N>& a, std::vector<uint8_t>* out) {
  for (const T& v : a) put(v, out);
}

class Reader {
 public:
  explicit Reader(const std::vector<uint8_t>& in) : in_(in) {}
  template <typename U>
  U getUnsigned() {
    U v = 0;
    for (size_t i = 0; i < sizeof(U); ++i) v |= static_cast<U>(static_cast<U>(in_[pos_ + i]) << (8 * i));
    pos_ += sizeof(U);
    return v;
  }
  void get(int64_t* v) { *v = static_cast<int64_t>(getUnsigned<uint64_t>()); }
  void get(int32_t* v) { *v = static_cast<int32_t>(getUnsigned<uint32_t>()); }
  void get(int16_t* v) { *v = static_cast<int16_t>(getUnsigned<uint16_t>()); }
  void get(float* v) {
    const uint32_t u = getUnsigned<uint32_t>();
    std::memcpy(v, &u, sizeof(u));
  }
  template <typename T, size_t N>
  void get(std::array<T, N>* a) {
    for (T& v : *a) get(&v);
  }

 private:
  const std::vector<uint8_t>& in_;
  size_t pos_ = 0;
};

// Float comparison by bit pattern, so NaN payloads compare equal to themselves.
bool same(float a, float b) { return std::memcmp(&a, &b, sizeof(a)) == 0; }
template <size_t N>
bool same(const std::array<float, N>& a, const std::array<float, N>& b) {
  for (size_t i = 0; i < N; ++i)
    if (!same(a[i], b[i])) return false;
  return true;
}

}  // namespace

const std::array<Topic, 13>& allTopics() {
  static const std::array<Topic, 13> topics{{
      Topic::kTimesync, Topic::kOdometry, Topic::kOdometryReset, Topic::kVelCmd, Topic::kImu,
      Topic::kEncoders, Topic::kEncodersReset, Topic::kAnalogIn, Topic::kMotorPwmCmd,
      Topic::kMotorVelCmd, Topic::kMotorVel, Topic::kMotorPwm, Topic::kVel}};
  return topics;
}

size_t payloadSize(uint16_t topic) {
  switch (static_cast<Topic>(topic)) {
    case Topic::kTimesync: return Timestamp::kSize;
    case Topic::kOdometry:
    case Topic::kOdometryReset: return Pose2D::kSize;
    case Topic::kVelCmd:
    case Topic::kVel: return Twist2D::kSize;
    case Topic::kImu: return Imu::kSize;
    case Topic::kEncoders:
    case Topic::kEncodersReset: return Encoders::kSize;
    case Topic::kAnalogIn: return Analog::kSize;
    case Topic::kMotorPwmCmd:
    case Topic::kMotorPwm: return MotorPwm::kSize;
    case Topic::kMotorVelCmd:
    case Topic::kMotorVel: return MotorVel::kSize;
  }
  return 0;
}

const char* topicName(uint16_t topic) {
  switch (static_cast<Topic>(topic)) {
    case Topic::kTimesync: return "TIMESYNC";
    case Topic::kOdometry: return "ODOMETRY";
    case Topic::kOdometryReset: return "ODOMETRY_RESET";
    case Topic::kVelCmd: return "VEL_CMD";
    case Topic::kVel: return "VEL";
    case Topic::kImu: return "IMU";
    case Topic::kEncoders: return "ENCODERS";
    case Topic::kEncodersReset: return "ENCODERS_RESET";
    case Topic::kAnalogIn: return "ANALOG_IN";
    case Topic::kMotorPwmCmd: return "MOTOR_PWM_CMD";
    case Topic::kMotorPwm: return "MOTOR_PWM";
    case Topic::kMotorVelCmd: return "MOTOR_VEL_CMD";
    case Topic::kMotorVel: return "MOTOR_VEL";
  }
  return "UNKNOWN";
}

uint8_t checksum(const uint8_t* data, size_t n) {
  unsigned sum = 0;
  for (size_t i = 0; i < n; ++i) sum += data[i];
  return static_cast<uint8_t>(255u - (sum % 256u));
}

bool operator==(const Timestamp& a, const Timestamp& b) { return a.utime == b.utime; }
bool operator==(const Pose2D& a, const Pose2D& b) {
  return a.utime == b.utime && same(a.x, b.x) && same(a.y, b.y) && same(a.theta, b.theta);
}
bool operator==(const Twist2D& a, const Twist2D& b) {
  return a.utime == b.utime && same(a.vx, b.vx) && same(a.vy, b.vy) && same(a.wz, b.wz);
}
bool operator==(const Encoders& a, const Encoders& b) {
  return a.utime == b.utime && a.ticks == b.ticks && a.delta_ticks == b.delta_ticks &&
         a.delta_time_us == b.delta_time_us;
}
bool operator==(const Imu& a, const Imu& b) {
  return a.utime == b.utime && same(a.gyro, b.gyro) && same(a.accel, b.accel) &&
         same(a.mag, b.mag) && same(a.angles_rpy, b.angles_rpy) &&
         same(a.angles_quat, b.angles_quat) && same(a.temp, b.temp);
}
bool operator==(const MotorVel& a, const MotorVel& b) {
  return a.utime == b.utime && same(a.velocity, b.velocity);
}
bool operator==(const MotorPwm& a, const MotorPwm& b) {
  return a.utime == b.utime && same(a.pwm, b.pwm);
}
bool operator==(const Analog& a, const Analog& b) {
  return a.utime == b.utime && a.raw == b.raw && same(a.volts, b.volts);
}

void serialize(const Timestamp& m, std::vector<uint8_t>* out) { put(m.utime, out); }
void serialize(const Pose2D& m, std::vector<uint8_t>* out) {
  put(m.utime, out); put(m.x, out); put(m.y, out); put(m.theta, out);
}
void serialize(const Twist2D& m, std::vector<uint8_t>* out) {
  put(m.utime, out); put(m.vx, out); put(m.vy, out); put(m.wz, out);
}
void serialize(const Encoders& m, std::vector<uint8_t>* out) {
  put(m.utime, out); put(m.ticks, out); put(m.delta_ticks, out); put(m.delta_time_us, out);
}
void serialize(const Imu& m, std::vector<uint8_t>* out) {
  put(m.utime, out); put(m.gyro, out); put(m.accel, out); put(m.mag, out);
  put(m.angles_rpy, out); put(m.angles_quat, out); put(m.temp, out);
}
void serialize(const MotorVel& m, std::vector<uint8_t>* out) { put(m.utime, out); put(m.velocity, out); }
void serialize(const MotorPwm& m, std::vector<uint8_t>* out) { put(m.utime, out); put(m.pwm, out); }
void serialize(const Analog& m, std::vector<uint8_t>* out) {
  put(m.utime, out); put(m.raw, out); put(m.volts, out);
}

#define MBOT_PARSE_BEGIN(T)                 \
  bool parse(const std::vector<uint8_t>& in, T* m) { \
    if (in.size() != T::kSize) return false; \
    Reader r(in);
#define MBOT_PARSE_END \
    return true;       \
  }
MBOT_PARSE_BEGIN(Timestamp) r.get(&m->utime); MBOT_PARSE_END
MBOT_PARSE_BEGIN(Pose2D) r.get(&m->utime); r.get(&m->x); r.get(&m->y); r.get(&m->theta); MBOT_PARSE_END
MBOT_PARSE_BEGIN(Twist2D) r.get(&m->utime); r.get(&m->vx); r.get(&m->vy); r.get(&m->wz); MBOT_PARSE_END
MBOT_PARSE_BEGIN(Encoders)
  r.get(&m->utime); r.get(&m->ticks); r.get(&m->delta_ticks); r.get(&m->delta_time_us);
MBOT_PARSE_END
MBOT_PARSE_BEGIN(Imu)
  r.get(&m->utime); r.get(&m->gyro); r.get(&m->accel); r.get(&m->mag); r.get(&m->angles_rpy);
  r.get(&m->angles_quat); r.get(&m->temp);
MBOT_PARSE_END
MBOT_PARSE_BEGIN(MotorVel) r.get(&m->utime); r.get(&m->velocity); MBOT_PARSE_END
MBOT_PARSE_BEGIN(MotorPwm) r.get(&m->utime); r.get(&m->pwm); MBOT_PARSE_END
MBOT_PARSE_BEGIN(Analog) r.get(&m->utime); r.get(&m->raw); r.get(&m->volts); MBOT_PARSE_END
#undef MBOT_PARSE_BEGIN
#undef MBOT_PARSE_END

std::vector<uint8_t> encodeFrame(uint16_t topic, const std::vector<uint8_t>& payload) {
  const size_t size = payloadSize(topic);
  if (size == 0) throw std::invalid_argument("unknown topic id " + std::to_string(topic));
  if (payload.size() != size) {
    throw std::invalid_argument(std::string("payload of ") + topicName(topic) + " must be " +
                                std::to_string(size) + " bytes, got " +
                                std::to_string(payload.size()));
  }
  std::vector<uint8_t> f;
  f.reserve(kHeaderSize + size + 1);
  f.push_back(kSync);
  f.push_back(kVersion);
  f.push_back(static_cast<uint8_t>(size & 0xFF));
  f.push_back(static_cast<uint8_t>(size >> 8));
  f.push_back(checksum(&f[2], 2));
  f.push_back(static_cast<uint8_t>(topic & 0xFF));
  f.push_back(static_cast<uint8_t>(topic >> 8));
  f.insert(f.end(), payload.begin(), payload.end());
  f.push_back(checksum(&f[5], 2 + size));
  return f;
}

std::string DecoderStats::summary() const {
  std::ostringstream s;
  s << "frames " << frames << ", rejected " << rejected() << " (bad version " << bad_version
    << ", bad length checksum " << bad_length_checksum << ", unknown topic " << unknown_topic
    << ", length mismatch " << length_mismatch << ", bad payload checksum "
    << bad_payload_checksum << "), skipped bytes " << skipped_bytes;
  return s.str();
}

size_t FrameDecoder::feed(const uint8_t* data, size_t n, std::vector<Packet>* out) {
  // Compact the consumed prefix before appending.
  if (pos_ > 0) {
    buf_.erase(buf_.begin(), buf_.begin() + static_cast<std::ptrdiff_t>(pos_));
    pos_ = 0;
  }
  buf_.insert(buf_.end(), data, data + n);
  size_t decoded = 0;
  while (true) {
    // Find the next sync byte.
    size_t sync = pos_;
    while (sync < buf_.size() && buf_[sync] != kSync) ++sync;
    stats_.skipped_bytes += sync - pos_;
    pos_ = sync;
    const size_t avail = buf_.size() - pos_;
    const uint8_t* f = buf_.data() + pos_;
    if (avail < 2) break;
    if (f[1] != kVersion) {
      ++stats_.bad_version;
      ++pos_;  // restart at the byte after this 0xFF
      continue;
    }
    if (avail < 5) break;
    if (checksum(f + 2, 2) != f[4]) {
      ++stats_.bad_length_checksum;
      ++pos_;
      continue;
    }
    if (avail < kHeaderSize) break;
    const size_t length = static_cast<size_t>(f[2]) | (static_cast<size_t>(f[3]) << 8);
    const uint16_t topic = static_cast<uint16_t>(f[5] | (f[6] << 8));
    const size_t expect = payloadSize(topic);
    if (expect == 0) {
      ++stats_.unknown_topic;
      ++pos_;
      continue;
    }
    if (length != expect) {
      ++stats_.length_mismatch;
      ++pos_;
      continue;
    }
    if (avail < kHeaderSize + length + 1) break;  // partial frame: wait for more bytes
    if (checksum(f + 5, 2 + length) != f[kHeaderSize + length]) {
      ++stats_.bad_payload_checksum;
      ++pos_;
      continue;
    }
    Packet p;
    p.topic = topic;
    p.payload.assign(f + kHeaderSize, f + kHeaderSize + length);
    out->push_back(std::move(p));
    ++decoded;
    ++stats_.frames;
    pos_ += kHeaderSize + length + 1;
  }
  return decoded;
}

}  // namespace serial
}  // namespace mbot_firmware_bridge
