// Serial codec: byte layout, round trip of every topic, each rejection kind, chunked input,
// and a fuzz test of >= 10^6 random and mutated bytes mixed with valid frames.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "mbot_firmware_bridge/serial_protocol.h"

namespace s = mbot_firmware_bridge::serial;
using s::Topic;

namespace {

std::vector<s::Packet> decodeAll(const std::vector<uint8_t>& bytes, s::FrameDecoder* d) {
  std::vector<s::Packet> out;
  d->feed(bytes, &out);
  return out;
}

template <typename T>
T roundTrip(Topic topic, const T& msg) {
  s::FrameDecoder d;
  const auto frame = s::encode(topic, msg);
  EXPECT_EQ(frame.size(), s::kHeaderSize + T::kSize + 1);
  const auto packets = decodeAll(frame, &d);
  EXPECT_EQ(packets.size(), 1u);
  T back;
  if (packets.size() == 1) {
    EXPECT_EQ(packets[0].topic, static_cast<uint16_t>(topic));
    EXPECT_TRUE(s::parse(packets[0].payload, &back));
  }
  return back;
}

uint32_t floatBits(float f) {
  uint32_t u;
  std::memcpy(&u, &f, 4);
  return u;
}
uint32_t le32(const std::vector<uint8_t>& b, size_t at) {
  return b[at] | (b[at + 1] << 8) | (b[at + 2] << 16) | (static_cast<uint32_t>(b[at + 3]) << 24);
}

}  // namespace

TEST(SerialProtocol, ChecksumIsUnsignedComplementOfSum) {
  const uint8_t a[] = {0x14, 0x00};
  EXPECT_EQ(s::checksum(a, 2), 255 - 0x14);
  const uint8_t b[] = {0xFF, 0xFF, 0x03};  // sum 0x201 -> mod 256 = 1
  EXPECT_EQ(s::checksum(b, 3), 254);
  EXPECT_EQ(s::checksum(nullptr, 0), 255);
}

TEST(SerialProtocol, FrameLayoutMatchesSpec) {
  s::Timestamp t;
  t.utime = 0x0102030405060708LL;
  const auto f = s::encode(Topic::kTimesync, t);
  const std::vector<uint8_t> expect = {0xFF, 0xFE, 0x08, 0x00, 255 - 8, 201, 0x00,
                                       0x08, 0x07, 0x06, 0x05, 0x04, 0x03, 0x02, 0x01, 0};
  ASSERT_EQ(f.size(), expect.size());
  for (size_t i = 0; i + 1 < f.size(); ++i) EXPECT_EQ(f[i], expect[i]) << "byte " << i;
  // Last byte: checksum over topic (201, 0) and the payload (sum 36).
  EXPECT_EQ(f.back(), static_cast<uint8_t>(255 - ((201 + 36) % 256)));

  // Offsets of the IMU payload: gyro @8, accel @20, mag @32, rpy @44, quat @56, temp @72.
  s::Imu imu;
  imu.gyro[2] = 1.5f;
  imu.accel[0] = -9.81f;
  imu.angles_quat[3] = 0.25f;
  imu.temp = 42.0f;
  std::vector<uint8_t> p;
  s::serialize(imu, &p);
  ASSERT_EQ(p.size(), 76u);
  EXPECT_EQ(le32(p, 8 + 8), floatBits(1.5f));
  EXPECT_EQ(le32(p, 20), floatBits(-9.81f));
  EXPECT_EQ(le32(p, 56 + 12), floatBits(0.25f));
  EXPECT_EQ(le32(p, 72), floatBits(42.0f));
  // Encoders: ticks @8 (int64 x3), delta_ticks @32 (int32 x3), delta_time_us @44.
  s::Encoders e;
  e.ticks[1] = -2;
  e.delta_ticks[0] = -7;
  e.delta_time_us = 4545;
  p.clear();
  s::serialize(e, &p);
  ASSERT_EQ(p.size(), 48u);
  for (int i = 16; i < 24; ++i) EXPECT_EQ(p[i], i == 16 ? 0xFE : 0xFF);
  EXPECT_EQ(le32(p, 32), static_cast<uint32_t>(-7));
  EXPECT_EQ(le32(p, 44), 4545u);
  // Analog: raw int16 x4 @8, volts @16.
  s::Analog a;
  a.raw[3] = -300;
  a.volts[0] = 11.1f;
  p.clear();
  s::serialize(a, &p);
  ASSERT_EQ(p.size(), 32u);
  EXPECT_EQ(p[14] | (p[15] << 8), static_cast<uint16_t>(-300));
  EXPECT_EQ(le32(p, 16), floatBits(11.1f));
}

TEST(SerialProtocol, PayloadSizes) {
  EXPECT_EQ(s::payloadSize(201), 8u);
  EXPECT_EQ(s::payloadSize(210), 20u);
  EXPECT_EQ(s::payloadSize(211), 20u);
  EXPECT_EQ(s::payloadSize(214), 20u);
  EXPECT_EQ(s::payloadSize(220), 76u);
  EXPECT_EQ(s::payloadSize(221), 48u);
  EXPECT_EQ(s::payloadSize(222), 48u);
  EXPECT_EQ(s::payloadSize(223), 32u);
  EXPECT_EQ(s::payloadSize(230), 20u);
  EXPECT_EQ(s::payloadSize(231), 20u);
  EXPECT_EQ(s::payloadSize(232), 20u);
  EXPECT_EQ(s::payloadSize(233), 20u);
  EXPECT_EQ(s::payloadSize(234), 20u);
  EXPECT_EQ(s::payloadSize(0), 0u);
  EXPECT_EQ(s::payloadSize(212), 0u);
  EXPECT_THROW(s::encodeFrame(212, std::vector<uint8_t>(20)), std::invalid_argument);
  EXPECT_THROW(s::encode(Topic::kImu, s::Pose2D()), std::invalid_argument);
}

TEST(SerialProtocol, RoundTripEveryTopic) {
  s::Timestamp t{};
  t.utime = -123456789012345LL;
  EXPECT_EQ(roundTrip(Topic::kTimesync, t), t);
  s::Pose2D p;
  p.utime = 99;
  p.x = 1.25f;
  p.y = -3.5f;
  p.theta = 3.1f;
  EXPECT_EQ(roundTrip(Topic::kOdometry, p), p);
  EXPECT_EQ(roundTrip(Topic::kOdometryReset, p), p);
  s::Twist2D tw;
  tw.utime = 7;
  tw.vx = 0.3f;
  tw.vy = 0.0f;
  tw.wz = -1.2f;
  EXPECT_EQ(roundTrip(Topic::kVelCmd, tw), tw);
  EXPECT_EQ(roundTrip(Topic::kVel, tw), tw);
  s::Encoders e;
  e.utime = 1LL << 40;
  e.ticks = {{123456789012LL, -42, 0}};
  e.delta_ticks = {{-5, 17, 0}};
  e.delta_time_us = 4545;
  EXPECT_EQ(roundTrip(Topic::kEncoders, e), e);
  EXPECT_EQ(roundTrip(Topic::kEncodersReset, e), e);
  s::Imu imu;
  imu.utime = 5;
  for (int i = 0; i < 3; ++i) {
    imu.gyro[i] = 0.1f * (i + 1);
    imu.accel[i] = -9.8f + i;
    imu.mag[i] = 30.0f * i;
    imu.angles_rpy[i] = -0.2f * i;
  }
  imu.angles_quat = {{0.9f, 0.1f, -0.2f, 0.3f}};
  imu.temp = 25.5f;
  EXPECT_EQ(roundTrip(Topic::kImu, imu), imu);
  s::Analog a;
  a.utime = 11;
  a.raw = {{1, -2, 32767, -32768}};
  a.volts = {{0.5f, 1.5f, 3.3f, 11.7f}};
  EXPECT_EQ(roundTrip(Topic::kAnalogIn, a), a);
  s::MotorPwm pwm;
  pwm.utime = 12;
  pwm.pwm = {{-1.0f, 0.55f, 0.0f}};
  EXPECT_EQ(roundTrip(Topic::kMotorPwmCmd, pwm), pwm);
  EXPECT_EQ(roundTrip(Topic::kMotorPwm, pwm), pwm);
  s::MotorVel mv;
  mv.utime = 13;
  mv.velocity = {{12.5f, -8.25f, 0.0f}};
  EXPECT_EQ(roundTrip(Topic::kMotorVelCmd, mv), mv);
  EXPECT_EQ(roundTrip(Topic::kMotorVel, mv), mv);
  // parse refuses a payload of the wrong size.
  s::Imu bad;
  EXPECT_FALSE(s::parse(std::vector<uint8_t>(20), &bad));
}

// Each kind of rejection is counted once and the valid frame right after it is decoded.
TEST(FrameDecoder, CountsEachRejectionKindAndResyncs) {
  s::MotorVel mv;
  mv.utime = 1;
  mv.velocity = {{1.0f, 2.0f, 0.0f}};
  const auto good = s::encode(Topic::kMotorVel, mv);
  struct Case {
    const char* name;
    std::vector<uint8_t> bad;
    uint64_t s::DecoderStats::*counter;
  };
  std::vector<Case> cases;
  auto version = good; version[1] = 0xFD;
  cases.push_back({"bad version", version, &s::DecoderStats::bad_version});
  auto lcks = good; lcks[4] ^= 0x01;
  cases.push_back({"bad length checksum", lcks, &s::DecoderStats::bad_length_checksum});
  auto unknown = good; unknown[5] = 212;  // id 212 does not exist
  cases.push_back({"unknown topic", unknown, &s::DecoderStats::unknown_topic});
  auto mismatch = good; mismatch[5] = 220;  // IMU id with a 20-byte length
  cases.push_back({"length mismatch", mismatch, &s::DecoderStats::length_mismatch});
  auto pcks = good; pcks[10] ^= 0x40;
  cases.push_back({"bad payload checksum", pcks, &s::DecoderStats::bad_payload_checksum});
  for (const Case& c : cases) {
    s::FrameDecoder d;
    std::vector<uint8_t> stream = c.bad;
    stream.insert(stream.end(), good.begin(), good.end());
    const auto packets = decodeAll(stream, &d);
    ASSERT_EQ(packets.size(), 1u) << c.name;
    s::MotorVel back;
    ASSERT_TRUE(s::parse(packets[0].payload, &back));
    EXPECT_EQ(back, mv) << c.name;
    EXPECT_EQ(d.stats().*(c.counter), 1u) << c.name << ": " << d.stats().summary();
    EXPECT_EQ(d.stats().rejected(), 1u) << c.name << ": " << d.stats().summary();
    EXPECT_EQ(d.stats().frames, 1u);
  }
  // Bytes before a sync are skipped and counted.
  s::FrameDecoder d;
  std::vector<uint8_t> stream = {1, 2, 3};
  stream.insert(stream.end(), good.begin(), good.end());
  EXPECT_EQ(decodeAll(stream, &d).size(), 1u);
  EXPECT_EQ(d.stats().skipped_bytes, 3u);
}

// A frame whose header starts inside the payload of a corrupted frame is found: the search
// restarts at the byte after the failed 0xFF, not after the failed 7-byte header.
TEST(FrameDecoder, ResyncStartsAtByteAfterFailedSync) {
  s::MotorPwm pwm;
  pwm.pwm = {{0.5f, -0.5f, 0.0f}};
  const auto good = s::encode(Topic::kMotorPwm, pwm);
  std::vector<uint8_t> stream = {0xFF};  // a lone sync...
  stream.insert(stream.end(), good.begin(), good.end());  // ...then 0xFF 0xFE: bad version
  s::FrameDecoder d;
  EXPECT_EQ(decodeAll(stream, &d).size(), 1u);
  EXPECT_EQ(d.stats().bad_version, 1u);
  // A truncated header immediately followed by a valid frame.
  std::vector<uint8_t> trunc(good.begin(), good.begin() + 4);
  trunc.insert(trunc.end(), good.begin(), good.end());
  s::FrameDecoder d2;
  EXPECT_EQ(decodeAll(trunc, &d2).size(), 1u);
  EXPECT_EQ(d2.stats().rejected(), 1u);
}

TEST(FrameDecoder, ByteByByteAndPartialFrames) {
  s::Encoders e;
  e.ticks = {{10, 20, 0}};
  const auto frame = s::encode(Topic::kEncoders, e);
  s::FrameDecoder d;
  std::vector<s::Packet> out;
  for (size_t i = 0; i + 1 < frame.size(); ++i) {
    EXPECT_EQ(d.feed(&frame[i], 1, &out), 0u);  // returns at once on a partial frame
    EXPECT_EQ(d.buffered(), i + 1);
  }
  EXPECT_EQ(d.feed(&frame.back(), 1, &out), 1u);
  ASSERT_EQ(out.size(), 1u);
  s::Encoders back;
  ASSERT_TRUE(s::parse(out[0].payload, &back));
  EXPECT_EQ(back, e);
  EXPECT_EQ(d.buffered(), 0u);
  d.feed(frame.data(), 10, &out);
  d.reset();
  EXPECT_EQ(d.buffered(), 0u);
}

namespace {

// A valid frame of a random topic with random payload contents (floats from random bits,
// including NaNs and infinities). With `plant`, sometimes a complete, valid-looking frame
// header is planted in the payload (the decoder must not be fooled by it in a good frame).
s::Packet randomPacket(std::mt19937& rng, bool plant) {
  const auto& topics = s::allTopics();
  s::Packet p;
  p.topic = static_cast<uint16_t>(topics[rng() % topics.size()]);
  p.payload.resize(s::payloadSize(p.topic));
  for (auto& b : p.payload) b = static_cast<uint8_t>(rng());
  // Sometimes plant sync-like bytes in the payload.
  if (plant && rng() % 4 == 0 && p.payload.size() > 8) {
    const size_t at = rng() % (p.payload.size() - 7);
    const std::vector<uint8_t> fake = s::encodeFrame(201, std::vector<uint8_t>(8, 0));
    for (size_t i = 0; i < 7 && at + i < p.payload.size(); ++i) p.payload[at + i] = fake[i];
  }
  return p;
}

}  // namespace

// >= 10^6 bytes: valid frames, random garbage (biased towards 0xFF/0xFE and header-like
// prefixes), frames with one byte changed, and frames cut inside the header, fed in random
// chunk sizes. Every decoded message must be one that was sent, in order, and every valid
// frame must be recovered. Valid frames sometimes carry a complete fake header inside their
// payload. Left out on purpose, because the protocol's 8-bit checksum lets each of them through
// with probability 1/256 whatever the decoder does: corrupted frames carrying a complete valid
// header inside their payload, and frames cut inside their payload. A single changed byte is
// always caught by the checksums, and random garbage forms a valid header with probability
// ~2^-50 per byte.
TEST(FrameDecoder, FuzzRandomAndMutatedBytes) {
  std::mt19937 rng(20240611);
  std::vector<uint8_t> stream;
  std::vector<s::Packet> sent;
  size_t garbage_bytes = 0, mutated = 0, truncated = 0;
  while (stream.size() < 1200000) {
    const unsigned kind = rng() % 10;
    if (kind < 4) {  // a valid frame
      const s::Packet p = randomPacket(rng, true);
      const auto f = s::encodeFrame(p.topic, p.payload);
      stream.insert(stream.end(), f.begin(), f.end());
      sent.push_back(p);
    } else if (kind < 7) {  // garbage
      const size_t n = 1 + rng() % 300;
      for (size_t i = 0; i < n; ++i) {
        const unsigned r = rng() % 16;
        stream.push_back(r == 0 ? 0xFF : r == 1 ? 0xFE : static_cast<uint8_t>(rng()));
      }
      garbage_bytes += n;
    } else if (kind < 9) {  // one byte changed
      const s::Packet p = randomPacket(rng, false);
      auto f = s::encodeFrame(p.topic, p.payload);
      const size_t at = rng() % f.size();
      f[at] = static_cast<uint8_t>(f[at] + 1 + rng() % 255);
      stream.insert(stream.end(), f.begin(), f.end());
      ++mutated;
    } else {  // cut inside the header
      const s::Packet p = randomPacket(rng, false);
      const auto f = s::encodeFrame(p.topic, p.payload);
      stream.insert(stream.end(), f.begin(), f.begin() + 1 + rng() % (s::kHeaderSize - 1));
      ++truncated;
    }
  }
  ASSERT_GE(stream.size(), 1000000u);
  ASSERT_GT(garbage_bytes, 100000u);
  ASSERT_GT(mutated, 1000u);

  s::FrameDecoder d;
  std::vector<s::Packet> got;
  size_t pos = 0;
  while (pos < stream.size()) {
    const size_t n = std::min<size_t>(stream.size() - pos, 1 + rng() % 200);
    d.feed(&stream[pos], n, &got);
    pos += n;
  }
  ASSERT_EQ(got.size(), sent.size()) << d.stats().summary();
  for (size_t i = 0; i < sent.size(); ++i) {
    ASSERT_TRUE(got[i] == sent[i]) << "message " << i << " differs from the one sent";
  }
  const auto& st = d.stats();
  EXPECT_EQ(st.frames, sent.size());
  EXPECT_GE(st.rejected(), mutated);  // every mutated frame was rejected at least once
  EXPECT_GT(st.bad_version, 0u);
  EXPECT_GT(st.bad_length_checksum, 0u);
  EXPECT_GT(st.bad_payload_checksum, 0u);
  EXPECT_GT(st.unknown_topic + st.length_mismatch, 0u);
  EXPECT_GT(st.skipped_bytes, 0u);
  EXPECT_LT(d.buffered(), s::kHeaderSize + s::kMaxPayload + 1);
  std::cout << "fuzz: " << stream.size() << " bytes, " << sent.size() << " valid, " << mutated
            << " mutated, " << truncated << " truncated; " << st.summary() << "\n";
}
